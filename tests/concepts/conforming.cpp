// The control file of the compile-fail check: the same system with dynamics(x, u) compiles and runs.
#include "minnorm/systems/simulated_plant.hpp"

struct WithDynamics {
  static constexpr int nx = 1, nu = 1;
  using State = minnorm::Vector<1>;
  using Input = minnorm::Vector<1>;
  State f(const State&) const { return State::Zero(); }
  minnorm::Matrix<1, 1> g(const State&) const { return minnorm::Matrix<1, 1>::Identity(); }
  State dynamics(const State&, const Input& u) const { return u; }
};

int main() {
  minnorm::SimulatedPlant<WithDynamics> plant(WithDynamics{}, 0.01, 1);
  return plant.transition(WithDynamics::State::Zero(), WithDynamics::Input::Ones())(0) > 0 ? 0 : 1;
}
