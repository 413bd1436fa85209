// Soft Actor-Critic's workspaces, separate from the model (sac_model.hpp) as in Crocoddyl's
// model/data split: SacUpdateWorkspace for a gradient step, SacActWorkspace for acting. Each caller makes its
// own, so one read-only model can act on several threads; sized once, they never allocate again.
#pragma once

#include "minnorm/learn/replay_buffer.hpp"
#include "minnorm/learn/sac_config.hpp"
#include "minnorm/learn/sac_model.hpp"
#include "minnorm/policy/squashed_gaussian.hpp"

namespace minnorm {

// Everything one update (sac_update.hpp) writes besides the model and state; the gradients of the
// last update stay here (before Adam) for tests and diagnostics.
template <class Scalar>
struct SacUpdateWorkspace {
  using MatS = nn::Mat<Scalar>;
  using VecS = nn::Vec<Scalar>;
  using RowS = nn::RowVec<Scalar>;

  TransitionBatch<Scalar> batch;
  SquashedGaussianSampleWorkspace<Scalar> pi, next_pi;  // actions at s and at s'
  nn::MlpWorkspace<Scalar> q1_ws, q2_ws, q1t_ws, q2t_ws;
  MatS sa, next_sa, d_a;  // (s; a), (s'; a'), dL/da
  RowS target, dq1, dq2, d_logp;
  VecS q1_grad, q2_grad, actor_grad, alpha_grad;

  SacUpdateWorkspace() = default;
  // Sized for config.batch_size and `model`'s networks.
  SacUpdateWorkspace(const SacConfig& c, const SacModel<Scalar>& model) {
    const int n = c.obs_dim, m = c.act_dim;
    const Eigen::Index B = c.batch_size;
    batch.resize(n, m, B);
    model.actor.make_batch(pi, B), model.actor.make_batch(next_pi, B);
    sa.resize(n + m, B), next_sa.resize(n + m, B);
    model.q1.make_workspace(q1_ws, B), model.q2.make_workspace(q2_ws, B);
    model.q1.make_workspace(q1t_ws, B), model.q2.make_workspace(q2t_ws, B);
    target.resize(1, B), dq1.resize(1, B), dq2.resize(1, B), d_logp.resize(1, B), d_a.resize(m, B);
    q1_grad.resize(model.q1.num_params()), q2_grad.resize(model.q2.num_params());
    actor_grad.resize(model.actor.net().num_params());
    alpha_grad.resize(1);
  }
};

// Acting on one observation (sac_act.hpp): the stochastic sample's batch of 1, the deterministic
// evaluation's workspace, and the returned action.
template <class Scalar>
struct SacActWorkspace {
  SquashedGaussianSampleWorkspace<Scalar> sample;
  SquashedGaussianEvalWorkspace<Scalar> eval;
  nn::Mat<Scalar> obs;  // obs_dim x 1
  nn::Vec<Scalar> action;

  SacActWorkspace() = default;
  explicit SacActWorkspace(const SacModel<Scalar>& model) {
    model.actor.make_batch(sample, 1);
    model.actor.net().make_workspace(eval.net, 1);
    obs.resize(model.obs_dim(), 1);
    action.resize(model.act_dim());
  }
};

}  // namespace minnorm
