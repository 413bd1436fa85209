// Soft Actor-Critic's gradient step as a free function of (config, model, state, data), in the order
// of Stable-Baselines3: temperature step (with alpha taken before it), critic step on the target y,
// actor step through the updated critics, then Polyak averaging of the targets. Losses: sac.hpp.
#pragma once

#include <cmath>

#include "minnorm/core/random.hpp"
#include "minnorm/core/require.hpp"
#include "minnorm/learn/sac_config.hpp"
#include "minnorm/learn/sac_model.hpp"
#include "minnorm/learn/sac_state.hpp"
#include "minnorm/learn/sac_workspace.hpp"

namespace minnorm {

struct SacUpdateStats {
  double critic_loss = 0, actor_loss = 0, alpha = 0, entropy = 0, q_mean = 0;
};

// Polyak averaging of both target critics: target <- (1 - tau) target + tau online.
template <class Scalar>
void sac_update_targets(SacModel<Scalar>& model, double tau) {
  const auto t = static_cast<Scalar>(tau);
  model.q1_target.params() = (Scalar(1) - t) * model.q1_target.params() + t * model.q1.params();
  model.q2_target.params() = (Scalar(1) - t) * model.q2_target.params() + t * model.q2.params();
}

// One gradient step on a minibatch of state.replay (needs at least one stored transition); `data`
// sized for this config and model (SacUpdateWorkspace's constructor).
template <class Scalar>
SacUpdateStats sac_update(const SacConfig& config, SacModel<Scalar>& model, SacState<Scalar>& state,
                          SacUpdateWorkspace<Scalar>& d, Rng& rng) {
  using MatS = nn::Mat<Scalar>;
  const int n = model.obs_dim(), m = model.act_dim();
  const Eigen::Index B = config.batch_size;
  const Scalar inv_b = Scalar(1) / static_cast<Scalar>(B);
  auto& actor = model.actor;
  state.replay.sample(B, rng, d.batch);

  // Actions of the current policy at s (reused by the actor step: the actor has not changed yet).
  actor.sample(d.batch.obs, rng, d.pi);
  const Scalar alpha = std::exp(model.log_alpha(0));
  const Scalar mean_logp = d.pi.log_prob.mean();
  if (config.auto_alpha) {
    d.alpha_grad(0) = -(mean_logp + static_cast<Scalar>(config.target_entropy));
    state.alpha_opt.step(model.log_alpha, d.alpha_grad);
  }

  // Critic target y = r + gamma (1 - terminated) (min Q'(s', a') - alpha log pi(a'|s')).
  actor.sample(d.batch.next_obs, rng, d.next_pi);
  d.next_sa.topRows(n) = d.batch.next_obs;
  d.next_sa.bottomRows(m) = d.next_pi.a;
  const MatS& q1n = model.q1_target.forward(d.next_sa, d.q1t_ws);
  const MatS& q2n = model.q2_target.forward(d.next_sa, d.q2t_ws);
  const auto gamma = static_cast<Scalar>(config.gamma);
  d.target.array() = d.batch.reward.array() + gamma * (Scalar(1) - d.batch.terminated.array()) *
                                                  (q1n.array().min(q2n.array()) - alpha * d.next_pi.log_prob.array());

  // Critic step: loss 1/2 sum_i mean (Q_i - y)^2, so dL/dQ_i = (Q_i - y) / B.
  d.sa.topRows(n) = d.batch.obs;
  d.sa.bottomRows(m) = d.batch.action;
  const MatS& q1v = model.q1.forward(d.sa, d.q1_ws);
  const MatS& q2v = model.q2.forward(d.sa, d.q2_ws);
  d.dq1.array() = (q1v.array() - d.target.array()) * inv_b;
  d.dq2.array() = (q2v.array() - d.target.array()) * inv_b;
  SacUpdateStats st;
  st.critic_loss = 0.5 * static_cast<double>(B) * static_cast<double>(d.dq1.squaredNorm() + d.dq2.squaredNorm());
  st.q_mean = static_cast<double>(q1v.mean());
  model.q1.backward(d.sa, d.dq1, d.q1_ws, &d.q1_grad);
  model.q2.backward(d.sa, d.dq2, d.q2_ws, &d.q2_grad);
  state.q1_opt.step(model.q1.params(), d.q1_grad);
  state.q2_opt.step(model.q2.params(), d.q2_grad);

  // Actor step: loss mean(alpha log pi - min_i Q_i(s, a~)), through the updated critics; the min
  // passes its gradient to whichever critic is lower for each sample.
  d.sa.bottomRows(m) = d.pi.a;
  const MatS& q1p = model.q1.forward(d.sa, d.q1_ws);
  const MatS& q2p = model.q2.forward(d.sa, d.q2_ws);
  d.dq1.array() = (q1p.array() <= q2p.array()).template cast<Scalar>() * (-inv_b);
  d.dq2.array() = -inv_b - d.dq1.array();
  st.actor_loss = static_cast<double>((alpha * d.pi.log_prob.array() - q1p.array().min(q2p.array())).mean());
  model.q1.backward(d.sa, d.dq1, d.q1_ws, nullptr, true);
  model.q2.backward(d.sa, d.dq2, d.q2_ws, nullptr, true);
  d.d_a = d.q1_ws.dx.bottomRows(m) + d.q2_ws.dx.bottomRows(m);
  d.d_logp.setConstant(alpha * inv_b);
  actor.backward(d.batch.obs, d.d_a, d.d_logp, d.pi, d.actor_grad);
  state.actor_opt.step(actor.net().params(), d.actor_grad);

  sac_update_targets(model, config.tau);
  ++state.updates;
  st.alpha = static_cast<double>(alpha);
  st.entropy = -static_cast<double>(mean_logp);
  MINNORM_CHECK_FINITE(st.critic_loss, "Sac::update critic loss (update ", state.updates, ")");
  MINNORM_CHECK_FINITE(st.actor_loss, "Sac::update actor loss (update ", state.updates, ")");
  MINNORM_CHECK_FINITE(model.log_alpha(0), "Sac::update log alpha (update ", state.updates, ")");
  return st;
}

}  // namespace minnorm
