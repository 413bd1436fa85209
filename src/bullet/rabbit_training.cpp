// Training the RABBIT residual with SAC, evaluation walks and the walks of the final comparison
// (minnorm_bullet/rabbit_training.hpp).
#include "minnorm_bullet/rabbit_training.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <utility>
#include <vector>

#include "minnorm/io/cli.hpp"
#include "minnorm/learn/sac_train.hpp"

namespace minnorm::bullet {

learn::SacConfig rabbit_sac_config(std::uint64_t seed) {
  learn::SacConfig c;
  c.obs_dim = rabbit_obs_dim, c.act_dim = 4;
  c.hidden = {64, 64};
  c.activation = nn::Activation::tanh, c.layer_norm = true;
  c.warmup_steps = 1000;
  c.replay_capacity = 100'000;
  c.actor_output_scale = 1e-3;
  c.seed = seed;
  return c;
}

WalkResult rabbit_walk(const RabbitEnvConfig& ec, const WalkController& c, const Q& q0, const Q& qdot0, int max_steps,
                       bool record) {
  RabbitPlant plant(ec.base_model.scaled(ec.plant_mass_scale), ec.plant);
  plant.set_state(q0, qdot0);
  WalkConfig wc;
  wc.max_steps = max_steps;
  wc.torque_limit = ec.torque_limit;
  wc.record = record;
  const rabbit::ControllerConfig cc = RabbitEnv::nominal_config(ec);
  const rabbit::RabbitController meter(ec.base_model, ec.plant.gait, cc);
  return walk(plant, c, ec.plant.gait, meter.clf(), wc);
}

void load_policy_flag(const std::string& flag, const std::string& path, learn::Sac<float>& sac) {
  try {
    learn::load_sac_checkpoint(path, sac, nullptr);
  } catch (const io::CheckpointError& e) {
    throw io::UsageError(flag + ": " + e.what());
  }
}

WalkController learned_walk_controller(const learn::Sac<float>& sac, const RabbitEnvConfig& ec) {
  auto ctrl = std::make_shared<LearnedRabbitController<float>>(sac.actor(), ec.plant.gait, ec.residual_limit,
                                                               ec.torque_limit, ec.base_model);
  return [ctrl](const Q& q, const Q& v) { return ctrl->act(q, v); };
}

RabbitTrainResult train_rabbit(learn::Sac<float>& sac, const RabbitTrainConfig& cfg,
                               const RabbitTrainProgress& on_progress) {
  using clock = std::chrono::steady_clock;
  const auto wall0 = clock::now();
  RabbitTrainResult res;
  RabbitEnv env(cfg.env);
  Rng rng(cfg.seed);
  const rabbit::Model plant_model = cfg.env.base_model.scaled(cfg.env.plant_mass_scale);
  std::vector<std::pair<Q, Q>> starts;
  for (std::uint64_t s : cfg.eval_start_seeds) {
    Q q, v;
    perturbed_start(plant_model, cfg.env.plant.gait, s, cfg.eval_sq, cfg.eval_sv, q, v);
    starts.emplace_back(q, v);
  }
  double ep_reward = 0, recent = 0;
  long ep_len = 0, recent_n = 0;
  int last_walk = -1;
  auto run_eval = [&](long long step) {
    const auto t0 = clock::now();
    RabbitEvalPoint e;
    e.env_step = step;
    const WalkController c = learned_walk_controller(sac, cfg.env);
    for (const auto& [q, v] : starts) {
      const WalkResult w = rabbit_walk(cfg.env, c, q, v, cfg.eval_walk_steps, false);
      e.steps_walked.push_back(w.steps_walked);
      e.score += w.steps_walked;
      res.eval_env_steps += std::lround(w.sim_seconds / RabbitPlant::dt);
    }
    // Ties go to the later policy (trained on more data).
    if (e.score >= res.best_score) {
      e.kept = true;
      res.best_score = e.score;
      res.best_at = step;
      if (!cfg.best_path.empty()) learn::save_sac_checkpoint(cfg.best_path, sac, nullptr, false);
    }
    last_walk = e.steps_walked.empty() ? -1 : *std::min_element(e.steps_walked.begin(), e.steps_walked.end());
    res.evals.push_back(e);
    res.eval_seconds += std::chrono::duration<double>(clock::now() - t0).count();
  };
  const long long warmup = sac.config().warmup_steps;
  const auto train0 = clock::now();
  learn::train(sac, env, cfg.env_steps, rng, [&](const learn::SacStepInfo& info) {
    ep_reward += info.reward;
    ++ep_len;
    recent += info.reward;
    ++recent_n;
    if (info.episode_end) {
      RabbitCurvePoint p;
      p.env_step = info.env_step, p.episode = info.episodes, p.episode_return = info.episode_return;
      p.length = info.episode_length, p.mean_reward = info.episode_return / std::max(1L, info.episode_length);
      p.fell = env.last_step().fell, p.stepped = env.last_step().stepped;
      res.curve.push_back(p);
      ep_reward = 0, ep_len = 0;
    }
    const long long k = info.env_step;
    if (k >= warmup && (k - warmup) % cfg.eval_interval == 0 && k != cfg.env_steps) run_eval(k);
    if (k % 250 == 0) {
      if (on_progress) on_progress(k, info.episodes, recent / std::max(1L, recent_n), last_walk);
      recent = 0, recent_n = 0;
    }
  });
  const double train_loop = std::chrono::duration<double>(clock::now() - train0).count();
  const double eval_in_loop = res.eval_seconds;
  run_eval(sac.env_steps());
  res.env_steps = sac.env_steps();
  res.updates = sac.updates();
  res.plant_seconds = env.plant_seconds();
  res.controller_seconds = env.controller_seconds();
  // What is left of the training loop: SAC acting and updates (and the loop's bookkeeping).
  res.sac_seconds = train_loop - res.plant_seconds - res.controller_seconds - eval_in_loop;
  res.wall_seconds = std::chrono::duration<double>(clock::now() - wall0).count();
  return res;
}

}  // namespace minnorm::bullet
