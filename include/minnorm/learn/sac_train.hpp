// The generic SAC training loop over any Environment (core/concepts.hpp), and deterministic
// evaluation. Each env step: act (uniform random during warm-up), step, store (s, a, r, s',
// terminated), then updates_per_step gradient steps; a truncated episode is reset but bootstraps.
#pragma once

#include <type_traits>
#include <vector>

#include "minnorm/core/callbacks.hpp"
#include "minnorm/core/concepts.hpp"
#include "minnorm/learn/sac.hpp"

namespace minnorm {

// What a callback's end_step(sac, info) sees after every env step (core/callbacks.hpp).
struct SacStepInfo {
  long long env_step = 0;  // env steps so far (this one included)
  double reward = 0;
  bool episode_end = false;   // terminated or truncated at this step
  double episode_return = 0;  // of the episode that just ended (when episode_end)
  long episode_length = 0;
  long episodes = 0;                       // finished so far
  const SacUpdateStats* update = nullptr;  // last gradient step of this env step, if any
};

namespace detail {
template <class Obs, class Scalar>
nn::Vec<Scalar> to_vec(const Obs& o) {
  return nn::Vec<Scalar>(o.template cast<Scalar>());
}
}  // namespace detail

// Runs `steps` environment steps (continuing the learner's current episode, if any); returns the number run
// (fewer if a callback's end_step(sac, info) returned true). Observations and actions of E must be Eigen column
// vectors. The env is reset lazily (at the first step of an episode), so training split into several calls gives
// the same numbers as one call.
template <class Scalar, Environment E, class... Callbacks>
requires(EndStepCallback<std::remove_reference_t<Callbacks>, Sac<Scalar>, SacStepInfo>&&...) long long train_sac(
    Sac<Scalar>& sac, E& env, long long steps, Rng& rng, Callbacks&&... callbacks) {
  MINNORM_REQUIRE(env.observation_dim() == sac.obs_dim() && env.action_dim() == sac.act_dim(),
                  "train: environment has obs ", env.observation_dim(), ", act ", env.action_dim(),
                  "; learner expects ", sac.obs_dim(), ", ", sac.act_dim());
  SacState<Scalar>& st = sac.state();
  EpisodeCursor<Scalar>& cur = st.cursor;
  const auto& cfg = sac.config();
  for (long long k = 0; k < steps; ++k) {
    if (cur.need_reset) {
      cur.obs = detail::to_vec<typename E::Observation, Scalar>(env.reset(rng));
      cur.episode_return = 0, cur.episode_length = 0, cur.need_reset = false;
    }
    const bool warm = st.env_steps < cfg.warmup_steps;
    const nn::Vec<Scalar> a = warm ? sac.act_random(rng) : sac.act(cur.obs, rng);
    const typename E::Action action = a.template cast<double>();
    const StepResult<typename E::Observation> r = env.step(action);
    const nn::Vec<Scalar> next = detail::to_vec<typename E::Observation, Scalar>(r.observation);
    MINNORM_CHECK_FINITE(next, "train: observation after env step ", st.env_steps);
    sac.add_transition(cur.obs, a, r.reward, next, r.terminated);
    ++st.env_steps;
    cur.episode_return += r.reward;
    ++cur.episode_length;

    SacStepInfo info;
    SacUpdateStats stats;
    if (st.env_steps >= cfg.warmup_steps && st.replay.size() >= cfg.batch_size) {
      for (int u = 0; u < cfg.updates_per_step; ++u) stats = sac.update(rng);
      if (cfg.updates_per_step > 0) info.update = &stats;
    }
    info.env_step = st.env_steps;
    info.reward = r.reward;
    if (r.terminated || r.truncated) {
      info.episode_end = true;
      info.episode_return = cur.episode_return;
      info.episode_length = cur.episode_length;
      ++cur.episodes;
      cur.need_reset = true;
    } else {
      cur.obs = next;
    }
    info.episodes = cur.episodes;
    if (end_step_all(sac, info, callbacks...)) return k + 1;
  }
  return steps;
}

// Returns of `episodes` episodes with the deterministic action tanh(mu); use a separate env and
// generator so evaluation does not disturb training. max_steps guards environments without a limit.
template <class Scalar, Environment E>
std::vector<double> evaluate_sac(Sac<Scalar>& sac, E& env, int episodes, Rng& rng, long max_steps = 1'000'000) {
  std::vector<double> returns;
  for (int e = 0; e < episodes; ++e) {
    nn::Vec<Scalar> obs = detail::to_vec<typename E::Observation, Scalar>(env.reset(rng));
    double ret = 0;
    for (long t = 0; t < max_steps; ++t) {
      const typename E::Action action = sac.act_deterministic(obs).template cast<double>();
      const auto r = env.step(action);
      ret += r.reward;
      if (r.terminated || r.truncated) break;
      obs = detail::to_vec<typename E::Observation, Scalar>(r.observation);
    }
    returns.push_back(ret);
  }
  return returns;
}

}  // namespace minnorm
