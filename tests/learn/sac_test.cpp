// SAC: contract (shapes, bounds, validation), the gradients of one update against finite differences of the losses of
// learn/sac.hpp (Haarnoja et al. 2018), terminated vs truncated storage, determinism, and a tiny one-step task it must
// solve (reward -(a - 0.5)^2, every step terminates, so Q = r exactly).
#include "check.hpp"
#include "minnorm/learn/sac_train.hpp"
#include "nn/fd.hpp"

using Eigen::MatrixXd;
using Eigen::VectorXd;
using namespace minnorm;

// One-step episodes: observation uniform in [-1, 1]^2, best action 0.5 whatever the observation.
struct Bandit {
  using Observation = Vector<2>;
  using Action = Vector<1>;
  bool truncate_instead = false;
  Rng* rng_ = nullptr;
  Observation obs_;
  int observation_dim() const { return 2; }
  int action_dim() const { return 1; }
  Observation reset(Rng& rng) {
    obs_ = Observation(uniform(rng, -1, 1), uniform(rng, -1, 1));
    return obs_;
  }
  StepResult<Observation> step(const Action& a) {
    const double r = -(a(0) - 0.5) * (a(0) - 0.5);
    return {obs_, r, !truncate_instead, truncate_instead};
  }
};
static_assert(Environment<Bandit>);

static SacConfig small_config() {
  SacConfig c;
  c.obs_dim = 2, c.act_dim = 1, c.hidden = {16, 16}, c.batch_size = 32, c.warmup_steps = 64;
  c.replay_capacity = 5000, c.seed = 3;
  c.actor_lr = c.critic_lr = c.alpha_lr = 3e-3;
  return c;
}

// The gradients inside update() equal finite differences of the losses it states.
static void check_update_gradients() {
  SacConfig c = small_config();
  c.obs_dim = 3, c.act_dim = 2, c.hidden = {6, 5}, c.batch_size = 7;
  Sac<double> sac(c);
  Rng rng(1);
  for (int i = 0; i < 20; ++i) {
    VectorXd o(3), a(2), n(3);
    fill_normal(o, rng), fill_normal(n, rng);
    a = VectorXd::Random(2) * 0.9;
    sac.add_transition(o, a, standard_normal(rng), n, i % 4 == 0);
  }
  for (int i = 0; i < 3; ++i) sac.update(rng);  // move away from the initial state
  const Sac<double> before = sac;
  Rng replay_rng = rng;
  sac.update(rng);

  // Re-draw the same minibatch and noise (update's order: batch, eps(s), eps(s')).
  TransitionBatch<double> batch;
  sac.replay().sample(7, replay_rng, batch);
  SquashedGaussianSampleWorkspace<double> pi, next_pi;
  before.actor().sample(batch.obs, replay_rng, pi);
  before.actor().sample(batch.next_obs, replay_rng, next_pi);
  const double alpha = std::exp(before.log_alpha());
  MatrixXd next_sa(5, 7), sa(5, 7);
  next_sa << batch.next_obs, next_pi.a;
  sa << batch.obs, batch.action;
  nn::MlpWorkspace<double> w1, w2;
  const MatrixXd q1n = before.q1_target().forward(next_sa, w1), q2n = before.q2_target().forward(next_sa, w2);
  const Eigen::RowVectorXd y =
      batch.reward.array() +
      0.99 * (1 - batch.terminated.array()) * (q1n.array().min(q2n.array()) - alpha * next_pi.log_prob.array());
  auto critic_loss = [&](const nn::Mlp<double>& q, const VectorXd& p) {
    nn::Mlp<double> net = q;
    net.params() = p;
    nn::MlpWorkspace<double> w;
    return 0.5 * (net.forward(sa, w) - y).squaredNorm() / 7.0;
  };
  Sac<double> b2 = before;
  const VectorXd f1 =
      minnorm_test::fd_gradient([&](const VectorXd& p) { return critic_loss(b2.q1(), p); }, b2.q1().params());
  CHECK_MSG((sac.last_q1_grad() - f1).cwiseAbs().maxCoeff() <= minnorm_test::fd_tolerance(f1),
            "critic grad err " << (sac.last_q1_grad() - f1).cwiseAbs().maxCoeff());
  const VectorXd f2 =
      minnorm_test::fd_gradient([&](const VectorXd& p) { return critic_loss(b2.q2(), p); }, b2.q2().params());
  CHECK((sac.last_q2_grad() - f2).cwiseAbs().maxCoeff() <= minnorm_test::fd_tolerance(f2));

  // Actor loss mean(alpha log pi - min Q) through the critics after their step, same eps.
  auto actor_loss = [&](const VectorXd& p) {
    SquashedGaussianPolicy<double> a = before.actor();
    a.net().params() = p;
    SquashedGaussianSampleWorkspace<double> s;
    a.make_batch(s, 7);
    s.eps = pi.eps;
    a.sample_with_noise(batch.obs, s);
    MatrixXd x(5, 7);
    x << batch.obs, s.a;
    nn::MlpWorkspace<double> u1, u2;
    const MatrixXd q1 = sac.q1().forward(x, u1), q2 = sac.q2().forward(x, u2);
    return (alpha * s.log_prob.array() - q1.array().min(q2.array())).mean();
  };
  const VectorXd fa = minnorm_test::fd_gradient(actor_loss, before.actor().net().params());
  CHECK_MSG((sac.last_actor_grad() - fa).cwiseAbs().maxCoeff() <= minnorm_test::fd_tolerance(fa),
            "actor grad err " << (sac.last_actor_grad() - fa).cwiseAbs().maxCoeff());
  // Temperature: d/dlog_alpha of -log_alpha (mean log pi + H) is -(mean log pi - 2), one Adam step.
  CHECK(sac.log_alpha() != before.log_alpha());
  CHECK((sac.log_alpha() < before.log_alpha()) == (-(pi.log_prob.mean() - 2.0) > 0));
}

