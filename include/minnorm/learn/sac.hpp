// Soft Actor-Critic with automatic temperature (Haarnoja et al. 2018, "SAC: algorithms and
// applications"), as in FACTS 4 / Stable-Baselines3: twin critics Q1, Q2 with Polyak targets,
//   y = r + gamma (1 - terminated) (min_i Q'_i(s', a') - alpha log pi(a'|s')),  a' ~ pi(.|s'),
//   critic loss 1/2 sum_i mean (Q_i(s, a) - y)^2, actor loss mean(alpha log pi(a~|s) - min_i Q_i(s, a~)),
//   temperature loss -log_alpha mean(log pi + H), H = -dim(A). Networks are batch-major MLPs (nn/).
#pragma once

#include <cmath>
#include <limits>
#include <sstream>

#include "minnorm/io/checkpoint.hpp"
#include "minnorm/learn/replay_buffer.hpp"
#include "minnorm/nn/adam.hpp"
#include "minnorm/policy/squashed_gaussian.hpp"

namespace minnorm::learn {

// Every hyper-parameter, with SB3's defaults unless said otherwise.
struct SacConfig {
  int obs_dim = 1, act_dim = 1;
  std::vector<int> hidden = {64, 64};                // actor and critics (RABBIT: 2 x 64)
  nn::Activation activation = nn::Activation::tanh;  // RABBIT's tanh (SB3 uses relu)
  bool layer_norm = true;                            // RABBIT's layer normalization
  double actor_lr = 3e-4, critic_lr = 3e-4, alpha_lr = 3e-4;
  double gamma = 0.99;
  double tau = 0.005;               // Polyak: target <- (1 - tau) target + tau online, every update
  int batch_size = 256;
  long replay_capacity = 100'000;   // SB3: 1e6; 1e5 covers every run here without eviction
  long warmup_steps = 1000;         // uniform random actions and no updates before this many env steps
  int updates_per_step = 1;         // gradient steps per env step after warm-up
  double initial_alpha = 1.0;       // SB3 "auto" starts at 1
  bool auto_alpha = true;           // learn log alpha (never alpha itself: that diverges)
  double target_entropy = std::numeric_limits<double>::quiet_NaN();  // NaN: -act_dim
  double log_std_min = -20, log_std_max = 2;
  double actor_output_scale = 1.0;  // < 1 starts the actor's mean near zero (residual policies)
  std::uint64_t seed = 0;           // network initialization
};

struct SacUpdateStats {
  double critic_loss = 0, actor_loss = 0, alpha = 0, entropy = 0, q_mean = 0;
};

// Where the current training episode stands; part of the learner state so a checkpoint resumes it.
template <class Scalar>
struct EpisodeCursor {
  nn::Vec<Scalar> obs;
  double episode_return = 0;
  long episode_length = 0, episodes = 0;
  bool need_reset = true;
};

template <class Scalar>
class Sac {
 public:
  using MatS = nn::Mat<Scalar>;
  using VecS = nn::Vec<Scalar>;
  using RowS = nn::RowVec<Scalar>;

