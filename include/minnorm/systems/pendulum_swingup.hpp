// The classic pendulum swing-up, exactly Gym's Pendulum-v1 (classic_control/pendulum.py): theta = 0 is upright,
// thdd = 3g/(2l) sin th + 3/(m l^2) u, g = 10, m = l = 1, dt = 0.05, |u| <= 2, |thd| <= 8,
// semi-implicit Euler as Gym (thd first, then th with the new thd); reward -(th^2 + 0.1 thd^2 +
// 0.001 u^2) on the state before the step (th wrapped to [-pi, pi)); 200-step episodes truncate.
#pragma once

#include <algorithm>
#include <cmath>
#include <numbers>

#include "minnorm/core/concepts.hpp"
#include "minnorm/core/require.hpp"

namespace minnorm {

class PendulumSwingup {
 public:
  using Observation = Vector<3>;  // (cos th, sin th, thd)
  using Action = Vector<1>;       // normalized torque in [-1, 1] (times max_torque)

  static constexpr double g = 10.0, m = 1.0, l = 1.0, dt = 0.05, max_speed = 8.0, max_torque = 2.0;
  static constexpr int max_episode_steps = 200;

  int observation_dim() const { return 3; }
  int action_dim() const { return 1; }

  Observation reset(Rng& rng) {
    theta_ = uniform(rng, -std::numbers::pi, std::numbers::pi);
    theta_dot_ = uniform(rng, -1.0, 1.0);
    t_ = 0;
    return observation();
  }

  // For tests and demos: start from a given state.
  Observation reset_to(double theta, double theta_dot) {
    theta_ = theta, theta_dot_ = theta_dot, t_ = 0;
    return observation();
  }

  StepResult<Observation> step(const Action& action) {
    MINNORM_CHECK_FINITE(action, "PendulumSwingup::step action");
    const double u = std::clamp(action(0) * max_torque, -max_torque, max_torque);
    const double th = angle_normalize(theta_);
    const double cost = th * th + 0.1 * theta_dot_ * theta_dot_ + 0.001 * u * u;
    double thd = theta_dot_ + (3 * g / (2 * l) * std::sin(theta_) + 3.0 / (m * l * l) * u) * dt;
    thd = std::clamp(thd, -max_speed, max_speed);
    theta_ += thd * dt;
    theta_dot_ = thd;
    ++t_;
    return {observation(), -cost, false, t_ >= max_episode_steps};
  }

  Observation observation() const { return Observation(std::cos(theta_), std::sin(theta_), theta_dot_); }
  double theta() const { return theta_; }
  double theta_dot() const { return theta_dot_; }
  int time_step() const { return t_; }

  // Gym's ((x + pi) mod 2 pi) - pi, in [-pi, pi).
  static double angle_normalize(double x) {
    const double two_pi = 2 * std::numbers::pi;
    return x - two_pi * std::floor((x + std::numbers::pi) / two_pi);
  }

 private:
  double theta_ = 0, theta_dot_ = 0;
  int t_ = 0;
};

static_assert(Environment<PendulumSwingup>);

}  // namespace minnorm
