// Robustness of the RABBIT controllers: steps walked on the Bullet plant across plant mass
// scales and noise, for the nominal controller (law (a) on the x1 model), the true-model controller (law (a)
// on the plant's own model, x mass) and learned ones (u_m + a SAC residual; several policies side by side).
// Noise (walk.hpp's NoiseLevel and noisy_controller), i.i.d. normal each 1 ms period: sensor noise on what the
// controller sees, q + N(0, sigma_q^2) on every coordinate of q (m for x, z; rad for angles) and qdot +
// N(0, sigma_qdot^2); actuator noise on what the plant gets, u + N(0, sigma_u^2) before the 150 N m box.
// Every walk starts from the published gait state; optionally every controller sees q and qdot through a low-pass
// filter after the noise (obs_filter_hz). Determinism: a walk's noise comes from a seed derived from its grid cell
// (mass, noise level, seed index), never from a shared generator, and results are stored by job index, so any
// thread count gives the same results; the three controllers of a cell see the same noise sequence. A noiseless
// cell is deterministic: it is walked once and that result is given to every seed index.
#pragma once

#include <cmath>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "minnorm/core/parallel.hpp"
#include "minnorm/core/random.hpp"
#include "minnorm/core/require.hpp"
#include "minnorm_bullet/rabbit_policy_file.hpp"
#include "minnorm_bullet/rabbit_training.hpp"

