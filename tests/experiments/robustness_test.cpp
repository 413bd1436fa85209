// The robustness study (minnorm_experiments/robustness.hpp) on a tiny grid: --threads 1 and 2 give identical
// walks, noiseless cells are copied to every seed, noise changes a walk, a filter on what the controllers see
// takes noise out of the torque, and bad grids are refused.
#include "minnorm_experiments/robustness.hpp"
#include "check.hpp"
#include "minnorm_experiments/robustness_report.hpp"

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

  // A 30 Hz filter on what the controllers see, after the noise: through 1e-3 rad on q at x2 the true-model
  // controller's torque carries less of the noise (rms over the same 2 steps 40.2 against 43.1 N m when written; a
  // filter before the noise would pass the noise on), and every walk changes.
  RobustnessConfig f = c;
  f.threads = 2;
  f.obs_filter_hz = 30;
  const std::vector<RobustnessWalk> filtered = run_robustness(f, &actor);
  CHECK(filtered.size() == one.size());
  int filter_changes = 0;
  for (size_t i = 0; i < one.size() && i < filtered.size(); ++i) filter_changes += !same(one[i], filtered[i]);
  CHECK_MSG(filter_changes == static_cast<int>(one.size()),
            filter_changes << " of " << one.size() << " walks changed by the filter");
  // The heat map says so in its title (a figure read apart from its command).
  const io::Heatmap plain = robustness_heatmap(c, summarize_robustness(c, one, {"learned"}), {"a note"});
  const io::Heatmap behind = robustness_heatmap(f, summarize_robustness(f, filtered, {"learned"}), {"a note"});
  CHECK_MSG(plain.title.find("filter") == std::string::npos &&
                behind.title.find("; 30 Hz filter on what they see)") != std::string::npos,
            "titles: '" << plain.title << "', '" << behind.title << "'");
  CHECK(plain.notes.size() == 1 && behind.notes.size() == 2 && behind.notes[0] == "a note" &&
        behind.notes[1].find("low-pass at 30 Hz") != std::string::npos);
  // Index of (mass x2, noise q 1e-3, seed 0, true-model): (1 * 3 + 1) * 2 * 3 + 1.
  const size_t tq = (1 * 3 + 1) * 2 * 3 + 1;
  CHECK(one[tq].controller == RobustController::true_model && one[tq].mass_index == 1 && one[tq].noise_index == 1);
  CHECK(one[tq].steps_walked == 2 && filtered[tq].steps_walked == 2);
  CHECK_MSG(filtered[tq].torque_rms < 0.95 * one[tq].torque_rms,
            "true-model torque rms through q noise: " << filtered[tq].torque_rms << " filtered, " << one[tq].torque_rms
                                                      << " unfiltered");

  // Bad grids.
  RobustnessConfig bad = c;
  bad.obs_filter_hz = -1;
  CHECK_THROWS(run_robustness(bad, &actor));
  bad = c;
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