  explicit Sac(SacConfig config) : config_(std::move(config)) {
    auto& c = config_;
    MINNORM_REQUIRE(c.obs_dim >= 1 && c.act_dim >= 1, "Sac: obs_dim ", c.obs_dim, ", act_dim ", c.act_dim);
    MINNORM_REQUIRE(c.batch_size >= 1 && c.updates_per_step >= 0 && c.warmup_steps >= 0, "Sac: batch_size ",
                    c.batch_size, ", updates_per_step ", c.updates_per_step, ", warmup_steps ", c.warmup_steps);
    MINNORM_REQUIRE(c.gamma >= 0 && c.gamma <= 1 && c.tau > 0 && c.tau <= 1 && c.initial_alpha > 0,
                    "Sac: gamma ", c.gamma, ", tau ", c.tau, ", initial_alpha ", c.initial_alpha);
    MINNORM_REQUIRE(c.replay_capacity >= c.batch_size, "Sac: replay_capacity ", c.replay_capacity,
                    " is below batch_size ", c.batch_size);
    if (std::isnan(c.target_entropy)) c.target_entropy = -static_cast<double>(c.act_dim);
    policy::SquashedGaussianConfig pc;
    pc.obs_dim = c.obs_dim, pc.act_dim = c.act_dim, pc.hidden = c.hidden, pc.activation = c.activation;
    pc.layer_norm = c.layer_norm, pc.log_std_min = c.log_std_min, pc.log_std_max = c.log_std_max;
    pc.output_scale = c.actor_output_scale;
    actor_ = policy::SquashedGaussianPolicy<Scalar>(pc);
    nn::MlpConfig qc;
    qc.widths.push_back(c.obs_dim + c.act_dim);
    for (int h : c.hidden) qc.widths.push_back(h);
    qc.widths.push_back(1);
    qc.activation = c.activation, qc.layer_norm = c.layer_norm;
    q1_ = nn::Mlp<Scalar>(qc), q2_ = nn::Mlp<Scalar>(qc);
    Rng init_rng(c.seed);
    actor_.init(init_rng), q1_.init(init_rng), q2_.init(init_rng);
    q1_target_ = q1_, q2_target_ = q2_;
    actor_opt_ = nn::Adam<Scalar>(actor_.net().num_params(), {c.actor_lr});
    q1_opt_ = nn::Adam<Scalar>(q1_.num_params(), {c.critic_lr});
    q2_opt_ = nn::Adam<Scalar>(q2_.num_params(), {c.critic_lr});
    alpha_opt_ = nn::Adam<Scalar>(1, {c.alpha_lr});
    log_alpha_ = VecS::Constant(1, static_cast<Scalar>(std::log(c.initial_alpha)));
    replay_ = ReplayBuffer<Scalar>(c.obs_dim, c.act_dim, c.replay_capacity);
    size_buffers(c.batch_size);
  }

  const SacConfig& config() const { return config_; }
  int obs_dim() const { return config_.obs_dim; }
  int act_dim() const { return config_.act_dim; }

  // A stochastic action in [-1, 1]^act_dim for one observation (exploration).
  template <class DO>
  const VecS& act(const Eigen::MatrixBase<DO>& obs, Rng& rng) {
    check_obs(obs);
    obs1_ = obs.template cast<Scalar>();
    actor_.sample(obs1_, rng, act_batch_);
    act1_ = act_batch_.a.col(0);
    return act1_;
  }
  // tanh(mu(obs)): the evaluation action.
  template <class DO>
  const VecS& act_deterministic(const Eigen::MatrixBase<DO>& obs) {
    check_obs(obs);
    obs1_ = obs.template cast<Scalar>();
    actor_.mean_action(obs1_, act_ws_, act_mat_);
    act1_ = act_mat_.col(0);
    return act1_;
  }
  // A uniform random action in [-1, 1]^act_dim (warm-up).
  const VecS& act_random(Rng& rng) {
    act1_.resize(act_dim());
    for (int i = 0; i < act_dim(); ++i) act1_(i) = static_cast<Scalar>(uniform(rng, -1.0, 1.0));
    return act1_;
  }

  // Store "terminated" only for true ends; a time limit (truncated) must still bootstrap.
  template <class DO, class DA, class DN>
  void add_transition(const Eigen::MatrixBase<DO>& obs, const Eigen::MatrixBase<DA>& action, double reward,
                      const Eigen::MatrixBase<DN>& next_obs, bool terminated) {
    MINNORM_CHECK_FINITE(reward, "Sac::add_transition reward");
    replay_.add(obs, action, reward, next_obs, terminated);
  }

  // One gradient step on a minibatch from the replay (needs at least one stored transition).
  SacUpdateStats update(Rng& rng);

  // Polyak averaging of both target critics.
  void update_targets() {
    const auto tau = static_cast<Scalar>(config_.tau);
    q1_target_.params() = (Scalar(1) - tau) * q1_target_.params() + tau * q1_.params();
    q2_target_.params() = (Scalar(1) - tau) * q2_target_.params() + tau * q2_.params();
  }

