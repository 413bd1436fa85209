// Training the RABBIT residual with SAC, evaluation walks and the walks of the final comparison
// (minnorm_bullet/rabbit_training.hpp).
#include "minnorm_bullet/rabbit_training.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <deque>
#include <exception>
#include <filesystem>
#include <memory>
#include <mutex>
#include <thread>
#include <utility>
#include <vector>

#include "minnorm/io/cli.hpp"
#include "minnorm/learn/sac_train.hpp"
#include "minnorm_bullet/rabbit_policy_file.hpp"
#include "minnorm_bullet/walk_study.hpp"

namespace minnorm::bullet {

SacConfig rabbit_sac_config(std::uint64_t seed) {
  SacConfig c;
  c.obs_dim = rabbit_obs_dim, c.act_dim = 4;
  c.hidden = {64, 64};
  c.activation = nn::Activation::tanh, c.layer_norm = true;
  c.warmup_steps = 1000;
  c.replay_capacity = 100'000;
  c.actor_output_scale = 1e-3;
  // Two gradient steps per env step on minibatches of 128 (measured in this project): the same compute per env step
  // as one step at SB3's 256 within 10%, and the lever that made 8,000 to 10,000 env steps enough (one step at
  // 256: 1 of 3 seeds walked at 10,000; two at 128: 3 of 3).
  c.batch_size = 128;
  c.updates_per_step = 2;
  c.seed = seed;
  return c;
}

std::string gait_selection_error(const RabbitTrainConfig& c) {
  const int starts = static_cast<int>(c.eval_start_seeds.size());
  if (c.gait_starts < 0 || c.gait_starts > starts)
    return "gait_starts " + std::to_string(c.gait_starts) + " exceeds the " + std::to_string(starts) +
           " selection starts (or is negative)";
  if (c.gait_skip < 0 || !(c.gait_change_limit >= 0))
    return "gait_skip " + std::to_string(c.gait_skip) + " and gait_change_limit " +
           std::to_string(c.gait_change_limit) + " must not be negative";
  if (c.gait_starts > 0 && c.eval_walk_steps < c.gait_skip + 2)
    return "selection walks of " + std::to_string(c.eval_walk_steps) +
           " steps are too short to judge a gait walk (at least " + std::to_string(c.gait_skip + 2) +
           " steps; no gait walks turn the gait term off)";
  return "";
}

RabbitTrainConfig default_rabbit_train_config() {
  RabbitTrainConfig c;
  // 20,000 env steps (the paper's budget): the robust recipe below keeps its best policy at 8,000 to 12,000 of them
  // (seeds 1 to 3), and its selection scores swing from one evaluation to the next, so more evaluations help.
  c.env_steps = 20'000;
  // Selection on many starts: 8 perturbed starts (seeds 100..107) x 10 steps every 1,000 env steps. Learned falls
  // come within the first 8 steps (walk_study); 6-step selection walks kept policies that fell by step 12.
  c.eval_interval = 1'000;
  c.eval_walk_steps = 10;
  c.eval_start_seeds = start_seed_range(selection_start_seed, 8);
  // Training starts at the full evaluation perturbation (the swing toe lifted onto the ground), and half of the
  // episodes that end in a step go on from there (the policy's own post-impact states).
  c.env.start_sq = 0.025, c.env.start_sv = 0.1;
  c.env.chain_prob = 0.5;
  // A robot that is not the model: each link's mass drawn in [1.5, 2.5] x the model's at every start, and the
  // policy sees q and qdot through sensor noise (1e-3 rad, a 12-bit encoder; 2e-2 rad/s). Measured (walk_study,
  // 8 starts x 100 steps, seeds 1 to 3): the x2-only policy walked from 0 of 8 starts with either noise, where this
  // one walks from 6 to 7 of 8 with q noise and 1 to 7 with qdot noise, and as before at x1.5, x2 and mixed masses.
  c.env.link_mass_min = 1.5, c.env.link_mass_max = 2.5;
  c.env.noise = {1e-3, 2e-2, 0};
  // Residual bound S = 80 N m per joint (RabbitEnvConfig's 40 is the paper-size recipe's): the robots above need
  // more than 40 around u_m. Measured on seeds 0 to 3 (walk_study, 8 starts x 30 steps): 31 of 32 starts walked
  // against 28 for 40; at 1,000 steps (20 starts, x2) 18/19/17 of 20 against 17/17/16 on seeds 0 to 2.
  c.env.residual_limit = 80;
  // The gait in the selection: 4 of the 8 starts also walk 10 steps on the exact x2 plant without noise, and each
  // such walk whose Poincare change after its 5th crossing is at most 0.02 (period one) adds its steps. Walking alone
  // kept non-periodic snapshots where periodic ones that walked nearly as well were there. On seeds 0 to 3 (walk_study
  // from 8 held-out starts, x2): without it 0, 8, 5 and 0 of 8 walks were period one (31 of 32 reached 30 steps);
  // with it 8, 8, 4 and 5 (30 of 32 reached 40 steps). All 8 starts as gait walks kept the same policies.
  c.gait_starts = 4;
  return c;
}

WalkResult rabbit_walk(const RabbitEnvConfig& ec, const rabbit::TorqueLaw& c, const Q& q0, const Q& qdot0,
                       int max_steps, bool record) {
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

rabbit::TorqueLaw learned_walk_controller(const Sac<float>& sac, const RabbitEnvConfig& ec) {
  return as_torque_law(std::make_shared<const LearnedRabbitController<float>>(
      sac.actor(), ec.plant.gait, ec.residual_limit, ec.torque_limit, ec.base_model));
}

namespace {
// A FIFO of jobs on one background thread, or run at submission when disabled. Jobs must not depend on
// when they run (they get copies of what they need), so both modes give the same results.
class BackgroundQueue {
 public:
  explicit BackgroundQueue(bool enabled) {
    if (enabled) worker_ = std::thread([this] { loop(); });
  }
  ~BackgroundQueue() {
    try {
      wait();
    } catch (...) {
    }
    if (worker_.joinable()) {
      {
        const std::lock_guard<std::mutex> lock(mu_);
        stop_ = true;
      }
      cv_.notify_all();
      worker_.join();
    }
  }
  BackgroundQueue(const BackgroundQueue&) = delete;
  BackgroundQueue& operator=(const BackgroundQueue&) = delete;

  void submit(std::function<void()> job) {
    if (!worker_.joinable()) {
      job();
      return;
    }
    {
      const std::lock_guard<std::mutex> lock(mu_);
      jobs_.push_back(std::move(job));
      ++pending_;
    }
    cv_.notify_all();
  }
  // Runs queued jobs on the calling thread too (beside the worker) until none is left, then waits for the
  // worker: the backlog at the end of training is shared by both threads.
  void drain() {
    for (;;) {
      std::function<void()> job;
      {
        const std::lock_guard<std::mutex> lock(mu_);
        if (jobs_.empty()) break;
        job = std::move(jobs_.front());
        jobs_.pop_front();
      }
      run(job);
    }
    wait();
  }
  // Blocks while `limit` or more submitted jobs have not finished: what waits in the queue holds memory
  // (a policy snapshot each), so a backlog is bounded by the caller's limit, not by the run's length.
  void wait_below(int limit) {
    std::unique_lock<std::mutex> lock(mu_);
    done_cv_.wait(lock, [this, limit] { return pending_ < limit; });
  }
  // Blocks until every submitted job has run; rethrows the first exception of a job.
  void wait() {
    std::unique_lock<std::mutex> lock(mu_);
    done_cv_.wait(lock, [this] { return pending_ == 0; });
    if (error_) {
      std::exception_ptr e = error_;
      error_ = nullptr;
      std::rethrow_exception(e);
    }
  }

 private:
  void loop() {
    for (;;) {
      std::function<void()> job;
      {
        std::unique_lock<std::mutex> lock(mu_);
        cv_.wait(lock, [this] { return stop_ || !jobs_.empty(); });
        if (jobs_.empty()) return;
        job = std::move(jobs_.front());
        jobs_.pop_front();
      }
      run(job);
    }
  }
  void run(const std::function<void()>& job) {
    bool skip = false;
    {
      const std::lock_guard<std::mutex> lock(mu_);
      skip = error_ != nullptr;
    }
    try {
      if (!skip) job();
    } catch (...) {
      const std::lock_guard<std::mutex> lock(mu_);
      if (!error_) error_ = std::current_exception();
    }
    {
      const std::lock_guard<std::mutex> lock(mu_);
      --pending_;
    }
    done_cv_.notify_all();
  }

  std::thread worker_;
  std::mutex mu_;
  std::condition_variable cv_, done_cv_;
  std::deque<std::function<void()>> jobs_;
  long pending_ = 0;
  bool stop_ = false;
  std::exception_ptr error_;
};
}  // namespace

RabbitTrainResult train_rabbit_with(Sac<float>& sac, const RabbitTrainConfig& cfg, const RabbitTrainHook& hook) {
  using clock = std::chrono::steady_clock;
  MINNORM_REQUIRE(
      cfg.threads >= 1 && cfg.eval_interval >= 1 && cfg.eval_walk_steps >= 1 && !cfg.eval_start_seeds.empty(),
      "train_rabbit: threads ", cfg.threads, ", eval_interval ", cfg.eval_interval, ", eval_walk_steps ",
      cfg.eval_walk_steps, ", ", cfg.eval_start_seeds.size(), " evaluation starts");
  const std::string gait_error = gait_selection_error(cfg);
  MINNORM_REQUIRE(gait_error.empty(), "train_rabbit: ", gait_error);
  const auto wall0 = clock::now();
  RabbitTrainResult res;
  // The training noise is a stream of the training seed, so two seeds see different noise.
  RabbitEnvConfig env_cfg = cfg.env;
  env_cfg.noise_seed = derive_seed(cfg.seed, cfg.env.noise_seed);
  RabbitEnv env(env_cfg);
  Rng rng(cfg.seed);
  double recent = 0;  // reward over the latest env steps, for progress lines
  long recent_n = 0;
  // Selection walks: a snapshot of the policy (its actor and the learner's checkpoint record) walks on the
  // background thread (threads >= 2) or at once. Results land in their own slot. Memory stays bounded: at
  // most two snapshots wait for their walk, and a walked snapshot's record is written to --snapshots at once
  // and kept only while it is the best so far (the largest score, ties to the later one).
  struct Snapshot {
    RabbitEvalPoint point;
    io::CheckpointWriter record;
    double seconds = 0;
    long long plant_steps = 0;
  };
  std::deque<Snapshot> snaps;  // deque: slots stay put while more are added
  std::mutex mu;
  int last_walk = -1;
  Snapshot* best = nullptr;  // of the walked snapshots (under mu)
  WalkStudyConfig sel;
  sel.start_seeds = cfg.eval_start_seeds;
  sel.perturbation = cfg.eval_perturbation;
  sel.max_steps = cfg.eval_walk_steps;
  sel.milestones = {cfg.eval_walk_steps};
  sel.threads = std::max(1, cfg.threads - 1);
  sel.env = cfg.env;
  // A policy trained for robots that are not the model is selected on such robots and through the same noise.
  sel.noise = cfg.env.noise;
  sel.link_mass_min = cfg.env.link_mass_min, sel.link_mass_max = cfg.env.link_mass_max;
  // The gait walks: the same starts on the env's own plant, without noise.
  WalkStudyConfig gait_sel = sel;
  gait_sel.start_seeds.resize(static_cast<size_t>(cfg.gait_starts));  // at most the selection's (checked above)
  gait_sel.noise = {};
  gait_sel.link_mass_min = gait_sel.link_mass_max = 0;
  if (!cfg.snapshot_dir.empty()) std::filesystem::create_directories(cfg.snapshot_dir);
  BackgroundQueue queue(cfg.threads >= 2);
  double side_seconds = 0;
  if (cfg.side_job)
    queue.submit([&cfg, &side_seconds] {
      const auto t0 = clock::now();
      cfg.side_job();
      side_seconds = std::chrono::duration<double>(clock::now() - t0).count();
    });
  double wait_seconds = 0;
  auto run_eval = [&](long long step) {
    snaps.emplace_back();
    Snapshot& snap = snaps.back();
    snap.point.env_step = step;
    write_rabbit_policy(snap.record, sac, cfg.env.residual_limit);
    const std::vector<StudyController> controllers = {learned_study_controller("learned", sac.actor(), cfg.env)};
    const auto t0 = clock::now();
    queue.wait_below(2);
    queue.submit([&snap, controllers, &sel, &gait_sel, &mu, &last_walk, &best, &cfg] {
      const auto t1 = clock::now();
      const std::vector<StudyWalk> walks = run_walk_study(sel, controllers);
      RabbitEvalPoint& e = snap.point;
      for (const StudyWalk& w : walks) {
        e.steps_walked.push_back(w.result.steps_walked);
        e.score += w.result.steps_walked;
        snap.plant_steps += std::lround(w.result.sim_seconds / RabbitPlant::dt);
      }
      if (cfg.gait_starts > 0)
        for (const StudyWalk& w : run_walk_study(gait_sel, controllers)) {
          const WalkResult& r = w.result;
          e.gait_steps.push_back(r.steps_walked);
          const bool periodic = r.steps_walked >= cfg.eval_walk_steps &&
                                r.pre_impact_change_quantile(0.5, cfg.gait_skip) <= cfg.gait_change_limit;
          e.periodic_walks += periodic;
          if (periodic) e.score += r.steps_walked;
          snap.plant_steps += std::lround(r.sim_seconds / RabbitPlant::dt);
        }
      snap.seconds = std::chrono::duration<double>(clock::now() - t1).count();
      if (!cfg.snapshot_dir.empty())
        snap.record.save(
            (std::filesystem::path(cfg.snapshot_dir) / ("policy_" + std::to_string(e.env_step) + ".ckpt")).string());
      const std::lock_guard<std::mutex> lock(mu);
      last_walk = *std::min_element(e.steps_walked.begin(), e.steps_walked.end());
      // Walks may finish out of order (drain() runs them on two threads): compare by score, then env step.
      const bool better =
          !best || e.score > best->point.score || (e.score == best->point.score && e.env_step > best->point.env_step);
      Snapshot& loser = better ? (best ? *best : snap) : snap;
      if (better) best = &snap;
      if (&loser != best) loser.record = io::CheckpointWriter();
    });
    wait_seconds += std::chrono::duration<double>(clock::now() - t0).count();
  };
  const long long warmup = sac.config().warmup_steps;
  const auto train0 = clock::now();
  RabbitTrainStep step;
  train_sac(sac, env, cfg.env_steps, rng, end_step_callback([&](Sac<float>& learner, const SacStepInfo& info) {
              recent += info.reward;
              ++recent_n;
              if (info.episode_end) {
                RabbitCurvePoint p;
                p.env_step = info.env_step, p.episode = info.episodes, p.episode_return = info.episode_return;
                p.length = info.episode_length, p.mean_reward = info.episode_return / std::max(1L, info.episode_length);
                p.fell = env.last_step().fell, p.stepped = env.last_step().stepped, p.start = env.last_start();
                res.curve.push_back(p);
              }
              const long long k = info.env_step;
              if (k >= warmup && (k - warmup) % cfg.eval_interval == 0 && k != cfg.env_steps) run_eval(k);
              step.sac = info;
              step.progress_due = k % 250 == 0;
              if (step.progress_due) {
                step.mean_reward_recent = recent / std::max(1L, recent_n);
                recent = 0, recent_n = 0;
              }
              if (!hook) return false;
              {
                const std::lock_guard<std::mutex> lock(mu);
                step.last_eval_walk = last_walk;
              }
              return hook(learner, step);
            }));
  const double train_loop = std::chrono::duration<double>(clock::now() - train0).count();
  const double wait_in_loop = wait_seconds;
  run_eval(sac.env_steps());
  {
    const auto t0 = clock::now();
    queue.drain();
    wait_seconds += std::chrono::duration<double>(clock::now() - t0).count();
  }
  // The kept policy (chosen as the walks finished): the largest score, ties to the later one (more data).
  for (Snapshot& s : snaps) {
    res.eval_seconds += s.seconds;
    res.eval_env_steps += s.plant_steps;
    s.point.kept = &s == best;
    res.evals.push_back(s.point);
  }
  res.side_job_seconds = side_seconds;
  res.best_score = best->point.score;
  res.best_at = best->point.env_step;
  if (!cfg.best_path.empty()) best->record.save(cfg.best_path);
  res.eval_wait_seconds = wait_seconds;
  res.env_steps = sac.env_steps();
  res.updates = sac.updates();
  res.plant_seconds = env.plant_seconds();
  res.controller_seconds = env.controller_seconds();
  // What is left of the training loop: SAC acting and updates (and the loop's bookkeeping).
  res.sac_seconds = train_loop - res.plant_seconds - res.controller_seconds - wait_in_loop;
  res.wall_seconds = std::chrono::duration<double>(clock::now() - wall0).count();
  return res;
}

}  // namespace minnorm::bullet
