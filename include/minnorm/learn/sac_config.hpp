// Soft Actor-Critic's hyper-parameters (SacConfig) and their check: what every other SAC header
// (sac_model, sac_state, sac_data, sac_update) is built from. No networks or state here.
#pragma once

#include <cmath>
#include <cstdint>
#include <limits>
#include <utility>
#include <vector>

#include "minnorm/core/require.hpp"
#include "minnorm/nn/activations.hpp"

namespace minnorm {

// Every hyper-parameter, with SB3's defaults unless said otherwise.
struct SacConfig {
  int obs_dim = 1, act_dim = 1;
  std::vector<int> hidden = {64, 64};                // actor and critics (RABBIT: 2 x 64)
  nn::Activation activation = nn::Activation::tanh;  // RABBIT's tanh (SB3 uses relu)
  bool layer_norm = true;                            // RABBIT's layer normalization
  double actor_lr = 3e-4, critic_lr = 3e-4, alpha_lr = 3e-4;
  double gamma = 0.99;
  double tau = 0.005;  // Polyak: target <- (1 - tau) target + tau online, every update
  int batch_size = 256;
  long replay_capacity = 100'000;  // SB3: 1e6; 1e5 covers every run here without eviction
  long warmup_steps = 1000;        // uniform random actions and no updates before this many env steps
  int updates_per_step = 1;        // gradient steps per env step after warm-up
  double initial_alpha = 1.0;      // SB3 "auto" starts at 1
  bool auto_alpha = true;          // learn log alpha (never alpha itself: that diverges)
  double target_entropy = std::numeric_limits<double>::quiet_NaN();  // NaN: -act_dim
  double log_std_min = -20, log_std_max = 2;
  double actor_output_scale = 1.0;  // < 1 starts the actor's mean near zero (residual policies)
  std::uint64_t seed = 0;           // network initialization
};

// Bytes a Sac<Scalar> of config c takes, about (for refusing a run up front): the actor and both critics
// with gradients and Adam's two moments, the two target critics, the replay buffer and the minibatch
// activations (forward and backward, a few copies of batch x width per layer and network).
inline double sac_memory_bytes(const SacConfig& c, double scalar_bytes) {
  const auto mlp = [&](double in, double out) {
    double params = 0, width = 0, prev = in;
    for (int h : c.hidden) params += (prev + 3) * h, width += h, prev = h;  // weights, bias, LayerNorm
    return std::pair<double, double>{params + (prev + 1) * out, width};
  };
  const auto [actor, actor_width] = mlp(c.obs_dim, 2.0 * c.act_dim);
  const auto [critic, critic_width] = mlp(c.obs_dim + c.act_dim, 1);
  const double params = 4 * (actor + 2 * critic) + 2 * critic;
  const double replay = static_cast<double>(c.replay_capacity) * (2.0 * c.obs_dim + c.act_dim + 2);
  const double activations = 8.0 * c.batch_size * (actor_width + 4 * critic_width);
  return scalar_bytes * (params + activations) + 8.0 * replay;
}

// The configuration as the learner uses it: checked, and the NaN target entropy resolved to -act_dim.
// The model, state and data take a resolved configuration, so each check lives here once.
inline SacConfig resolved_sac_config(SacConfig c) {
  MINNORM_REQUIRE(c.obs_dim >= 1 && c.act_dim >= 1, "Sac: obs_dim ", c.obs_dim, ", act_dim ", c.act_dim);
  MINNORM_REQUIRE(c.batch_size >= 1 && c.updates_per_step >= 0 && c.warmup_steps >= 0, "Sac: batch_size ", c.batch_size,
                  ", updates_per_step ", c.updates_per_step, ", warmup_steps ", c.warmup_steps);
  MINNORM_REQUIRE(c.gamma >= 0 && c.gamma <= 1 && c.tau > 0 && c.tau <= 1 && c.initial_alpha > 0, "Sac: gamma ",
                  c.gamma, ", tau ", c.tau, ", initial_alpha ", c.initial_alpha);
  MINNORM_REQUIRE(c.replay_capacity >= c.batch_size, "Sac: replay_capacity ", c.replay_capacity,
                  " is below batch_size ", c.batch_size);
  if (std::isnan(c.target_entropy)) c.target_entropy = -static_cast<double>(c.act_dim);
  return c;
}

}  // namespace minnorm
