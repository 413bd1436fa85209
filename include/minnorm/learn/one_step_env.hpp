// A penalty problem as one-step episodes for reinforcement learners (SAC): reset draws x in W^c, step applies
// u = u_m(x) + scale * a (a in [-1, 1]^NU) for one control period and ends the episode with reward
// -(||u||^2 + lambda max(0, Delta~)) * reward_scale. The learner sees only (x, a, r).
#pragma once

#include "minnorm/core/concepts.hpp"
#include "minnorm/core/ellipsoid_sampling.hpp"
#include "minnorm/loss/penalty_loss.hpp"

namespace minnorm {

template <class Base, TransitionPlant Plant, class C>
class OneStepResidualEnv {
 public:
  static constexpr int N = Plant::State::RowsAtCompileTime, NU = Plant::Input::RowsAtCompileTime;
  using Observation = Vector<N>;
  using Action = Vector<NU>;

  // Keeps references: u_m, plant, clf and region must outlive the environment.
  OneStepResidualEnv(const Base& u_m, const Plant& plant, const C& clf, const EllipsoidSampler<N>& region,
                      double lambda, double scale, double reward_scale = 0.1)
      : u_m_(u_m), plant_(plant), clf_(clf), region_(region), lambda_(lambda), scale_(scale),
        reward_scale_(reward_scale) {
    MINNORM_REQUIRE(scale > 0 && lambda > 0 && reward_scale > 0, "OneStepResidualEnv: scale ", scale, ", lambda ",
                    lambda, ", reward_scale ", reward_scale, " must all be > 0");
  }
  int observation_dim() const { return N; }
  int action_dim() const { return NU; }
  Observation reset(Rng& rng) {
    x_ = region_.sample(rng);
    return x_;
  }
  StepResult<Observation> step(const Action& a) {
    MINNORM_REQUIRE((a.array().abs() <= 1.0 + 1e-9).all(), "OneStepResidualEnv: action ", a.transpose(),
                    " outside [-1, 1]");
    const Vector<NU> u = input(x_, a);
    const Vector<N> next = plant_.transition(x_, u);
    const double loss = penalty_loss(u, delta_tilde<N>(clf_, x_, next, plant_.dt()), lambda_);
    ++steps_;
    return {next, -reward_scale_ * loss, true, false};
  }
  Vector<NU> input(const Vector<N>& x, const Action& a) const { return u_m_.act(x) + scale_ * a; }
  long env_steps() const { return steps_; }

 private:
  const Base& u_m_;
  const Plant& plant_;
  const C& clf_;
  const EllipsoidSampler<N>& region_;
  double lambda_, scale_, reward_scale_;
  Vector<N> x_ = Vector<N>::Zero();
  long steps_ = 0;
};

}  // namespace minnorm
