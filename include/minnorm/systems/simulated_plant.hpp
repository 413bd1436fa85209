// A plant the learners can only query by transitions: from x, hold u for one control period dt,
// return the next state. Here it is a control-affine system integrated by RK4 substeps.
#pragma once

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>

#include "minnorm/core/concepts.hpp"
#include "minnorm/core/random.hpp"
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
  // The same plant whose measured next state carries normal noise of std `std` on every coordinate (a sensor).
  // The noise is a function of (seed, x, u), so results do not depend on the order or threads of the queries.
  SimulatedPlant with_measurement_noise(double std, std::uint64_t seed) const {
    MINNORM_REQUIRE(std >= 0 && std::isfinite(std), "SimulatedPlant: measurement noise std is ", std,
                    ", expected finite and >= 0");
    SimulatedPlant p = *this;
    p.noise_std_ = std, p.noise_seed_ = seed;
    return p;
  }
  double measurement_noise() const { return noise_std_; }
  State transition(const State& x, const Input& u_cmd) const {
    MINNORM_CHECK_FINITE(u_cmd, "SimulatedPlant::transition: input u");
    const Input u = u_cmd.cwiseMax(-limit_).cwiseMin(limit_);
    const auto xdot = [&](const State& s) -> State { return system_.dynamics(s, u); };
    State next = rk4_integrate(xdot, x, dt_, substeps_);
    if (noise_std_ > 0) {
      std::uint64_t h = noise_seed_;
      const auto mix = [&h](double v) {
        std::uint64_t bits;
        std::memcpy(&bits, &v, sizeof bits);
        h = derive_seed(h, bits);
      };
      for (int i = 0; i < x.size(); ++i) mix(x(i));
      for (int i = 0; i < u.size(); ++i) mix(u(i));
      Rng rng(h);
      for (int i = 0; i < next.size(); ++i) next(i) += noise_std_ * standard_normal(rng);
    }
    return next;
  }
  // The true system, for evaluation only: learners must not call this.
  const S& system_for_evaluation() const { return system_; }

 private:
  S system_;
  double dt_;
  int substeps_;
  double limit_;
  double noise_std_ = 0;
  std::uint64_t noise_seed_ = 0;
};

static_assert(TransitionPlant<SimulatedPlant<detail::Integrator1>>);

}  // namespace minnorm
