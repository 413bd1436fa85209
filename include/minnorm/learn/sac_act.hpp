// Soft Actor-Critic acting on one observation: a stochastic action (exploration), tanh(mu) (evaluation)
// and a uniform one (warm-up), from a read-only model (sac_model.hpp) into the caller's SacActWorkspace
// (sac_workspace.hpp), so threads that each own their data can act with one model at once.
#pragma once

#include "minnorm/core/random.hpp"
#include "minnorm/core/require.hpp"
#include "minnorm/learn/sac_model.hpp"
#include "minnorm/learn/sac_workspace.hpp"

namespace minnorm {

namespace detail {
template <class Scalar, class DO>
void check_sac_obs(const SacModel<Scalar>& model, const Eigen::MatrixBase<DO>& obs) {
  MINNORM_REQUIRE(obs.size() == model.obs_dim(), "Sac: observation has ", obs.size(), " entries, expected ",
                  model.obs_dim());
}
}  // namespace detail

// A stochastic action in [-1, 1]^act_dim; returns data.action.
template <class Scalar, class DO>
const nn::Vec<Scalar>& sac_act(const SacModel<Scalar>& model, SacActWorkspace<Scalar>& data,
                               const Eigen::MatrixBase<DO>& obs, Rng& rng) {
  detail::check_sac_obs(model, obs);
  data.obs = obs.template cast<Scalar>();
  model.actor.sample(data.obs, rng, data.sample);
  data.action = data.sample.a.col(0);
  return data.action;
}

// tanh(mu(obs)): the evaluation action; returns data.action.
template <class Scalar, class DO>
const nn::Vec<Scalar>& sac_act_deterministic(const SacModel<Scalar>& model, SacActWorkspace<Scalar>& data,
                                             const Eigen::MatrixBase<DO>& obs) {
  detail::check_sac_obs(model, obs);
  data.action = model.actor.mean_action(obs, data.eval).col(0);
  return data.action;
}

// A uniform random action in [-1, 1]^act_dim (warm-up); returns data.action.
template <class Scalar>
const nn::Vec<Scalar>& sac_act_random(const SacModel<Scalar>& model, SacActWorkspace<Scalar>& data, Rng& rng) {
  data.action.resize(model.act_dim());
  for (int i = 0; i < model.act_dim(); ++i) data.action(i) = static_cast<Scalar>(uniform(rng, -1.0, 1.0));
  return data.action;
}

}  // namespace minnorm
