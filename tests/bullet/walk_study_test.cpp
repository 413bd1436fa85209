// Walks from many starts (minnorm_bullet/walk_study.hpp): one and two threads give the same walks, bit for
// bit; the distribution counts what the walks did (milestones, median, falls by cause); the nominal controller
// falls on the x2 plant and its falls carry a cause; seeds of training, selection and evaluation stay apart.
// The gait metrics of the distribution; noisy walks are the same on one and two threads, differ from the
// noise-free ones, and zero noise changes nothing. Policy files get distinct names.
#include "minnorm_bullet/walk_study.hpp"

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "check.hpp"

using namespace minnorm;

int main() {
  bullet::WalkStudyConfig c;
  c.start_seeds = bullet::start_seed_range(bullet::evaluation_start_seed, 3);
  c.max_steps = 3;
  c.milestones = {2, 3};
  const bullet::RabbitEnvConfig ec;
  const std::vector<bullet::StudyController> cs = {bullet::nominal_study_controller(ec),
                                                   bullet::true_model_study_controller(ec)};
  c.threads = 1;
  const auto a = bullet::run_walk_study(c, cs);
  c.threads = 2;
  long calls = 0;
  const auto b = bullet::run_walk_study(c, cs, [&](long done, long total) {
    ++calls;
    CHECK(done >= 1 && done <= total && total == 6);
  });
  CHECK(calls == 6);
  CHECK(a.size() == 6 && b.size() == 6);
  for (size_t i = 0; i < a.size() && i < b.size(); ++i) {
    CHECK(a[i].controller == static_cast<int>(i / 3) && a[i].start == static_cast<int>(i % 3));
    CHECK(a[i].start_seed == bullet::evaluation_start_seed + i % 3);
    CHECK(a[i].result.steps_walked == b[i].result.steps_walked);
    CHECK(a[i].result.fell == b[i].result.fell);
    CHECK(a[i].result.torque_rms == b[i].result.torque_rms);  // bit for bit
    CHECK(a[i].result.sim_seconds == b[i].result.sim_seconds);
    CHECK(a[i].result.samples.empty());  // record_starts = 0
  }
  const auto d = bullet::summarize_walk_study(c, cs, a);
  CHECK(d.size() == 2);
  for (const auto& x : d) {
    std::printf("%s\n", bullet::distribution_line(x).c_str());
    CHECK(x.walks == 3 && x.steps.size() == 3);
    int fell = 0, causes = 0, r2 = 0, r3 = 0;
    for (int s : x.steps) r2 += s >= 2, r3 += s >= 3;
    CHECK(x.reached[0] == r2 && x.reached[1] == r3);
    for (int k = 0; k < 3; ++k) fell += a[static_cast<size_t>(k + 3 * (&x - d.data()))].result.fell;
    for (int k = 0; k < bullet::fall_cause_count; ++k) causes += x.causes[static_cast<size_t>(k)];
    CHECK(x.fell == fell && causes == fell && x.causes[0] == 0);
  }
  // The nominal controller (x1 model) falls from every start on the x2 plant, within the 3-step cap.
  CHECK(d[0].fell == 3 && d[0].reached[1] == 0);
  for (size_t i = 0; i < 3; ++i) CHECK(a[i].result.fall_cause != bullet::FallCause::none);
  // The true-model controller walks from these starts.
  CHECK(d[1].reached[1] == 3);
  // Its gait metrics: medians over the walks reaching the first milestone; 3 steps are too few for a period.
  CHECK_NEAR(d[1].design.speed, 0.748, 2e-3);
  CHECK_MSG(d[1].speed_ratio_median > 0.8 && d[1].speed_ratio_median < 1.3, "speed ratio " << d[1].speed_ratio_median);
  CHECK(d[1].step_time_mean_median > 0.38 && d[1].step_time_mean_median < 0.52);
  CHECK(d[1].step_length_mean_median > 0.3 && d[1].step_length_mean_median < 0.4);
  CHECK(d[1].torque_change_mean_median > 0 && d[1].torque_power_above_median < 0.1);
  CHECK(std::isnan(d[1].pre_impact_change_median) && d[1].periods[0] == 3);
  const std::string dj = bullet::distribution_json(d[1]).dump();
  for (const char* key :
       {"\"speed_ratio_median\"", "\"torque_power_above_50hz_median\"", "\"periods\"", "\"unknown\": 3"})
    CHECK_MSG(dj.find(key) != std::string::npos, key << " missing in " << dj);
  // Noise: the same walks on one and two threads; zero noise with a seed is the noise-free study.
  bullet::WalkStudyConfig nc = c;
  nc.noise.sigma_q = 0.002, nc.noise.sigma_u = 1, nc.noise_seed = 9;
  nc.threads = 1;
  const auto n1 = bullet::run_walk_study(nc, {cs[1]});
  nc.threads = 2;
  const auto n2 = bullet::run_walk_study(nc, {cs[1]});
  nc.noise = {};
  const auto n0 = bullet::run_walk_study(nc, {cs[1]});
  for (size_t i = 0; i < 3; ++i) {
    CHECK(n1[i].result.torque_rms == n2[i].result.torque_rms);
    CHECK(n1[i].result.torque_rms != a[3 + i].result.torque_rms);
    CHECK(n0[i].result.torque_rms == a[3 + i].result.torque_rms);
    CHECK(n0[i].result.sim_seconds == a[3 + i].result.sim_seconds);
  }
  // Samples are kept for the first record_starts starts only.
  c.record_starts = 1;
  c.threads = 1;
  const auto r = bullet::run_walk_study(c, {cs[0]});
  CHECK(!r[0].result.samples.empty() && r[1].result.samples.empty());
  // Seed ranges are disjoint: selection 100.., evaluation 1000...
  CHECK(bullet::selection_start_seed + 900 <= bullet::evaluation_start_seed);
  CHECK_THROWS(bullet::start_seed_range(0, -1));
  bullet::WalkStudyConfig empty = c;
  empty.start_seeds.clear();
  CHECK_THROWS(bullet::run_walk_study(empty, cs));
  // The milestones of a study: 100 steps and the cap, or the cap alone up to 100.
  CHECK(bullet::walk_milestones(1000) == std::vector<int>({100, 1000}));
  CHECK(bullet::walk_milestones(100) == std::vector<int>({100}));
  CHECK(bullet::walk_milestones(20) == std::vector<int>({20}));
  CHECK_THROWS(bullet::walk_milestones(0));
  // The references by name.
  CHECK(bullet::reference_study_controller("nominal", ec).name == "nominal");
  CHECK(bullet::reference_study_controller("true", ec).name == "true");
  CHECK_THROWS(bullet::reference_study_controller("learned", ec));
  // Policy names: a run's policy.ckpt and its snapshots by the run folder, other files by their stem; names two
  // paths would share become the paths (a report keyed by name would otherwise keep one of them).
  using Names = std::vector<std::string>;
  CHECK(bullet::policy_names({"out/a/policy.ckpt", "out/b/policy.ckpt"}) == Names({"a", "b"}));
  CHECK(bullet::policy_names({"out/a/snapshots/policy_5000.ckpt"}) == Names({"a"}));
  CHECK(bullet::policy_names({"p/seed0.ckpt", "p/seed1.ckpt"}) == Names({"seed0", "seed1"}));
  CHECK(bullet::policy_names({"x/a/policy.ckpt", "y/a/policy.ckpt", "z/b.ckpt"}) ==
        Names({"x/a/policy.ckpt", "y/a/policy.ckpt", "b"}));
  CHECK(bullet::policy_names({"policy.ckpt"}) == Names({"policy.ckpt"}));
  CHECK_THROWS(bullet::policy_names({"a/policy.ckpt", "a/policy.ckpt"}));
  return minnorm_test::report();
}
