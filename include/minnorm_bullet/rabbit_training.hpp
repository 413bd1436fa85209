// Training the RABBIT residual with SAC (rabbit_env.hpp): the generic loop of learn/sac_train.hpp plus
// periodic deterministic evaluation walks from several perturbed starts that keep the best policy (training
// is not monotone: in a feasibility experiment made for this project only 4 of 12 SAC runs that had walked
// still walked at 20,000 steps; their plant steps are counted apart), optionally on a second thread, with where
// the time went. The final evaluation and the report are in rabbit_report.hpp.
#pragma once

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <functional>
#include <memory>
#include <string>
#include <tuple>
#include <vector>

#include "minnorm/core/callbacks.hpp"
#include "minnorm/learn/sac.hpp"
#include "minnorm/learn/sac_train.hpp"
#include "minnorm_bullet/perturbed_start.hpp"
#include "minnorm_bullet/rabbit_env.hpp"

namespace minnorm::bullet {

struct RabbitTrainConfig {
  long long env_steps = 20'000;
  std::uint64_t seed = 0;
  RabbitEnvConfig env{};
  // Model selection: every eval_interval env steps (from the end of warm-up) the deterministic policy walks
  // from each of eval_start_seeds (perturbed_start seeds, at eval_perturbation) for up to eval_walk_steps
  // steps; the policy with the largest total is kept (ties: the later one).
  long long eval_interval = 2'000;
  int eval_walk_steps = 20;
  std::vector<std::uint64_t> eval_start_seeds = {3, 4};
  StartPerturbation eval_perturbation{};
  // The gait in the selection: the first gait_starts of eval_start_seeds also walk on the env's own plant
  // (plant_mass_scale, every link alike, no noise) for eval_walk_steps steps, and each such walk that reaches the cap
  // with a period-one gait adds its steps to the score: the median Poincare change (walk.hpp) after its first
  // gait_skip crossings is at most gait_change_limit. 0 starts: the score is the walks above alone.
  int gait_starts = 0;
  int gait_skip = 5;
  double gait_change_limit = 0.02;
  // Threads: >= 2 runs the selection walks on a second thread while SAC goes on training (a snapshot of the
  // policy is walked, so the numbers are the same for every thread count; only the wall time changes).
  int threads = 1;
  // Work that does not depend on the training (train_rabbit's reference walks): run first on the background
  // thread while SAC trains (threads >= 2), or before training (threads = 1).
  std::function<void()> side_job;
  // Policy files (rabbit_policy_file.hpp: the residual bound, then the learner without replay).
  std::string snapshot_dir;  // non-empty: every selection snapshot is saved there as policy_<env step>.ckpt
  std::string best_path;     // the kept policy is saved here; empty: not saved
};

// What is wrong with c's gait settings, empty if nothing: at most one gait walk per selection start, gait_skip and
// gait_change_limit not negative, and (with gait walks) selection walks long enough to judge the Poincare changes
// after the first gait_skip crossings, gait_skip + 2 steps (a gait term that can never count would be silently off).
std::string gait_selection_error(const RabbitTrainConfig& c);

// train_rabbit's defaults, the recipe of docs/rabbit.md, "The headline: `train_rabbit`" (20,000 env steps, robots
// that are not the model, starts at the full perturbation, half the stepped episodes chained, 2 updates per env step
// at batch 128, selection on 8 starts x 10 steps every 1,000 env steps); RabbitTrainConfig{} keeps older values.
RabbitTrainConfig default_rabbit_train_config();

// The SAC settings for RABBIT: 2 x 64 tanh + LayerNorm, the paper's networks (Westenbroek et al., CDC 2020,
// sec. IV-B), the residual's mean starting near 0; batch 128 with 2 updates per env step (rabbit_training.cpp).
SacConfig rabbit_sac_config(std::uint64_t seed);

struct RabbitCurvePoint {
  long long env_step = 0;
  long episode = 0;
  double episode_return = 0, mean_reward = 0;  // mean reward per step of the episode
  long length = 0;
  bool fell = false, stepped = false;
  RabbitStart start = RabbitStart::given;
};
struct RabbitEvalPoint {
  long long env_step = 0;
  std::vector<int> steps_walked;  // one per evaluation start
  std::vector<int> gait_steps;    // one per gait start: steps walked on the env's own plant
  int periodic_walks = 0;         // of those, the walks that reached the cap with a period-one gait
  int score = 0;                  // sum of steps_walked, plus the steps of the periodic gait walks
  bool kept = false;              // became the best policy
};

struct RabbitTrainResult {
  long long env_steps = 0, eval_env_steps = 0;
  // eval_seconds: time spent in selection walks (on whichever thread); eval_wait_seconds: the time the
  // training thread spent on them, waiting or walking (all of it with threads = 1; with threads >= 2 the
  // backlog left when training ends, which both threads then share).
  double wall_seconds = 0, eval_seconds = 0, eval_wait_seconds = 0, plant_seconds = 0, controller_seconds = 0,
         sac_seconds = 0, side_job_seconds = 0;
  long long updates = 0;
  std::vector<RabbitCurvePoint> curve;
  std::vector<RabbitEvalPoint> evals;
  int best_score = -1;
  long long best_at = -1;
};

// Walk from (q0, qdot0) on a plant at the environment's mass scale with any controller.
WalkResult rabbit_walk(const RabbitEnvConfig& ec, const rabbit::TorqueLaw& c, const Q& q0, const Q& qdot0,
                       int max_steps, bool record);

// The deterministic policy of `sac` as a walking controller (a LearnedRabbitController<float>).
rabbit::TorqueLaw learned_walk_controller(const Sac<float>& sac, const RabbitEnvConfig& ec);

// What a train_rabbit callback's end_step(sac, info) sees after every env step (core/callbacks.hpp).
struct RabbitTrainStep {
  SacStepInfo sac;                // the SAC loop's own (env step, reward, episode end, update)
  bool progress_due = false;      // every 250 env steps: a progress line is due, mean_reward_recent is new
  double mean_reward_recent = 0;  // mean reward over the latest 250 env steps (0 before the first 250)
  int last_eval_walk = -1;        // fewest steps walked by the latest finished selection walk (-1: none yet)
};
// The callbacks of train_rabbit as one (the compiled loop's form): true stops training.
using RabbitTrainHook = std::function<bool(Sac<float>&, const RabbitTrainStep&)>;
template <class... Callbacks>
requires(EndStepCallback<Callbacks, Sac<float>, RabbitTrainStep>&&...) RabbitTrainHook
    rabbit_train_hook(Callbacks&... callbacks) {
  if constexpr (sizeof...(Callbacks) == 0) {
    return {};
  } else {
    return [cbs = std::tuple<Callbacks&...>(callbacks...)](Sac<float>& sac, const RabbitTrainStep& info) {
      return std::apply([&](auto&... c) { return end_step_all(sac, info, c...); }, cbs);
    };
  }
}

// Trains `sac` on the RABBIT environment, calling each callback's end_step(sac, info) after every env step (SAC
// runs in src/bullet/rabbit_training.cpp with train_sac, learn/sac_train.hpp).
RabbitTrainResult train_rabbit_with(Sac<float>& sac, const RabbitTrainConfig& cfg, const RabbitTrainHook& hook);
template <class... Callbacks>
RabbitTrainResult train_rabbit(Sac<float>& sac, const RabbitTrainConfig& cfg, Callbacks&&... callbacks) {
  return train_rabbit_with(sac, cfg, rabbit_train_hook(callbacks...));
}

}  // namespace minnorm::bullet