  double alpha() const { return std::exp(static_cast<double>(log_alpha_(0))); }
  long long updates() const { return updates_; }
  long long env_steps() const { return env_steps_; }
  long long& env_steps() { return env_steps_; }
  EpisodeCursor<Scalar>& cursor() { return cursor_; }
  ReplayBuffer<Scalar>& replay() { return replay_; }
  const ReplayBuffer<Scalar>& replay() const { return replay_; }
  policy::SquashedGaussianPolicy<Scalar>& actor() { return actor_; }
  const policy::SquashedGaussianPolicy<Scalar>& actor() const { return actor_; }
  nn::Mlp<Scalar>& q1() { return q1_; }
  nn::Mlp<Scalar>& q2() { return q2_; }
  const nn::Mlp<Scalar>& q1_target() const { return q1_target_; }
  const nn::Mlp<Scalar>& q2_target() const { return q2_target_; }
  Scalar log_alpha() const { return log_alpha_(0); }
  // Gradients of the last update, before Adam (for tests and diagnostics).
  const VecS& last_actor_grad() const { return actor_grad_; }
  const VecS& last_q1_grad() const { return q1_grad_; }
  const VecS& last_q2_grad() const { return q2_grad_; }

  // FLOPs of one update (GEMMs only, 2 per multiply-add), for benchmarks. Per sample, in MACs:
  // actor forward on s and s' (2a), its backward (weights a, inputs a - first layer); target
  // critics 2q; critics forward 2q and backward 2 (2q - first layer); actor-loss critics forward 2q
  // and input-only backward 2q.
  double flops_per_update() const {
    const auto& aw = actor_.net().config().widths;
    const auto& qw = q1_.config().widths;
    const double a = actor_.net().macs_per_sample(), q = q1_.macs_per_sample();
    const double a0 = static_cast<double>(aw[0]) * aw[1], q0 = static_cast<double>(qw[0]) * qw[1];
    return 2.0 * config_.batch_size * (4 * a - a0 + 12 * q - 2 * q0);
  }

  // Whole learner state: networks, targets, Adam moments, temperature, counters, episode cursor,
  // and optionally the replay contents. rng_state: the caller's generator (text), may be empty.
  void save(io::CheckpointWriter& w, bool with_replay, const std::string& rng_state = "") const;
  void load(io::CheckpointReader& r);

 private:
  template <class DO>
  void check_obs(const Eigen::MatrixBase<DO>& obs) const {
    MINNORM_REQUIRE(obs.size() == obs_dim(), "Sac: observation has ", obs.size(), " entries, expected ", obs_dim());
  }
  void size_buffers(Eigen::Index B) {
    const int n = obs_dim(), m = act_dim();
    batch_.resize(n, m, B);
    actor_.make_batch(pi_, B), actor_.make_batch(next_pi_, B);
    sa_.resize(n + m, B), next_sa_.resize(n + m, B);
    q1_.make_workspace(q1_ws_, B), q2_.make_workspace(q2_ws_, B);
    q1_.make_workspace(q1t_ws_, B), q2_.make_workspace(q2t_ws_, B);
    target_.resize(1, B), dq1_.resize(1, B), dq2_.resize(1, B), d_logp_.resize(1, B), d_a_.resize(m, B);
    q1_grad_.resize(q1_.num_params()), q2_grad_.resize(q2_.num_params());
    actor_grad_.resize(actor_.net().num_params());
    alpha_grad_.resize(1);
  }

  SacConfig config_;
  policy::SquashedGaussianPolicy<Scalar> actor_;
  nn::Mlp<Scalar> q1_, q2_, q1_target_, q2_target_;
  VecS log_alpha_;
  nn::Adam<Scalar> actor_opt_, q1_opt_, q2_opt_, alpha_opt_;
  ReplayBuffer<Scalar> replay_;
  long long updates_ = 0, env_steps_ = 0;
  EpisodeCursor<Scalar> cursor_;
  // Workspaces of the update (sized once) and of acting (batch 1).
  TransitionBatch<Scalar> batch_;
  policy::SquashedGaussianBatch<Scalar> pi_, next_pi_, act_batch_;
  nn::MlpWorkspace<Scalar> q1_ws_, q2_ws_, q1t_ws_, q2t_ws_, act_ws_;
  MatS sa_, next_sa_, d_a_, obs1_, act_mat_;
  RowS target_, dq1_, dq2_, d_logp_;
  VecS q1_grad_, q2_grad_, actor_grad_, alpha_grad_, act1_;
};

}  // namespace minnorm::learn

#include "minnorm/learn/sac_update.hpp"
