// Best of several train_rabbit runs (train_rabbit --restarts K). At 20,000 env steps SAC's training seed changes the
// walk more than any recipe change measured (docs/rabbit.md: of nine default seeds, three walk 1,000 steps from 90%
// of the evaluation starts), so the dependable way to a policy that walks is to train K seeds and keep the one that
// walks best from screening starts that no run trains, selects or is evaluated on.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "minnorm/io/json.hpp"
#include "minnorm_experiments/rabbit_report.hpp"

namespace minnorm::experiments {

// The screening walks: from `starts` perturbed starts (seeds bullet::screening_start_seed + i, at the evaluation's
// perturbation) up to max_steps steps on the environment's plant at its mass scale, every link alike, no noise (the
// plant the final evaluation walks on).
struct RabbitScreenConfig {
  int starts = 20;
  int max_steps = 30;  // enough for the period after step 20 (walk.hpp's period()); falls come in the first steps
};

// One run's kept policy, screened.
struct RabbitScreen {
  std::uint64_t seed = 0;                      // the run's training seed
  int walks = 0, reached = 0, period_one = 0;  // walks, walks that reached the cap, those of period one
  double torque_rms_median = 0;                // N m, over the walks that reached the cap (0 if none)
  double speed_ratio_median = 0;               // x design, same walks
  double torque_power_above_median = 0;        // share of the torque's power above 50 Hz, same walks
  double seconds = 0;                          // wall time of the screening walks
  double train_seconds = 0;                    // wall time of the run's training (run_rabbit_restarts_with)
  long long plant_steps = 0;                   // 1 ms periods walked
};

RabbitScreen screen_rabbit_policy(const SquashedGaussianPolicy<float>& actor, const bullet::RabbitEnvConfig& env,
                                  const RabbitScreenConfig& cfg, int threads);

// a walks better than b: more walks reach the cap; then more of them are period one; then the smaller torque rms
// (the least input, the method's objective). Equal on all three: neither is better (the earlier run is kept).
bool screens_better(const RabbitScreen& a, const RabbitScreen& b);

struct RabbitRestarts {
  RabbitRun run;                      // the kept run, evaluated as run_rabbit_experiment evaluates its one
  std::vector<RabbitScreen> screens;  // one per run, seeds train.seed, train.seed + 1, ...
  int kept = 0;                       // index of the kept run in screens
  long long env_steps = 0;            // training env steps of all runs together
};

// K training runs as run_rabbit_experiment's (seeds train.seed + k; the reference walks of the final evaluation run
// beside the first), each kept policy saved at policy_path(seed) and screened; the best by screens_better is
// evaluated. on_run(k, seed) is called before run k trains. train.snapshot_dir must be empty when K > 1 (the
// runs' snapshots would share names); train.best_path is not used.
RabbitRestarts run_rabbit_restarts_with(bullet::RabbitTrainConfig train, SacConfig sac,
                                        const RabbitEvaluationConfig& eval, int restarts,
                                        const RabbitScreenConfig& screen,
                                        const std::function<std::string(std::uint64_t seed)>& policy_path,
                                        const std::function<void(int run, std::uint64_t seed)>& on_run,
                                        const bullet::RabbitTrainHook& hook);

// summary.json's "restarts" entry: the screening settings, each run's screen and the kept seed.
io::Json restarts_json(const RabbitRestarts& r, const RabbitScreenConfig& cfg);
// restarts.csv: one row per run (seed, walks, reached, period_one, torque_rms_median, speed_ratio_median,
// torque_power_above_50hz_median, kept).
void write_restarts_csv(const std::string& path, const RabbitRestarts& r);
// One console line per run, the kept one marked.
void print_restarts(const RabbitRestarts& r, const RabbitScreenConfig& cfg);

}  // namespace minnorm::experiments