int main() {
  SacConfig c = small_config();
  {
    Sac<float> sac(c);
    CHECK(sac.config().target_entropy == -1.0);
    Rng rng(1);
    for (int i = 0; i < 50; ++i) {
      const auto& a = sac.act(Vector<2>(0.3, -0.2), rng);
      CHECK(a.size() == 1 && std::abs(a(0)) <= 1.0f);
    }
    CHECK(sac.act_deterministic(Vector<2>(0.3, -0.2)).size() == 1);
    CHECK_THROWS(sac.act(Vector<3>::Zero(), rng));
    CHECK(sac.flops_per_update() > 0);
  }
  {
    SacConfig bad = c;
    bad.replay_capacity = 10;
    CHECK_THROWS(Sac<float>{bad});
    bad = c, bad.tau = 0;
    CHECK_THROWS(Sac<float>{bad});
  }
  check_update_gradients();

  // Truncated steps are stored as not terminated (they bootstrap); terminated ones as terminated.
  for (bool trunc : {false, true}) {
    Sac<float> sac(c);
    Bandit env;
    env.truncate_instead = trunc;
    Rng rng(2);
    long ends = 0;
    train_sac(sac, env, 100, rng, end_step_callback([&](auto&, const SacStepInfo& i) { ends += i.episode_end; }));
    CHECK(ends == 100 && sac.cursor().episodes == 100);
    const float stored = sac.replay().terminated_storage().leftCols(100).sum();
    CHECK(stored == (trunc ? 0.0f : 100.0f));
    CHECK(sac.updates() == 100 - 64 + 1);
  }

  // Determinism: same seeds, same numbers; another seed, other numbers.
  auto run = [&](std::uint64_t seed, std::uint64_t rng_seed) {
    SacConfig k = c;
    k.seed = seed;
    Sac<float> sac(k);
    Bandit env;
    Rng rng(rng_seed);
    train_sac(sac, env, 300, rng);
    return sac.actor().net().params();
  };
  const auto p1 = run(3, 4), p2 = run(3, 4), p3 = run(3, 5), p4 = run(4, 4);
  CHECK(p1 == p2);
  CHECK(p1 != p3 && p1 != p4);

  // The one-step task: the policy finds a = 0.5, and Q(s, 0.5) is near r = 0 (no bootstrap).
  {
    Sac<float> sac(c);
    Bandit env;
    Rng rng(7);
    SacUpdateStats last;
    train_sac(sac, env, 3000, rng, end_step_callback([&](auto&, const SacStepInfo& i) {
                if (i.update) last = *i.update;
                return false;
              }));
    double worst = 0;
    for (double o : {-0.8, 0.0, 0.7}) {
      worst = std::max(worst, std::abs(sac.act_deterministic(Vector<2>(o, -o))(0) - 0.5));
    }
    CHECK_MSG(worst < 0.1, "worst |a - 0.5| = " << worst);
    Eigen::MatrixXf x(3, 1);
    x << 0.1f, -0.1f, 0.5f;
    nn::MlpWorkspace<float> w;
    const float q = sac.q1().forward(x, w)(0);
    CHECK_MSG(std::abs(q) < 0.1, "Q(s, 0.5) = " << q);
    CHECK(last.alpha > 0 && last.alpha < 1.0);
    const auto returns = evaluate_sac(sac, env, 5, rng);
    CHECK(returns.size() == 5 && returns[0] > -0.01);
  }
  return minnorm_test::report();
}
