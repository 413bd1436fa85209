// train_rabbit's final evaluation and report (minnorm_experiments/rabbit_report.hpp).
#include "minnorm_experiments/rabbit_report.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "minnorm/io/csv.hpp"
#include "minnorm/io/json.hpp"
#include "minnorm/io/svg.hpp"
#include "minnorm_bullet/rabbit_policy_file.hpp"
#include "minnorm_experiments/walk_report.hpp"

namespace minnorm::experiments {

const bullet::WalkResult& RabbitEvaluation::first_walk(int controller) const {
  for (const bullet::StudyWalk& w : walks)
    if (w.controller == controller && w.start == 0) return w.result;
  MINNORM_REQUIRE(false, "RabbitEvaluation: no walk of controller ", controller);
  return walks.front().result;
}

namespace {
bullet::WalkStudyConfig evaluation_study(const bullet::RabbitEnvConfig& env, const RabbitEvaluationConfig& cfg) {
  MINNORM_REQUIRE(cfg.starts >= 1 && cfg.max_steps >= 1 && cfg.threads >= 1, "evaluate_rabbit: starts ", cfg.starts,
                  ", max_steps ", cfg.max_steps, ", threads ", cfg.threads);
  bullet::WalkStudyConfig s;
  s.start_seeds = bullet::start_seed_range(cfg.first_start_seed, cfg.starts);
  s.perturbation = cfg.perturbation;
  s.max_steps = cfg.max_steps;
  s.milestones.clear();
  for (int m : {100, 1000})
    if (m < cfg.max_steps) s.milestones.push_back(m);
  s.milestones.push_back(cfg.max_steps);
  s.threads = cfg.threads;
  s.record_starts = 1;
  s.env = env;
  return s;
}
}  // namespace

RabbitReferenceWalks rabbit_reference_walks(const bullet::RabbitEnvConfig& env, const RabbitEvaluationConfig& cfg) {
  const auto t0 = std::chrono::steady_clock::now();
  RabbitReferenceWalks r;
  r.walks = bullet::run_walk_study(evaluation_study(env, cfg),
                                   {bullet::nominal_study_controller(env), bullet::true_model_study_controller(env)});
  for (bullet::StudyWalk& w : r.walks) ++w.controller;  // after the learned controller
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

RabbitEvaluation evaluate_rabbit(const SquashedGaussianPolicy<float>& learned, const bullet::RabbitEnvConfig& env,
                                 const RabbitEvaluationConfig& cfg, const RabbitReferenceWalks* reference) {
  const auto t0 = std::chrono::steady_clock::now();
  RabbitEvaluation ev;
  ev.study = evaluation_study(env, cfg);
  ev.controllers = {bullet::learned_study_controller("learned", learned, env), bullet::nominal_study_controller(env),
                    bullet::true_model_study_controller(env)};
  ev.walks = bullet::run_walk_study(ev.study, {ev.controllers[0]});
  RabbitReferenceWalks own;
  if (!reference) own = rabbit_reference_walks(env, cfg);
  const RabbitReferenceWalks& ref = reference ? *reference : own;
  MINNORM_REQUIRE(ref.walks.size() == 2 * ev.study.start_seeds.size(), "evaluate_rabbit: ", ref.walks.size(),
                  " reference walks for ", ev.study.start_seeds.size(), " starts");
  for (const bullet::StudyWalk& w : ref.walks) {
    MINNORM_REQUIRE(w.start_seed == ev.study.start_seeds[static_cast<size_t>(w.start)],
                    "evaluate_rabbit: the reference walks come from other starts");
    ev.walks.push_back(w);
  }
  ev.reference_seconds = ref.seconds;
  ev.distributions = bullet::summarize_walk_study(ev.study, ev.controllers, ev.walks);
  for (const bullet::StudyWalk& w : ev.walks)
    ev.plant_steps += std::lround(w.result.sim_seconds / bullet::RabbitPlant::dt);
  ev.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return ev;
}

namespace {

void write_learning_curve(io::OutputSet& out, const bullet::RabbitTrainResult& tr, long seed) {
  io::CsvWriter csv(out.path("learning_curve.csv"),
                    {"env_step", "episode", "episode_return", "mean_reward", "length", "fell", "stepped", "start"});
  for (const auto& p : tr.curve)
    csv.row({static_cast<double>(p.env_step), static_cast<double>(p.episode), p.episode_return, p.mean_reward,
             static_cast<double>(p.length), p.fell ? 1.0 : 0.0, p.stepped ? 1.0 : 0.0, static_cast<double>(p.start)});
  io::CsvWriter ev(out.path("eval_walks.csv"), {"env_step", "score", "min_steps_walked", "kept", "periodic_walks"});
  for (const auto& e : tr.evals)
    ev.row({static_cast<double>(e.env_step), static_cast<double>(e.score),
            static_cast<double>(*std::min_element(e.steps_walked.begin(), e.steps_walked.end())), e.kept ? 1.0 : 0.0,
            static_cast<double>(e.periodic_walks)});
  csv.close(), ev.close();  // a CsvWriter's file appears only at close() (io/atomic_file.hpp)
  io::Series r{"episode mean", {}, {}}, w{"selection score", {}, {}}, wmin{"min over starts", {}, {}};
  wmin.dashed = true;
  for (const auto& p : tr.curve) r.x.push_back(static_cast<double>(p.env_step)), r.y.push_back(p.mean_reward);
  for (const auto& e : tr.evals) {
    w.x.push_back(static_cast<double>(e.env_step)), w.y.push_back(e.score);
    wmin.x.push_back(static_cast<double>(e.env_step));
    wmin.y.push_back(*std::min_element(e.steps_walked.begin(), e.steps_walked.end()));
  }
  io::Figure fig;
  fig.title = "train_rabbit seed " + std::to_string(seed);
  fig.panels.push_back({"reward per step", "env steps", "mean reward", {r}});
  fig.panels.push_back(
      {"selection walks: steps summed over the starts, and the least", "env steps", "steps walked", {w, wmin}});
  io::write_svg(out.path("learning_curve.svg"), fig);
}

// ||y|| and ||u|| over the first 4 s of the walks from the first start (NaN after a fall).
void write_comparison(io::OutputSet& out, const RabbitEvaluation& ev) {
  std::vector<std::string> h = {"t"};
  for (const auto& c : ev.controllers) h.push_back("y_" + c.name), h.push_back("u_" + c.name);
  io::CsvWriter csv(out.path("comparison.csv"), h);
  io::Figure fig;
  fig.title = "x2 plant, first evaluation start: learned, nominal and true-model controllers";
  io::Panel py{"tracking error", "t (s)", "||y|| (rad)", {}}, pu{"control effort", "t (s)", "||u|| (N m)", {}};
  for (size_t k = 0; k < ev.controllers.size(); ++k) {
    const bullet::WalkResult& r = ev.first_walk(static_cast<int>(k));
    io::Series sy{ev.controllers[k].name, {}, {}}, su{ev.controllers[k].name, {}, {}};
    for (size_t i = 0; i < r.samples.size() && r.samples[i].t < 4.0; ++i) {
      sy.x.push_back(r.samples[i].t), sy.y.push_back(r.samples[i].y.norm());
      su.x.push_back(r.samples[i].t), su.y.push_back(r.samples[i].u.norm());
    }
    py.series.push_back(sy), pu.series.push_back(su);
  }
  for (int i = 0; i < 4000; ++i) {
    std::vector<double> row = {i * bullet::RabbitPlant::dt};
    for (size_t k = 0; k < ev.controllers.size(); ++k) {
      const bullet::WalkResult& r = ev.first_walk(static_cast<int>(k));
      const bool have = i < static_cast<int>(r.samples.size());
      row.push_back(have ? r.samples[static_cast<size_t>(i)].y.norm() : std::nan(""));
      row.push_back(have ? r.samples[static_cast<size_t>(i)].u.norm() : std::nan(""));
    }
    csv.row(row);
  }
  csv.close();
  fig.panels.push_back(py), fig.panels.push_back(pu);
  io::write_svg(out.path("comparison.svg"), fig);
}
}  // namespace

RabbitRun run_rabbit_experiment_with(bullet::RabbitTrainConfig train, SacConfig sac, const RabbitEvaluationConfig& eval,
                                     const bullet::RabbitTrainHook& hook) {
  MINNORM_REQUIRE(!train.best_path.empty(), "run_rabbit_experiment: train.best_path is empty");
  const auto wall0 = std::chrono::steady_clock::now();
  train.threads = eval.threads;
  // The nominal and true-model walks of the final evaluation do not depend on the training: beside it.
  RabbitReferenceWalks reference;
  train.side_job = [&] {
    RabbitEvaluationConfig one = eval;
    one.threads = 1;  // on the background thread, beside SAC
    reference = rabbit_reference_walks(train.env, one);
  };
  sac.seed = train.seed;
  Sac<float> learner(sac);
  RabbitRun run;
  run.sac = sac;
  run.train = bullet::train_rabbit_with(learner, train, hook);
  // The kept policy (best selection score), walked with the references from the evaluation starts.
  run.kept_actor = std::make_shared<const SquashedGaussianPolicy<float>>(
      bullet::load_rabbit_policy(train.best_path, train.env.residual_limit, sac).actor);
  run.evaluation = evaluate_rabbit(*run.kept_actor, train.env, eval, &reference);
  run.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  return run;
}

void write_rabbit_report(io::OutputSet& out, const bullet::RabbitTrainConfig& tc, const bullet::RabbitTrainResult& tr,
                         const RabbitEvaluation& ev, const RabbitRunInfo& info, const io::Json* restarts) {
  const bullet::RabbitEnvConfig& ec = tc.env;
  io::Json j;
  j.set("env_steps", tr.env_steps)
      .set("eval_env_steps", tr.eval_env_steps + ev.plant_steps)
      .set("training_eval_env_steps", tr.eval_env_steps)
      .set("final_eval_env_steps", ev.plant_steps)
      .set("data_seconds", static_cast<double>(tr.env_steps) * bullet::RabbitPlant::dt)
      .set("wall_seconds", info.wall_seconds)
      .set("lambda", ec.lambda)
      .set("phase_rate_weight", ec.phase_rate_weight)
      .set("residual_limit", ec.residual_limit)
      .set("torque_limit", ec.torque_limit)
      .set("train_link_mass_min", ec.link_mass_min)
      .set("train_link_mass_max", ec.link_mass_max)
      .set("train_q_noise", ec.noise.sigma_q)
      .set("train_qdot_noise", ec.noise.sigma_qdot)
      .set("train_u_noise", ec.noise.sigma_u)
      .set("seed", info.seed)
      .set("threads", info.threads)
      .set("eval_steps", ev.study.max_steps)
      .set("eval_start_seed", static_cast<unsigned long long>(ev.study.start_seeds.front()))
      .set("eval_starts", static_cast<int>(ev.study.start_seeds.size()))
      .set("eval_sq", ev.study.perturbation.sq)
      .set("eval_sv", ev.study.perturbation.sv)
      .set("best_policy_env_step", tr.best_at)
      .set("best_eval_score", tr.best_score)
      .set("sac_updates", tr.updates)
      .set("model", info.model_path)
      .set("gait", info.gait_path);
  io::Json sel;
  std::vector<double> seeds(tc.eval_start_seeds.begin(), tc.eval_start_seeds.end());
  sel.set("start_seeds", seeds).set("walk_steps", tc.eval_walk_steps).set("interval", tc.eval_interval);
  sel.set("gait_starts", tc.gait_starts).set("gait_skip", tc.gait_skip).set("gait_change_limit", tc.gait_change_limit);
  sel.set("max_score",
          tc.eval_walk_steps * static_cast<int>(tc.eval_start_seeds.size() + static_cast<size_t>(tc.gait_starts)));
  j.set("selection", sel);
  io::Json starts;
  starts.set("published_start_prob", ec.published_start_prob).set("buffer_start_prob", ec.buffer_start_prob);
  starts.set("chain_prob", ec.chain_prob).set("start_sq", ec.start_sq).set("start_sv", ec.start_sv);
  starts.set("end_on_stance_lift", ec.end_on_stance_lift);
  j.set("training_starts", starts);
  io::Json sac;
  sac.set("batch_size", info.sac.batch_size).set("updates_per_step", info.sac.updates_per_step);
  sac.set("warmup_steps", static_cast<long long>(info.sac.warmup_steps)).set("gamma", info.sac.gamma);
  sac.set("actor_lr", info.sac.actor_lr).set("critic_lr", info.sac.critic_lr);
  j.set("sac", sac);
  io::Json time;
  time.set("plant", tr.plant_seconds)
      .set("controller", tr.controller_seconds)
      .set("sac", tr.sac_seconds)
      .set("training_evaluation_walks", tr.eval_seconds)
      .set("training_evaluation_wait", tr.eval_wait_seconds)
      .set("training", tr.wall_seconds)
      .set("final_evaluation", ev.seconds)
      .set("reference_walks", ev.reference_seconds);
  j.set("time_seconds", time);
  if (restarts) j.set("restarts", *restarts);
  io::Json dist;
  for (size_t k = 0; k < ev.controllers.size(); ++k) {
    io::Json m = walk_outcome(ev.first_walk(static_cast<int>(k)), ev.distributions[k].design);
    m.set("distribution", bullet::distribution_json(ev.distributions[k]));
    j.set(ev.controllers[k].name, m);
  }
  j.write(out.path("summary.json"));
  write_learning_curve(out, tr, info.seed);
  bullet::write_study_walks_csv(out.path("final_walks.csv"), ev.controllers, ev.walks);
  write_comparison(out, ev);
}

void print_rabbit_report(const bullet::RabbitTrainResult& tr, const RabbitEvaluation& ev, const RabbitRunInfo& info) {
  std::printf(
      "trained %lld env steps (%.1f s of data), %lld updates; kept the policy of env step %lld (selection "
      "score %d)\n",
      tr.env_steps, static_cast<double>(tr.env_steps) * 1e-3, tr.updates, tr.best_at, tr.best_score);
  std::printf("final evaluation: %zu starts (seeds %llu..%llu) x up to %d steps on %d threads\n",
              ev.study.start_seeds.size(), static_cast<unsigned long long>(ev.study.start_seeds.front()),
              static_cast<unsigned long long>(ev.study.start_seeds.back()), ev.study.max_steps, ev.study.threads);
  for (const bullet::WalkDistribution& d : ev.distributions)
    std::printf("  %s\n", bullet::distribution_line(d).c_str());
  std::printf(
      "wall %.1f s: SAC %.1f, plant %.1f, controller %.1f, selection walks %.1f (waited %.1f), reference "
      "walks %.1f (%s), final learned walks %.1f\n",
      info.wall_seconds, tr.sac_seconds, tr.plant_seconds, tr.controller_seconds, tr.eval_seconds, tr.eval_wait_seconds,
      ev.reference_seconds, info.threads >= 2 ? "beside training" : "before training", ev.seconds);
}

}  // namespace minnorm::experiments
