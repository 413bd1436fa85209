// Must NOT compile: a system without dynamics(x, u) given to SimulatedPlant, which requires ControlAffineSystem.
// tests/concepts/expect_compile_fail.cmake checks that the compiler refuses it naming the concept.
#include "minnorm/systems/simulated_plant.hpp"

struct NoDynamics {
  static constexpr int nx = 1, nu = 1;
  using State = minnorm::Vector<1>;
  using Input = minnorm::Vector<1>;
  State f(const State&) const { return State::Zero(); }
  minnorm::Matrix<1, 1> g(const State&) const { return minnorm::Matrix<1, 1>::Identity(); }
};

int main() {
  minnorm::SimulatedPlant<NoDynamics> plant(NoDynamics{}, 0.01, 1);
  return plant.dt() > 0 ? 0 : 1;
}
