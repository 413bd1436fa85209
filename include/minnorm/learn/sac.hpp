// Soft Actor-Critic with automatic temperature (Haarnoja et al. 2018, "SAC: algorithms and
// applications"), as in Stable-Baselines3: twin critics Q1, Q2 with Polyak targets,
//   y = r + gamma (1 - terminated) (min_i Q'_i(s', a') - alpha log pi(a'|s')),  a' ~ pi(.|s'),
//   critic loss 1/2 sum_i mean (Q_i(s, a) - y)^2, actor loss mean(alpha log pi(a~|s) - min_i Q_i(s, a~)),
//   temperature loss -log_alpha mean(log pi + H), H = -dim(A). Networks are batch-major MLPs (nn/).
// Sac is a facade over the split pieces, one header each: sac_config (hyper-parameters), sac_model
// (networks: what a trained policy is), sac_state (Adams, replay, counters, episode cursor), sac_data
// (workspaces, one per caller), sac_act / sac_update (free functions on those) and sac_checkpoint.
#pragma once

#include <string>

#include "minnorm/io/checkpoint.hpp"
#include "minnorm/learn/sac_act.hpp"
#include "minnorm/learn/sac_checkpoint.hpp"
#include "minnorm/learn/sac_config.hpp"
#include "minnorm/learn/sac_model.hpp"
#include "minnorm/learn/sac_state.hpp"
#include "minnorm/learn/sac_update.hpp"
#include "minnorm/learn/sac_workspace.hpp"

namespace minnorm {

// One learner on one thread: it owns a model, its training state and one set of workspaces. To act
// on several threads, share model() read-only and give each thread its own SacActWorkspace (sac_act.hpp).
template <class Scalar>
class Sac {
 public:
  using MatS = nn::Mat<Scalar>;
  using VecS = nn::Vec<Scalar>;
  using RowS = nn::RowVec<Scalar>;

  explicit Sac(SacConfig config)
      : config_(resolved_sac_config(std::move(config))),
        model_(config_),
        state_(config_, model_),
        update_data_(config_, model_),
        act_data_(model_) {}

  const SacConfig& config() const { return config_; }
  int obs_dim() const { return config_.obs_dim; }
  int act_dim() const { return config_.act_dim; }

  // The pieces. Training loops (sac_train.hpp) advance state(); tests and tools may edit model().
  SacModel<Scalar>& model() { return model_; }
  const SacModel<Scalar>& model() const { return model_; }
  SacState<Scalar>& state() { return state_; }
  const SacState<Scalar>& state() const { return state_; }

  // A stochastic action in [-1, 1]^act_dim for one observation (exploration).
  template <class DO>
  const VecS& act(const Eigen::MatrixBase<DO>& obs, Rng& rng) {
    return sac_act(model_, act_data_, obs, rng);
  }
  // tanh(mu(obs)): the evaluation action.
  template <class DO>
  const VecS& act_deterministic(const Eigen::MatrixBase<DO>& obs) {
    return sac_act_deterministic(model_, act_data_, obs);
  }
  // A uniform random action in [-1, 1]^act_dim (warm-up).
  const VecS& act_random(Rng& rng) { return sac_act_random(model_, act_data_, rng); }

  // Store "terminated" only for true ends; a time limit (truncated) must still bootstrap.
  template <class DO, class DA, class DN>
  void add_transition(const Eigen::MatrixBase<DO>& obs, const Eigen::MatrixBase<DA>& action, double reward,
                      const Eigen::MatrixBase<DN>& next_obs, bool terminated) {
    MINNORM_CHECK_FINITE(reward, "Sac::add_transition reward");
    state_.replay.add(obs, action, reward, next_obs, terminated);
  }

  // One gradient step on a minibatch from the replay (needs at least one stored transition).
  SacUpdateStats update(Rng& rng) { return sac_update(config_, model_, state_, update_data_, rng); }
  // Polyak averaging of both target critics.

  double alpha() const { return model_.alpha(); }
  long long updates() const { return state_.updates; }
  long long env_steps() const { return state_.env_steps; }
  const EpisodeCursor<Scalar>& cursor() const { return state_.cursor; }
  const ReplayBuffer<Scalar>& replay() const { return state_.replay; }
  const SquashedGaussianPolicy<Scalar>& actor() const { return model_.actor; }
  const nn::Mlp<Scalar>& q1() const { return model_.q1; }
  const nn::Mlp<Scalar>& q2() const { return model_.q2; }
  const nn::Mlp<Scalar>& q1_target() const { return model_.q1_target; }
  const nn::Mlp<Scalar>& q2_target() const { return model_.q2_target; }
  Scalar log_alpha() const { return model_.log_alpha(0); }
  // Gradients of the last update, before Adam (for tests and diagnostics).
  const VecS& last_actor_grad() const { return update_data_.actor_grad; }
  const VecS& last_q1_grad() const { return update_data_.q1_grad; }
  const VecS& last_q2_grad() const { return update_data_.q2_grad; }

  // FLOPs of one update (GEMMs only), for benchmarks: SacModel::flops_per_update at this batch size.
  double flops_per_update() const { return model_.flops_per_update(config_.batch_size); }

  // Whole learner state (sac_checkpoint.hpp): rng_state is the caller's generator (text), may be empty.
  void save(io::CheckpointWriter& w, bool with_replay, const std::string& rng_state = "") const {
    save_sac(w, model_, state_, with_replay, rng_state);
  }
  // Loads into a learner of the same configuration; the generator text stored last is read and dropped
  // (load_sac_checkpoint restores it).
  void load(io::CheckpointReader& r) { load_sac(r, model_, state_); }

 private:
  SacConfig config_;
  SacModel<Scalar> model_;
  SacState<Scalar> state_;
  SacUpdateWorkspace<Scalar> update_data_;
  SacActWorkspace<Scalar> act_data_;
};

template <class Scalar>
void save_sac_checkpoint(const std::string& path, const Sac<Scalar>& sac, const Rng* rng, bool with_replay = true) {
  save_sac_checkpoint(path, sac.model(), sac.state(), rng, with_replay);
}

template <class Scalar>
void load_sac_checkpoint(const std::string& path, Sac<Scalar>& sac, Rng* rng) {
  load_sac_checkpoint(path, sac.model(), sac.state(), rng);
}

}  // namespace minnorm
