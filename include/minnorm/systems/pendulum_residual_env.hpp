// The double pendulum as one-step episodes for reinforcement learners (SAC): reset draws x in W^c,
// step applies u = u_m(x) + scale * a (a in [-1, 1]^2) for one control period and ends the episode with
// reward -(||u||^2 + lambda max(0, Delta~)) * reward_scale. The learner sees only (x, a, r).
#pragma once

#include "minnorm/core/concepts.hpp"
#include "minnorm/core/ellipsoid_sampling.hpp"
#include "minnorm/loss/penalty_loss.hpp"

namespace minnorm {

template <class Base, TransitionPlant Plant, class C>
class PendulumResidualEnv {
 public:
  using Observation = Vector<4>;
  using Action = Vector<2>;

  PendulumResidualEnv(const Base& u_m, const Plant& plant, const C& clf, const EllipsoidSampler<4>& region,
                      double lambda, double scale, double reward_scale = 0.1)
      : u_m_(u_m), plant_(plant), clf_(clf), region_(region), lambda_(lambda), scale_(scale),
        reward_scale_(reward_scale) {
    MINNORM_REQUIRE(scale > 0 && lambda > 0 && reward_scale > 0, "PendulumResidualEnv: scale ", scale, ", lambda ",
                    lambda, ", reward_scale ", reward_scale, " must all be > 0");
  }
  int observation_dim() const { return 4; }
  int action_dim() const { return 2; }
  Observation reset(Rng& rng) {
    x_ = region_.sample(rng);
    return x_;
  }
  StepResult<Observation> step(const Action& a) {
    MINNORM_REQUIRE((a.array().abs() <= 1.0 + 1e-9).all(), "PendulumResidualEnv: action ", a.transpose(),
                    " outside [-1, 1]");
    const Vector<2> u = input(x_, a);
    const Vector<4> next = plant_.transition(x_, u);
    const double loss = penalty_loss(u, delta_tilde<4>(clf_, x_, next, plant_.dt()), lambda_);
    ++steps_;
    return {next, -reward_scale_ * loss, true, false};
  }
  Vector<2> input(const Vector<4>& x, const Action& a) const { return u_m_.act(x) + scale_ * a; }
  long env_steps() const { return steps_; }

 private:
  const Base& u_m_;
  const Plant& plant_;
  const C& clf_;
  const EllipsoidSampler<4>& region_;
  double lambda_, scale_, reward_scale_;
  Vector<4> x_ = Vector<4>::Zero();
  long steps_ = 0;
};

}  // namespace minnorm
