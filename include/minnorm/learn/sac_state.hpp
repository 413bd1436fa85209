// What Soft Actor-Critic's training carries besides the model (sac_model.hpp): the four Adam
// states, the replay buffer, the update and env-step counters and the episode cursor (SacState).
// Together with the model this is everything a checkpoint (sac_checkpoint.hpp) saves.
#pragma once

#include "minnorm/learn/replay_buffer.hpp"
#include "minnorm/learn/sac_config.hpp"
#include "minnorm/learn/sac_model.hpp"
#include "minnorm/nn/adam.hpp"

namespace minnorm {

// Where the current training episode stands; part of the learner state so a checkpoint resumes it.
template <class Scalar>
struct EpisodeCursor {
  nn::Vec<Scalar> obs;
  double episode_return = 0;
  long episode_length = 0, episodes = 0;
  bool need_reset = true;
};

template <class Scalar>
struct SacState {
  nn::Adam<Scalar> actor_opt, q1_opt, q2_opt, alpha_opt;
  ReplayBuffer<Scalar> replay;
  long long updates = 0, env_steps = 0;
  EpisodeCursor<Scalar> cursor;

  SacState() = default;
  // Fresh optimizers sized for `model`'s networks, an empty replay; `config` as from resolved_sac_config.
  SacState(const SacConfig& c, const SacModel<Scalar>& model)
      : actor_opt(model.actor.net().num_params(), {c.actor_lr}),
        q1_opt(model.q1.num_params(), {c.critic_lr}),
        q2_opt(model.q2.num_params(), {c.critic_lr}),
        alpha_opt(1, {c.alpha_lr}),
        replay(c.obs_dim, c.act_dim, c.replay_capacity) {}
};

}  // namespace minnorm
