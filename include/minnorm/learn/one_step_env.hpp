// A penalty problem as one-step episodes for reinforcement learners (SAC): reset draws x in W^c, step applies
// u = u_m(x) + scale * a (a in [-1, 1]^NU, policy/residual_bound.hpp) for one control period and ends the episode
// with reward -(||u||^2 + lambda max(0, Delta~)) * reward_scale (loss/penalty_loss.hpp). The learner sees only
// (x, a, r). It owns copies of u_m, the plant, the CLF and the region, so nothing it is given can dangle.
#pragma once

#include "minnorm/core/concepts.hpp"
#include "minnorm/core/ellipsoid_sampling.hpp"
#include "minnorm/loss/penalty_loss.hpp"
#include "minnorm/policy/residual_bound.hpp"

namespace minnorm {

template <class Base, TransitionPlant Plant, class C>
requires Policy<Base, typename Plant::State> && Clf<C, Plant::State::RowsAtCompileTime>
class OneStepResidualEnv {
 public:
  static constexpr int N = Plant::State::RowsAtCompileTime, NU = Plant::Input::RowsAtCompileTime;
  using Observation = Vector<N>;
  using Action = Vector<NU>;

  OneStepResidualEnv(Base u_m, Plant plant, C clf, EllipsoidSampler<N> region, double lambda, double scale,
                     double reward_scale = 0.1)
      : u_m_(std::move(u_m)),
        plant_(std::move(plant)),
        clf_(std::move(clf)),
        region_(std::move(region)),
        bound_(NU, scale),
        lambda_(lambda),
        reward_scale_(reward_scale) {
    MINNORM_REQUIRE(lambda > 0 && reward_scale > 0, "OneStepResidualEnv: lambda ", lambda, ", reward_scale ",
                    reward_scale, " must both be > 0");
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
    const double reward = penalty_reward(u, delta_tilde<N>(clf_, x_, next, plant_.dt()), lambda_, reward_scale_);
    ++steps_;
    return {next, reward, true, false};
  }
  Vector<NU> input(const Vector<N>& x, const Action& a) const { return bound_.compose(u_m_.act(x), a); }
  long env_steps() const { return steps_; }
  const Base& base() const { return u_m_; }
  const ResidualBound& bound() const { return bound_; }

 private:
  Base u_m_;
  Plant plant_;
  C clf_;
  EllipsoidSampler<N> region_;
  ResidualBound bound_;
  double lambda_, reward_scale_;
  Vector<N> x_ = Vector<N>::Zero();
  long steps_ = 0;
};

static_assert(Environment<OneStepResidualEnv<detail::Zero1, detail::Hold1, detail::Bowl1>>);

}  // namespace minnorm
