// train_rabbit's final evaluation and its report. The kept policy (learned: u_m + S a), the nominal controller
// (law (a) on the x1 model) and the true-model one (law (a) on the exact plant model) walk from the same
// perturbed starts (evaluation seeds, walk_study.hpp: disjoint from training and model selection) on the x2
// plant, on threads, and are reported as distributions; the walks from the first start are also kept whole
// for the comparison plot and summary.json's per-controller entries (which simulate_rabbit --seed reproduces).
// Files: summary.json, learning_curve.csv/.svg, eval_walks.csv, final_walks.csv, comparison.csv/.svg.
#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "minnorm/io/atomic_file.hpp"
#include "minnorm/io/json.hpp"
#include "minnorm_bullet/rabbit_training.hpp"
#include "minnorm_bullet/walk_study.hpp"

namespace minnorm::experiments {

struct RabbitEvaluationConfig {
  std::uint64_t first_start_seed = bullet::evaluation_start_seed;
  int starts = 10;
  int max_steps = 20;
  bullet::StartPerturbation perturbation{};
  int threads = 1;
};

struct RabbitEvaluation {
  bullet::WalkStudyConfig study;
  std::vector<bullet::StudyController> controllers;  // learned, nominal, true
  std::vector<bullet::StudyWalk> walks;
  std::vector<bullet::WalkDistribution> distributions;
  double seconds = 0, reference_seconds = 0;  // the learned walks (and the rest); the reference walks
  long long plant_steps = 0;
  const bullet::WalkResult& first_walk(int controller) const;  // from the first start, with samples
};

// The walks of the nominal and true-model references from the evaluation starts: they do not depend on the
// training, so train_rabbit runs them beside SAC (RabbitTrainConfig::side_job).
struct RabbitReferenceWalks {
  std::vector<bullet::StudyWalk> walks;  // controllers 1 (nominal) and 2 (true), in run_walk_study's order
  double seconds = 0;
};
RabbitReferenceWalks rabbit_reference_walks(const bullet::RabbitEnvConfig& env, const RabbitEvaluationConfig& cfg);

// The learned walks from the same starts, then the three distributions. Without `reference` the reference walks
// are run here too.
RabbitEvaluation evaluate_rabbit(const SquashedGaussianPolicy<float>& learned, const bullet::RabbitEnvConfig& env,
                                 const RabbitEvaluationConfig& cfg, const RabbitReferenceWalks* reference = nullptr);

// A whole run as train_rabbit makes it: SAC (seeded with train.seed) on train's settings, the reference walks of
// the final evaluation beside it, then the kept policy (read back from train.best_path, which must be set) walked
// from the evaluation starts. eval.threads is also the walks' thread count during training.
struct RabbitRun {
  bullet::RabbitTrainResult train;
  RabbitEvaluation evaluation;
  std::shared_ptr<const SquashedGaussianPolicy<float>> kept_actor;  // the policy evaluated (as saved)
  SacConfig sac{};  // the learner's settings as run (seeded with train.seed)
  double wall_seconds = 0;
};
// Training calls each callback's end_step(sac, info) (rabbit_training.hpp's RabbitTrainStep) after every env step.
RabbitRun run_rabbit_experiment_with(bullet::RabbitTrainConfig train, SacConfig sac, const RabbitEvaluationConfig& eval,
                                     const bullet::RabbitTrainHook& hook);
template <class... Callbacks>
RabbitRun run_rabbit_experiment(bullet::RabbitTrainConfig train, SacConfig sac, const RabbitEvaluationConfig& eval,
                                Callbacks&&... callbacks) {
  return run_rabbit_experiment_with(std::move(train), std::move(sac), eval, bullet::rabbit_train_hook(callbacks...));
}

// What the app knows beyond the two results (flags and its own clock).
struct RabbitRunInfo {
  long seed = 0;
  int threads = 1;
  double wall_seconds = 0;
  SacConfig sac{};                    // the learner's settings (batch, updates per step, warm-up) for the report
  std::string model_path, gait_path;  // the files the model and the gait came from
};

// Writes every file; summary.json keeps the keys of earlier versions (the first start's walk per controller
// under "learned", "nominal", "true") and adds the distributions, the start seeds and the selection settings, and
// `restarts` (rabbit_restarts.hpp's restarts_json) under "restarts" when given.
void write_rabbit_report(io::OutputSet& out, const bullet::RabbitTrainConfig& tc, const bullet::RabbitTrainResult& tr,
                         const RabbitEvaluation& ev, const RabbitRunInfo& info, const io::Json* restarts = nullptr);

// The console summary: training, one distribution line per controller, where the time went.
void print_rabbit_report(const bullet::RabbitTrainResult& tr, const RabbitEvaluation& ev, const RabbitRunInfo& info);

}  // namespace minnorm::experiments
