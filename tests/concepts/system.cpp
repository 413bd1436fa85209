// A system with every member ControlAffineSystem names runs in SimulatedPlant; built with MISSING_MEMBER it has no
// dynamics(x, u) and must NOT compile, refused naming ControlAffineSystem (expect_compile_fail.cmake).
#include "minnorm/systems/simulated_plant.hpp"

struct Integrator {
  static constexpr int nx = 1, nu = 1;
  using State = minnorm::Vector<1>;
  using Input = minnorm::Vector<1>;
  State f(const State&) const { return State::Zero(); }
  minnorm::Matrix<1, 1> g(const State&) const { return minnorm::Matrix<1, 1>::Identity(); }
#ifndef MISSING_MEMBER
  State dynamics(const State&, const Input& u) const { return u; }
#endif
};

int main() {
  minnorm::SimulatedPlant<Integrator> plant(Integrator{}, 0.01, 1);
  return plant.transition(Integrator::State::Zero(), Integrator::Input::Ones())(0) > 0 ? 0 : 1;
}
