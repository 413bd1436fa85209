// Soft Actor-Critic as a learner of the penalty loss (learner.hpp): one-step episodes from x ~ U(W^c), action
// a in [-1, 1]^NU, input u = u_m(x) + scale a (u_m = the problem policy's base), reward -(||u||^2 + lambda
// max(0, Delta~)) * reward_scale (one_step_env.hpp). Its controller is the deterministic residual
// u_m(x) + scale tanh(mu(x)); it copies the actor, so it stays valid while training goes on.
#pragma once

#include <memory>

#include "minnorm/learn/learner.hpp"
#include "minnorm/learn/one_step_env.hpp"
#include "minnorm/learn/sac.hpp"
#include "minnorm/learn/sac_train.hpp"
#include "minnorm/policy/residual_mlp_policy.hpp"

namespace minnorm {

struct SacLearnerConfig {
  SacConfig sac;      // obs_dim and act_dim are set from the problem
  int rollouts = 50;  // env steps (one-step episodes) per epoch
  double scale = 10;  // residual range per input (N m)
  double reward_scale = 0.1;
};

// u = base(x) + scale tanh(mu(x)) (policy/residual_mlp_policy.hpp) from a copy of the actor. The actor is only
// read: a call evaluates it in a workspace of its caller, so any number of threads may call one controller at once.
template <class Base, int N, int NU>
requires Policy<Base, Vector<N>>
class SacResidualController {
 public:
  using Workspace = ResidualMlpPolicy<float>::Workspace;
  SacResidualController(std::shared_ptr<const ResidualMlpPolicy<float>> residual, Base base)
      : residual_(std::move(residual)), base_(std::move(base)) {}
  // In the caller's workspace (reused across calls, no allocation once sized).
  Vector<NU> operator()(const Vector<N>& x, Workspace& ws) const { return residual_->act(x, base_.act(x), ws); }
  // The learner contract's u = c(x): a workspace of this thread, reused across its calls.
  Vector<NU> operator()(const Vector<N>& x) const {
    thread_local Workspace ws;
    return (*this)(x, ws);
  }

 private:
  std::shared_ptr<const ResidualMlpPolicy<float>> residual_;
  Base base_;
};

static_assert(Controller<SacResidualController<detail::Zero1, 1, 1>, Vector<1>, Vector<1>>);

// The problem's policy must name its model-based part u_m = policy.base() (a ResidualPolicy).
template <class ProblemT>
requires requires(const typename ProblemT::Policy& p) {
  { p.base() } -> Policy<typename ProblemT::State>;
}
class SacLearner {
 public:
  using Problem = ProblemT;
  using Config = SacLearnerConfig;
  using State = typename Problem::State;
  using Input = typename Problem::Input;
  static constexpr int N = Problem::N, NU = Problem::NU;
  static constexpr std::string_view name = "sac";
  static constexpr bool uses_basis = false;  // an MLP residual: the problem's basis is not used
  using Base = std::remove_cvref_t<decltype(std::declval<const typename Problem::Policy&>().base())>;

  SacLearner(ProblemT problem, Config cfg, Rng& /*rng: SAC's networks are seeded by cfg.sac.seed*/)
      : cfg_(with_dims(cfg)),
        sac_(std::make_unique<Sac<float>>(cfg_.sac)),
        env_(problem.policy.base(), std::move(problem.plant), std::move(problem.clf), std::move(problem.region),
             problem.lambda, cfg_.scale, cfg_.reward_scale) {
    MINNORM_REQUIRE(cfg.rollouts >= 1, "SacLearner: rollouts is ", cfg.rollouts, ", expected >= 1");
  }

  void epoch(Rng& rng) { train_sac(*sac_, env_, cfg_.rollouts, rng); }
  long env_steps() const { return static_cast<long>(sac_->env_steps()); }
  SacResidualController<Base, N, NU> controller() const {
    return {std::make_shared<const ResidualMlpPolicy<float>>(sac_->actor(), env_.bound()), env_.base()};
  }
  const Sac<float>& sac() const { return *sac_; }

 private:
  static Config with_dims(Config c) {
    c.sac.obs_dim = N, c.sac.act_dim = NU;
    return c;
  }
  Config cfg_;
  std::unique_ptr<Sac<float>> sac_;
  OneStepResidualEnv<Base, typename Problem::Plant, typename Problem::ClfType> env_;
};

}  // namespace minnorm
