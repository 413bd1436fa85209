// Soft Actor-Critic: the gradient step and the checkpoint of the learner (split from sac.hpp).
// Order as Stable-Baselines3: temperature step (with alpha taken before it), critic step on the
// target y, actor step through the updated critics, then Polyak averaging of the targets.
#pragma once

#include "minnorm/learn/sac.hpp"

namespace minnorm::learn {

template <class Scalar>
SacUpdateStats Sac<Scalar>::update(Rng& rng) {
  const int n = obs_dim(), m = act_dim();
  const Eigen::Index B = config_.batch_size;
  const Scalar inv_b = Scalar(1) / static_cast<Scalar>(B);
  replay_.sample(B, rng, batch_);

  // Actions of the current policy at s (reused by the actor step: the actor has not changed yet).
  actor_.sample(batch_.obs, rng, pi_);
  const Scalar alpha = std::exp(log_alpha_(0));
  const Scalar mean_logp = pi_.log_prob.mean();
  if (config_.auto_alpha) {
    alpha_grad_(0) = -(mean_logp + static_cast<Scalar>(config_.target_entropy));
    alpha_opt_.step(log_alpha_, alpha_grad_);
  }

  // Critic target y = r + gamma (1 - terminated) (min Q'(s', a') - alpha log pi(a'|s')).
  actor_.sample(batch_.next_obs, rng, next_pi_);
  next_sa_.topRows(n) = batch_.next_obs;
  next_sa_.bottomRows(m) = next_pi_.a;
  const MatS& q1n = q1_target_.forward(next_sa_, q1t_ws_);
  const MatS& q2n = q2_target_.forward(next_sa_, q2t_ws_);
  const auto gamma = static_cast<Scalar>(config_.gamma);
  target_.array() = batch_.reward.array() + gamma * (Scalar(1) - batch_.terminated.array()) *
                                                (q1n.array().min(q2n.array()) - alpha * next_pi_.log_prob.array());

  // Critic step: loss 1/2 sum_i mean (Q_i - y)^2, so dL/dQ_i = (Q_i - y) / B.
  sa_.topRows(n) = batch_.obs;
  sa_.bottomRows(m) = batch_.action;
  const MatS& q1v = q1_.forward(sa_, q1_ws_);
  const MatS& q2v = q2_.forward(sa_, q2_ws_);
  dq1_.array() = (q1v.array() - target_.array()) * inv_b;
  dq2_.array() = (q2v.array() - target_.array()) * inv_b;
  SacUpdateStats st;
  st.critic_loss = 0.5 * static_cast<double>(B) * static_cast<double>(dq1_.squaredNorm() + dq2_.squaredNorm());
  st.q_mean = static_cast<double>(q1v.mean());
  q1_.backward(sa_, dq1_, q1_ws_, &q1_grad_);
  q2_.backward(sa_, dq2_, q2_ws_, &q2_grad_);
  q1_opt_.step(q1_.params(), q1_grad_);
  q2_opt_.step(q2_.params(), q2_grad_);

  // Actor step: loss mean(alpha log pi - min_i Q_i(s, a~)), through the updated critics; the min
  // passes its gradient to whichever critic is lower for each sample.
  sa_.bottomRows(m) = pi_.a;
  const MatS& q1p = q1_.forward(sa_, q1_ws_);
  const MatS& q2p = q2_.forward(sa_, q2_ws_);
  dq1_.array() = (q1p.array() <= q2p.array()).template cast<Scalar>() * (-inv_b);
  dq2_.array() = -inv_b - dq1_.array();
  st.actor_loss = static_cast<double>(
      (alpha * pi_.log_prob.array() - q1p.array().min(q2p.array())).mean());
  q1_.backward(sa_, dq1_, q1_ws_, nullptr, true);
  q2_.backward(sa_, dq2_, q2_ws_, nullptr, true);
  d_a_ = q1_ws_.dx.bottomRows(m) + q2_ws_.dx.bottomRows(m);
  d_logp_.setConstant(alpha * inv_b);
  actor_.backward(batch_.obs, d_a_, d_logp_, pi_, actor_grad_);
  actor_opt_.step(actor_.net().params(), actor_grad_);

  update_targets();
  ++updates_;
  st.alpha = static_cast<double>(alpha);
  st.entropy = -static_cast<double>(mean_logp);
  MINNORM_CHECK_FINITE(st.critic_loss, "Sac::update critic loss (update ", updates_, ")");
  MINNORM_CHECK_FINITE(st.actor_loss, "Sac::update actor loss (update ", updates_, ")");
  MINNORM_CHECK_FINITE(log_alpha_(0), "Sac::update log alpha (update ", updates_, ")");
  return st;
}

namespace detail {
template <class Scalar>
void save_adam(io::CheckpointWriter& w, const std::string& name, const nn::Adam<Scalar>& a) {
  w.matrix(name + ".m", a.m());
  w.matrix(name + ".v", a.v());
  w.integer(name + ".t", a.t());
}
template <class Scalar>
void load_adam(io::CheckpointReader& r, const std::string& name, nn::Adam<Scalar>& a) {
  r.matrix(name + ".m", a.m());
  r.matrix(name + ".v", a.v());
  a.t() = r.integer(name + ".t");
}
}  // namespace detail

template <class Scalar>
void Sac<Scalar>::save(io::CheckpointWriter& w, bool with_replay, const std::string& rng_state) const {
  w.text("learner", "sac");
  w.integer("obs_dim", obs_dim());
  w.integer("act_dim", act_dim());
  w.matrix("actor", actor_.net().params());
  w.matrix("q1", q1_.params());
  w.matrix("q2", q2_.params());
  w.matrix("q1_target", q1_target_.params());
  w.matrix("q2_target", q2_target_.params());
  w.matrix("log_alpha", log_alpha_);
  detail::save_adam(w, "actor_adam", actor_opt_);
  detail::save_adam(w, "q1_adam", q1_opt_);
  detail::save_adam(w, "q2_adam", q2_opt_);
  detail::save_adam(w, "alpha_adam", alpha_opt_);
  w.integer("updates", updates_);
  w.integer("env_steps", env_steps_);
  w.integer("cursor.need_reset", cursor_.need_reset ? 1 : 0);
  w.matrix("cursor.obs", cursor_.need_reset ? VecS(VecS::Zero(obs_dim())) : cursor_.obs);
  w.matrix("cursor.return", Eigen::Matrix<double, 1, 1>::Constant(cursor_.episode_return));
  w.integer("cursor.length", cursor_.episode_length);
  w.integer("cursor.episodes", cursor_.episodes);
  w.integer("replay.stored", with_replay ? 1 : 0);
  if (with_replay) {
    const Eigen::Index k = replay_.size();
    w.integer("replay.size", k);
    w.integer("replay.head", replay_.head());
    w.matrix("replay.obs", replay_.obs_storage().leftCols(k));
    w.matrix("replay.action", replay_.action_storage().leftCols(k));
    w.matrix("replay.next_obs", replay_.next_obs_storage().leftCols(k));
    w.matrix("replay.reward", replay_.reward_storage().leftCols(k));
    w.matrix("replay.terminated", replay_.terminated_storage().leftCols(k));
  }
  w.text("rng", rng_state);
}

// Loads into a learner built with the same configuration (shapes are checked record by record).
// Without stored replay contents the buffer is emptied. The generator text saved last is left for
// the caller (load_sac_checkpoint below reads it).
template <class Scalar>
void Sac<Scalar>::load(io::CheckpointReader& r) {
  if (r.text("learner") != "sac") r.fail("not a SAC checkpoint");
  const auto n = r.integer("obs_dim"), m = r.integer("act_dim");
  if (n != obs_dim() || m != act_dim())
    r.fail("saved for obs_dim ", n, ", act_dim ", m, "; this learner has ", obs_dim(), ", ", act_dim());
  r.matrix("actor", actor_.net().params());
  r.matrix("q1", q1_.params());
  r.matrix("q2", q2_.params());
  r.matrix("q1_target", q1_target_.params());
  r.matrix("q2_target", q2_target_.params());
  r.matrix("log_alpha", log_alpha_);
  detail::load_adam(r, "actor_adam", actor_opt_);
  detail::load_adam(r, "q1_adam", q1_opt_);
  detail::load_adam(r, "q2_adam", q2_opt_);
  detail::load_adam(r, "alpha_adam", alpha_opt_);
  updates_ = r.integer("updates");
  env_steps_ = r.integer("env_steps");
  cursor_.need_reset = r.integer("cursor.need_reset") != 0;
  cursor_.obs.resize(obs_dim());
  r.matrix("cursor.obs", cursor_.obs);
  Eigen::Matrix<double, 1, 1> ret;
  r.matrix("cursor.return", ret);
  cursor_.episode_return = ret(0);
  cursor_.episode_length = r.integer("cursor.length");
  cursor_.episodes = r.integer("cursor.episodes");
  if (r.integer("replay.stored") != 0) {
    const auto k = r.integer("replay.size"), head = r.integer("replay.head");
    if (k < 0 || k > replay_.capacity())
      r.fail("replay holds ", k, " transitions, capacity here is ", replay_.capacity());
    MatS tmp;
    RowS row;
    r.matrix("replay.obs", tmp, true);
    if (tmp.rows() != n || tmp.cols() != k) r.fail("replay.obs is ", tmp.rows(), "x", tmp.cols());
    replay_.obs_storage().leftCols(k) = tmp;
    r.matrix("replay.action", tmp, true);
    if (tmp.rows() != m || tmp.cols() != k) r.fail("replay.action is ", tmp.rows(), "x", tmp.cols());
    replay_.action_storage().leftCols(k) = tmp;
    r.matrix("replay.next_obs", tmp, true);
    if (tmp.rows() != n || tmp.cols() != k) r.fail("replay.next_obs is ", tmp.rows(), "x", tmp.cols());
    replay_.next_obs_storage().leftCols(k) = tmp;
    r.matrix("replay.reward", row, true);
    if (row.cols() != k) r.fail("replay.reward has ", row.cols(), " entries");
    replay_.reward_storage().leftCols(k) = row;
    r.matrix("replay.terminated", row, true);
    if (row.cols() != k) r.fail("replay.terminated has ", row.cols(), " entries");
    replay_.terminated_storage().leftCols(k) = row;
    replay_.set_cursor(k, k == replay_.capacity() ? head : k);
  } else {
    replay_.set_cursor(0, 0);
  }
}

// One file per checkpoint: the learner and (optionally) the training generator, so a resumed run
// draws the same numbers as an uninterrupted one.
template <class Scalar>
void save_sac_checkpoint(const std::string& path, const Sac<Scalar>& sac, const Rng* rng, bool with_replay = true) {
  io::CheckpointWriter w;
  std::string rng_text;
  if (rng) {
    std::ostringstream os;
    os << *rng;
    rng_text = os.str();
  }
  sac.save(w, with_replay, rng_text);
  w.save(path);
}

template <class Scalar>
void load_sac_checkpoint(const std::string& path, Sac<Scalar>& sac, Rng* rng) {
  io::CheckpointReader r(path);
  sac.load(r);
  const std::string rng_text = r.text("rng");
  if (rng) {
    if (rng_text.empty()) r.fail("no generator state stored");
    std::istringstream is(rng_text);
    is >> *rng;
    if (!is) r.fail("generator state does not parse");
  }
  if (!r.at_end()) r.fail("trailing records after the generator state");
}

}  // namespace minnorm::learn