namespace minnorm::experiments {

enum class RobustController { nominal = 0, true_model = 1, learned = 2 };
inline constexpr int robust_controller_count = 3;
inline const char* robust_controller_name(RobustController c) {
  return c == RobustController::nominal ? "nominal" : c == RobustController::true_model ? "true" : "learned";
}

struct RobustnessConfig {
  std::vector<double> mass_scales = {1.0, 1.25, 1.5, 1.75, 2.0, 2.25, 2.5, 2.75, 3.0};
  std::vector<bullet::NoiseLevel> noises = {{}};
  int seeds = 3;           // noisy cells: this many walks, seed indices 0 .. seeds-1
  std::uint64_t seed = 0;  // base of every derived noise seed
  int max_steps = 100;     // cap of one walk
  int threads = 1;
  std::vector<RobustController> controllers = {RobustController::nominal, RobustController::true_model,
                                               RobustController::learned};
  bullet::RabbitEnvConfig env{};  // torque box, plant settings (its mass scale is set per cell); S is each policy's
  // A low-pass filter on what every controller sees, after the sensor noise (walk.hpp's filtered_controller), Hz;
  // 0: none (the noise reaches the controller as drawn).
  double obs_filter_hz = 0;
};

struct RobustnessWalk {
  int mass_index = 0, noise_index = 0, seed_index = 0;
  RobustController controller = RobustController::nominal;
  int learned_index = -1;  // which learned policy (the i-th learned entry of RobustnessConfig::controllers)
  double mass_scale = 1;
  bullet::NoiseLevel noise{};
  int steps_walked = 0;
  bool fell = false;
  double sim_seconds = 0, torque_rms = 0;
};

// The noise seed of a cell (shared by its controllers).
inline std::uint64_t robustness_walk_seed(const RobustnessConfig& c, int mass_index, int noise_index, int seed_index) {
  const auto cell = static_cast<std::uint64_t>(
      (static_cast<long long>(mass_index) * static_cast<long long>(c.noises.size()) + noise_index) * c.seeds +
      seed_index);
  return derive_seed(c.seed, cell);
}

// One walk of the study (any thread; builds its own plant and controller); `learned` is the policy (actor and residual
// bound) of a learned walk.
inline RobustnessWalk robustness_walk(const RobustnessConfig& c, const bullet::RabbitPolicy* learned, int mass_index,
                                      int noise_index, int seed_index, RobustController which, int learned_index = 0) {
  RobustnessWalk w;
  w.mass_index = mass_index, w.noise_index = noise_index, w.seed_index = seed_index, w.controller = which;
  if (which == RobustController::learned) w.learned_index = learned_index;
  w.mass_scale = c.mass_scales[static_cast<size_t>(mass_index)];
  w.noise = c.noises[static_cast<size_t>(noise_index)];
  bullet::RabbitEnvConfig ec = c.env;
  ec.plant_mass_scale = w.mass_scale;
  const rabbit::Gait& gait = ec.plant.gait;
  const rabbit::ControllerConfig cc = bullet::RabbitEnv::nominal_config(ec);
  rabbit::TorqueLaw inner;
  if (which == RobustController::learned) {
    MINNORM_REQUIRE(learned != nullptr, "robustness_walk: the learned controller needs a policy");
    inner = bullet::as_torque_law(std::make_shared<const bullet::LearnedRabbitController<float>>(
        learned->actor, gait, learned->residual_limit, ec.torque_limit, ec.base_model));
  } else {
    const double model_scale = which == RobustController::true_model ? w.mass_scale : 1.0;
    inner = bullet::as_torque_law(
        std::make_shared<const rabbit::RabbitController>(ec.base_model.scaled(model_scale), gait, cc));
  }
  const rabbit::TorqueLaw control =
      bullet::noisy_controller(bullet::filtered_controller(std::move(inner), c.obs_filter_hz), w.noise,
                               robustness_walk_seed(c, mass_index, noise_index, seed_index));
  const bullet::WalkResult r = bullet::rabbit_walk(ec, control, gait.q0, gait.dq0, c.max_steps, false);
  w.steps_walked = r.steps_walked, w.fell = r.fell, w.sim_seconds = r.sim_seconds, w.torque_rms = r.torque_rms;
  return w;
}

// Walks run_robustness takes (noiseless cells once).
inline long robustness_walk_count(const RobustnessConfig& c) {
  long n = 0;
  for (const bullet::NoiseLevel& l : c.noises) n += l.noiseless() ? 1 : c.seeds;
  return n * static_cast<long>(c.mass_scales.size() * c.controllers.size());
}

// How many RobustController::learned entries c.controllers has (each walks its own policy).
inline size_t robustness_learned_count(const RobustnessConfig& c) {
  size_t n = 0;
  for (RobustController k : c.controllers) n += k == RobustController::learned;
  return n;
}

// learned[i]: the policy of the i-th RobustController::learned entry of RobustnessConfig::controllers.
using LearnedPolicies = std::vector<const bullet::RabbitPolicy*>;

// Every walk of the grid, in the order (mass, noise, seed, controller); progress(done, total) is called
// (serialized) after each walk. Runs on c.threads threads (core/parallel.hpp).
inline std::vector<RobustnessWalk> run_robustness(const RobustnessConfig& c, const LearnedPolicies& learned,
                                                  const std::function<void(long, long)>& progress = {}) {
  MINNORM_REQUIRE(!c.mass_scales.empty() && !c.noises.empty() && c.seeds >= 1 && c.max_steps >= 1 && c.threads >= 1 &&
                      !c.controllers.empty(),
                  "run_robustness: ", c.mass_scales.size(), " mass scales, ", c.noises.size(), " noise levels, seeds ",
                  c.seeds, ", max_steps ", c.max_steps, ", threads ", c.threads, ", ", c.controllers.size(),
                  " controllers");
  for (double m : c.mass_scales) MINNORM_REQUIRE(m > 0, "run_robustness: mass scale ", m, ", expected > 0");
  MINNORM_REQUIRE(c.obs_filter_hz >= 0 && std::isfinite(c.obs_filter_hz), "run_robustness: obs_filter_hz ",
                  c.obs_filter_hz, ", expected >= 0 (0: no filter)");
  for (const bullet::NoiseLevel& n : c.noises)
    MINNORM_REQUIRE(n.sigma_q >= 0 && n.sigma_qdot >= 0 && n.sigma_u >= 0, "run_robustness: noise (", n.sigma_q, ", ",
                    n.sigma_qdot, ", ", n.sigma_u, "), expected >= 0");
  const size_t n_learned = robustness_learned_count(c);
  MINNORM_REQUIRE(learned.size() == n_learned, "run_robustness: ", n_learned, " learned controllers, ", learned.size(),
                  " policies");
  for (const auto* p : learned) MINNORM_REQUIRE(p != nullptr, "run_robustness: the learned controller needs a policy");
  // The jobs: noiseless cells once (seed index 0).
  struct Job {
    int m, n, s;
    RobustController k;
    int l;  // learned index
  };
  std::vector<Job> jobs;
  const int nm = static_cast<int>(c.mass_scales.size()), nn = static_cast<int>(c.noises.size());
  for (int m = 0; m < nm; ++m)
    for (int n = 0; n < nn; ++n)
      for (int s = 0; s < (c.noises[static_cast<size_t>(n)].noiseless() ? 1 : c.seeds); ++s)
        for (int l = 0; RobustController k : c.controllers) {
          jobs.push_back({m, n, s, k, k == RobustController::learned ? l : -1});
          l += k == RobustController::learned;
        }
  // One block per walk (core/parallel.hpp): each writes its own slot, so the thread count changes nothing.
  std::vector<RobustnessWalk> done(jobs.size());
  std::mutex mu;
  long finished = 0;
  parallel_for_blocks(static_cast<int>(jobs.size()), c.threads, [&](int b) {
    const Job& job = jobs[static_cast<size_t>(b)];
    const auto* policy = job.l >= 0 ? learned[static_cast<size_t>(job.l)] : nullptr;
    done[static_cast<size_t>(b)] = robustness_walk(c, policy, job.m, job.n, job.s, job.k, job.l);
    const std::lock_guard<std::mutex> lock(mu);
    ++finished;
    if (progress) progress(finished, static_cast<long>(jobs.size()));
  });
  // Expand the noiseless cells to every seed index.
  std::vector<RobustnessWalk> out;
  out.reserve(static_cast<size_t>(nm) * nn * c.seeds * c.controllers.size());
  size_t j = 0;
  for (int m = 0; m < nm; ++m)
    for (int n = 0; n < nn; ++n) {
      const bool once = c.noises[static_cast<size_t>(n)].noiseless();
      const size_t first = j;
      for (int s = 0; s < c.seeds; ++s) {
        if (once) j = first;
        for (size_t k = 0; k < c.controllers.size(); ++k) {
          RobustnessWalk w = done[j++];
          w.seed_index = s;
          out.push_back(w);
        }
      }
    }
  return out;
}

// One policy for every learned entry (nullptr: none; refused if c has a learned controller).
inline std::vector<RobustnessWalk> run_robustness(const RobustnessConfig& c, const bullet::RabbitPolicy* learned,
                                                  const std::function<void(long, long)>& progress = {}) {
  return run_robustness(c, LearnedPolicies(robustness_learned_count(c), learned), progress);
}

}  // namespace minnorm::experiments
