// What a trained Soft Actor-Critic is: the actor, the twin critics, their Polyak targets and the
// log temperature (SacModel). Only parameters: optimizer moments, replay and counters are in
// sac_state.hpp, workspaces in sac_workspace.hpp, so a model can be copied, saved and evaluated alone.
#pragma once

#include <cmath>

#include "minnorm/core/random.hpp"
#include "minnorm/learn/sac_config.hpp"
#include "minnorm/nn/mlp.hpp"
#include "minnorm/policy/squashed_gaussian.hpp"

namespace minnorm {

// The actor's shape of a SAC configuration (SacModel's actor, and what load_sac_actor builds).
inline SquashedGaussianConfig sac_actor_config(const SacConfig& c) {
  SquashedGaussianConfig pc;
  pc.obs_dim = c.obs_dim, pc.act_dim = c.act_dim, pc.hidden = c.hidden, pc.activation = c.activation;
  pc.layer_norm = c.layer_norm, pc.log_std_min = c.log_std_min, pc.log_std_max = c.log_std_max;
  pc.output_scale = c.actor_output_scale;
  return pc;
}

// A fresh actor exactly as SacModel(c) initializes its own (the first draws of Rng(c.seed)).
template <class Scalar>
SquashedGaussianPolicy<Scalar> make_sac_actor(const SacConfig& c) {
  SquashedGaussianPolicy<Scalar> a(sac_actor_config(c));
  Rng init_rng(c.seed);
  a.init(init_rng);
  return a;
}

template <class Scalar>
struct SacModel {
  using VecS = nn::Vec<Scalar>;

  SquashedGaussianPolicy<Scalar> actor;
  nn::Mlp<Scalar> q1, q2, q1_target, q2_target;  // Q(s, a) on the stacked (s; a)
  VecS log_alpha;                                // 1 entry: the temperature is learned in log space

  SacModel() = default;
  // Networks initialized from config.seed (actor, then q1, then q2, from one generator); targets start
  // equal to the critics. `config` as from resolved_sac_config.
  explicit SacModel(const SacConfig& c) {
    actor = SquashedGaussianPolicy<Scalar>(sac_actor_config(c));
    nn::MlpConfig qc;
    qc.widths.push_back(c.obs_dim + c.act_dim);
    for (int h : c.hidden) qc.widths.push_back(h);
    qc.widths.push_back(1);
    qc.activation = c.activation, qc.layer_norm = c.layer_norm;
    q1 = nn::Mlp<Scalar>(qc), q2 = nn::Mlp<Scalar>(qc);
    Rng init_rng(c.seed);
    actor.init(init_rng), q1.init(init_rng), q2.init(init_rng);
    q1_target = q1, q2_target = q2;
    log_alpha = VecS::Constant(1, static_cast<Scalar>(std::log(c.initial_alpha)));
  }

  int obs_dim() const { return actor.obs_dim(); }
  int act_dim() const { return actor.act_dim(); }
  double alpha() const { return std::exp(static_cast<double>(log_alpha(0))); }

  // FLOPs of one update of a batch (GEMMs only, 2 per multiply-add), for benchmarks. Per sample, in
  // MACs: actor forward on s and s' (2a), its backward (weights a, inputs a - first layer); target
  // critics 2q; critics forward 2q and backward 2 (2q - first layer); actor-loss critics forward 2q
  // and input-only backward 2q.
  double flops_per_update(Eigen::Index batch) const {
    const auto& aw = actor.net().config().widths;
    const auto& qw = q1.config().widths;
    const double a = actor.net().macs_per_sample(), q = q1.macs_per_sample();
    const double a0 = static_cast<double>(aw[0]) * aw[1], q0 = static_cast<double>(qw[0]) * qw[1];
    return 2.0 * static_cast<double>(batch) * (4 * a - a0 + 12 * q - 2 * q0);
  }
};

}  // namespace minnorm
