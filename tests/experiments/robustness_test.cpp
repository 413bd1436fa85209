// The robustness study (minnorm_experiments/robustness.hpp) on a tiny grid: --threads 1 and 2 give identical
// walks, noiseless cells are copied to every seed, noise changes a walk, and bad grids are refused.
#include "minnorm_experiments/robustness.hpp"
#include "check.hpp"

using namespace minnorm;
using namespace minnorm::bullet;
using namespace minnorm::experiments;

static bool same(const RobustnessWalk& a, const RobustnessWalk& b) {
  return a.mass_index == b.mass_index && a.noise_index == b.noise_index && a.seed_index == b.seed_index &&
         a.controller == b.controller && a.steps_walked == b.steps_walked && a.fell == b.fell &&
         a.sim_seconds == b.sim_seconds && a.torque_rms == b.torque_rms;  // bit for bit
}

int main() {
  // An untrained residual of train_rabbit's shape: what matters here is determinism, not walking.
  const RabbitPolicy actor{make_sac_actor<float>(rabbit_sac_config(3)), 40};
  RobustnessConfig c;
  c.mass_scales = {1.0, 2.0};
  c.noises = {NoiseLevel{}, NoiseLevel{1e-3, 0, 0}, NoiseLevel{0, 0, 20}};
  c.seeds = 2;
  c.seed = 7;
  c.max_steps = 2;
  CHECK(robustness_walk_count(c) == 2 * (1 + 2 * 2) * 3);

  c.threads = 1;
  const std::vector<RobustnessWalk> one = run_robustness(c, &actor);
  c.threads = 2;
  long calls = 0, last = 0;
  const std::vector<RobustnessWalk> two = run_robustness(c, &actor, [&](long done, long total) {
    ++calls;
    last = done;
    CHECK(total == robustness_walk_count(c));
  });
  CHECK(calls == robustness_walk_count(c) && last == calls);
  CHECK(one.size() == 2u * 3u * 2u * 3u && two.size() == one.size());
  int identical = 0;
  for (size_t i = 0; i < one.size() && i < two.size(); ++i) identical += same(one[i], two[i]);
  CHECK_MSG(identical == static_cast<int>(one.size()), identical << " of " << one.size() << " walks identical");

  // Order (mass, noise, seed, controller); noiseless cells are the same walk for every seed index.
  int copies_ok = 0, noise_changes = 0, walked = 0;
  for (size_t i = 0; i < one.size(); ++i) {
    const RobustnessWalk& w = one[i];
    CHECK(w.controller == c.controllers[i % 3]);
    CHECK(w.seed_index == static_cast<int>(i / 3 % 2));
    walked += w.steps_walked > 0;
    if (w.noise_index == 0 && w.seed_index == 1) {
      RobustnessWalk s0 = one[i - 3];
      s0.seed_index = 1;
      copies_ok += same(s0, w);
    }
    // The same cell without noise (noise index 0, seed 0): noise must change the walk.
    if (w.noise_index > 0) {
      const size_t base = static_cast<size_t>(w.mass_index) * (3 * 2 * 3) + i % 3;
      noise_changes += one[base].torque_rms != w.torque_rms;
    }
  }
  CHECK(copies_ok == 2 * 3);
  CHECK_MSG(noise_changes == 2 * 2 * 2 * 3, noise_changes << " noisy walks differ from their noiseless cell");
  CHECK(walked > 0);  // the true-model controller takes its 2 steps at least at x1
  // Noise seeds: distinct across cells, independent of the controller.
  CHECK(robustness_walk_seed(c, 0, 1, 0) != robustness_walk_seed(c, 0, 1, 1));
  CHECK(robustness_walk_seed(c, 0, 2, 0) != robustness_walk_seed(c, 1, 2, 0));

  // Bad grids.
  RobustnessConfig bad = c;
  bad.seeds = 0;
  CHECK_THROWS(run_robustness(bad, &actor));
  bad = c;
  bad.noises = {NoiseLevel{-1, 0, 0}};
  CHECK_THROWS(run_robustness(bad, &actor));
  bad = c;
  CHECK_THROWS(run_robustness(bad, nullptr));  // the learned controller without a policy
  bad.controllers = {RobustController::nominal};
  bad.mass_scales = {1.0};
  bad.noises = {NoiseLevel{}};
  bad.max_steps = 1;
  CHECK(run_robustness(bad, nullptr).size() == 2u);  // one walk per seed index, no policy needed
  return minnorm_test::report();
}
