// A plant the learners can only query by transitions: from x, hold u for one control period dt,
// return the next state. Here it is a control-affine system integrated by RK4 substeps.
#pragma once

#include <atomic>

#include "minnorm/core/concepts.hpp"
#include "minnorm/core/require.hpp"
#include "minnorm/core/rk4.hpp"

namespace minnorm {

template <ControlAffineSystem S>
class SimulatedPlant {
 public:
  using State = typename S::State;
  using Input = typename S::Input;

  SimulatedPlant(S system, double dt, int substeps) : system_(std::move(system)), dt_(dt), substeps_(substeps) {
    MINNORM_REQUIRE(dt > 0, "SimulatedPlant: dt is ", dt, ", expected > 0");
    MINNORM_REQUIRE(substeps >= 1, "SimulatedPlant: substeps is ", substeps, ", expected >= 1");
  }

  double dt() const { return dt_; }
  State transition(const State& x, const Input& u) const {
    MINNORM_CHECK_FINITE(u, "SimulatedPlant::transition: input u");
    const auto xdot = [&](const State& s) -> State { return system_.dynamics(s, u); };
    return rk4_integrate(xdot, x, dt_, substeps_);
  }
  // The true system, for evaluation only: learners must not call this.
  const S& system_for_evaluation() const { return system_; }

 private:
  S system_;
  double dt_;
  int substeps_;
};

}  // namespace minnorm
