// A plant the learners can only query by transitions: from x, hold u for one control period dt,
// return the next state. Here it is a control-affine system integrated by RK4 substeps.
#pragma once

#include <atomic>
#include <limits>

#include "minnorm/core/concepts.hpp"
#include "minnorm/core/require.hpp"
#include "minnorm/core/rk4.hpp"

namespace minnorm {

template <ControlAffineSystem S>
class SimulatedPlant {
 public:
  using State = typename S::State;
  using Input = typename S::Input;

  // input_limit: the actuators saturate at |u_j| <= input_limit (infinity: no limit).
  SimulatedPlant(S system, double dt, int substeps, double input_limit = std::numeric_limits<double>::infinity())
      : system_(std::move(system)), dt_(dt), substeps_(substeps), limit_(input_limit) {
    MINNORM_REQUIRE(dt > 0, "SimulatedPlant: dt is ", dt, ", expected > 0");
    MINNORM_REQUIRE(substeps >= 1, "SimulatedPlant: substeps is ", substeps, ", expected >= 1");
    MINNORM_REQUIRE(input_limit > 0, "SimulatedPlant: input_limit is ", input_limit, ", expected > 0");
  }

  double dt() const { return dt_; }
  double input_limit() const { return limit_; }
  State transition(const State& x, const Input& u_cmd) const {
    MINNORM_CHECK_FINITE(u_cmd, "SimulatedPlant::transition: input u");
    const Input u = u_cmd.cwiseMax(-limit_).cwiseMin(limit_);
    const auto xdot = [&](const State& s) -> State { return system_.dynamics(s, u); };
    return rk4_integrate(xdot, x, dt_, substeps_);
  }
  // The true system, for evaluation only: learners must not call this.
  const S& system_for_evaluation() const { return system_; }

 private:
  S system_;
  double dt_;
  int substeps_;
  double limit_;
};

static_assert(TransitionPlant<SimulatedPlant<detail::Integrator1>>);

}  // namespace minnorm
