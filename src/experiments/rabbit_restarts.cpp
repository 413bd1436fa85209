// Best of several train_rabbit runs (minnorm_experiments/rabbit_restarts.hpp).
#include "minnorm_experiments/rabbit_restarts.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>

#include "minnorm/core/periodicity.hpp"
#include "minnorm/core/require.hpp"
#include "minnorm/io/csv.hpp"
#include "minnorm_bullet/rabbit_policy_file.hpp"

namespace minnorm::experiments {

RabbitScreen screen_rabbit_policy(const SquashedGaussianPolicy<float>& actor, const bullet::RabbitEnvConfig& env,
                                  const RabbitScreenConfig& cfg, int threads) {
  MINNORM_REQUIRE(cfg.starts >= 1 && cfg.max_steps >= 1 && threads >= 1, "screen_rabbit_policy: starts ", cfg.starts,
                  ", max_steps ", cfg.max_steps, ", threads ", threads);
  const auto t0 = std::chrono::steady_clock::now();
  bullet::WalkStudyConfig s;
  s.start_seeds = bullet::start_seed_range(bullet::screening_start_seed, cfg.starts);
  s.max_steps = cfg.max_steps;
  s.milestones = {cfg.max_steps};
  s.threads = threads;
  s.env = env;  // the study adds no noise and draws no masses unless asked: the plant of the final evaluation
  const std::vector<bullet::StudyController> c = {bullet::learned_study_controller("learned", actor, env)};
  const std::vector<bullet::StudyWalk> walks = bullet::run_walk_study(s, c);
  const bullet::WalkDistribution d = bullet::summarize_walk_study(s, c, walks).front();
  RabbitScreen r;
  r.walks = d.walks, r.reached = d.reached.front();
  r.period_one = d.periods[static_cast<size_t>(Period::one)];
  if (r.reached > 0) {
    r.torque_rms_median = d.torque_rms_median, r.speed_ratio_median = d.speed_ratio_median;
    r.torque_power_above_median = d.torque_power_above_median;
  }
  for (const bullet::StudyWalk& w : walks) r.plant_steps += std::lround(w.result.sim_seconds / bullet::RabbitPlant::dt);
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

bool screens_better(const RabbitScreen& a, const RabbitScreen& b) {
  if (a.reached != b.reached) return a.reached > b.reached;
  if (a.period_one != b.period_one) return a.period_one > b.period_one;
  return a.torque_rms_median < b.torque_rms_median;
}

RabbitRestarts run_rabbit_restarts_with(bullet::RabbitTrainConfig train, SacConfig sac,
                                        const RabbitEvaluationConfig& eval, int restarts,
                                        const RabbitScreenConfig& screen,
                                        const std::function<std::string(std::uint64_t seed)>& policy_path,
                                        const std::function<void(int run, std::uint64_t seed)>& on_run,
                                        const bullet::RabbitTrainHook& hook) {
  MINNORM_REQUIRE(restarts >= 1, "run_rabbit_restarts: restarts ", restarts, ", expected >= 1");
  MINNORM_REQUIRE(restarts == 1 || train.snapshot_dir.empty(),
                  "run_rabbit_restarts: snapshots are for one run (the runs' files would share names)");
  MINNORM_REQUIRE(static_cast<bool>(policy_path), "run_rabbit_restarts: no policy_path");
  const auto wall0 = std::chrono::steady_clock::now();
  train.threads = eval.threads;
  RabbitReferenceWalks reference;
  const bullet::RabbitEnvConfig env = train.env;
  RabbitRestarts out;
  std::vector<bullet::RabbitTrainResult> results;
  std::vector<SacConfig> sacs;
  const std::uint64_t first = train.seed;
  for (int k = 0; k < restarts; ++k) {
    bullet::RabbitTrainConfig t = train;
    t.seed = first + static_cast<std::uint64_t>(k);
    t.best_path = policy_path(t.seed);
    // The final evaluation's reference walks do not depend on any run: beside the first.
    t.side_job = {};
    if (k == 0)
      t.side_job = [&reference, &env, &eval] {
        RabbitEvaluationConfig one = eval;
        one.threads = 1;
        reference = rabbit_reference_walks(env, one);
      };
    SacConfig s = sac;
    s.seed = t.seed;
    if (on_run) on_run(k, t.seed);
    Sac<float> learner(s);
    results.push_back(bullet::train_rabbit_with(learner, t, hook));
    sacs.push_back(s);
    out.env_steps += results.back().env_steps;
    const SquashedGaussianPolicy<float> actor = bullet::load_rabbit_policy(t.best_path, env.residual_limit, s).actor;
    RabbitScreen sc = screen_rabbit_policy(actor, env, screen, eval.threads);
    sc.seed = t.seed, sc.train_seconds = results.back().wall_seconds;
    out.screens.push_back(sc);
    if (screens_better(sc, out.screens[static_cast<size_t>(out.kept)])) out.kept = k;
  }
  const size_t kept = static_cast<size_t>(out.kept);
  out.run.train = results[kept];
  out.run.sac = sacs[kept];
  out.run.kept_actor = std::make_shared<const SquashedGaussianPolicy<float>>(
      bullet::load_rabbit_policy(policy_path(out.screens[kept].seed), env.residual_limit, sacs[kept]).actor);
  out.run.evaluation = evaluate_rabbit(*out.run.kept_actor, env, eval, &reference);
  out.run.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  return out;
}

io::Json restarts_json(const RabbitRestarts& r, const RabbitScreenConfig& cfg) {
  std::vector<double> seed, reached, one, urms, speed, above;
  for (const RabbitScreen& s : r.screens) {
    seed.push_back(static_cast<double>(s.seed)), reached.push_back(s.reached), one.push_back(s.period_one);
    urms.push_back(s.torque_rms_median), speed.push_back(s.speed_ratio_median);
    above.push_back(s.torque_power_above_median);
  }
  io::Json j;
  j.set("runs", static_cast<int>(r.screens.size()))
      .set("kept_seed", static_cast<unsigned long long>(r.screens.at(static_cast<size_t>(r.kept)).seed))
      .set("training_env_steps", r.env_steps)
      .set("wall_seconds", r.run.wall_seconds)
      .set("screen_start_seed", static_cast<unsigned long long>(bullet::screening_start_seed))
      .set("screen_starts", cfg.starts)
      .set("screen_steps", cfg.max_steps)
      .set("seeds", seed)
      .set("reached", reached)
      .set("period_one", one)
      .set("torque_rms_median", urms)
      .set("speed_ratio_median", speed)
      .set("torque_power_above_50hz_median", above);
  return j;
}

void write_restarts_csv(const std::string& path, const RabbitRestarts& r) {
  io::CsvWriter csv(path, {"seed", "walks", "reached", "period_one", "torque_rms_median", "speed_ratio_median",
                           "torque_power_above_50hz_median", "kept"});
  for (size_t k = 0; k < r.screens.size(); ++k) {
    const RabbitScreen& s = r.screens[k];
    csv.row({static_cast<double>(s.seed), static_cast<double>(s.walks), static_cast<double>(s.reached),
             static_cast<double>(s.period_one), s.torque_rms_median, s.speed_ratio_median, s.torque_power_above_median,
             static_cast<int>(k) == r.kept ? 1.0 : 0.0});
  }
  csv.close();
}

void print_restarts(const RabbitRestarts& r, const RabbitScreenConfig& cfg) {
  std::printf(
      "restarts: %zu runs (%lld env steps in all), each kept policy walked from %d screening starts (seeds "
      "%llu..) x %d steps on the evaluation's plant\n",
      r.screens.size(), r.env_steps, cfg.starts, static_cast<unsigned long long>(bullet::screening_start_seed),
      cfg.max_steps);
  for (size_t k = 0; k < r.screens.size(); ++k) {
    const RabbitScreen& s = r.screens[k];
    std::printf(
        "  %s seed %llu: %d steps from %d/%d, period one %d; torque rms %.1f N m; speed %.2f x design; "
        "%.1f%% of the torque's power above 50 Hz (trained in %.1f s, screened in %.1f s)\n",
        static_cast<int>(k) == r.kept ? "kept" : "    ", static_cast<unsigned long long>(s.seed), cfg.max_steps,
        s.reached, s.walks, s.period_one, s.torque_rms_median, s.speed_ratio_median, 100 * s.torque_power_above_median,
        s.train_seconds, s.seconds);
  }
  std::printf("the kept run (seed %llu), as train_rabbit --seed %llu reports it; the wall time is of all runs:\n",
              static_cast<unsigned long long>(r.screens.at(static_cast<size_t>(r.kept)).seed),
              static_cast<unsigned long long>(r.screens.at(static_cast<size_t>(r.kept)).seed));
}

}  // namespace minnorm::experiments
