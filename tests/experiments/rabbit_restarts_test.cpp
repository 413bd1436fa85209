// The best of several train_rabbit runs (minnorm_experiments/rabbit_restarts.hpp) on a tiny budget: the ranking of
// screens, one run per seed with each kept policy screened from the screening starts, the best one evaluated, and
// that run the same as a single run of its seed (byte-identical policy); bad settings refused.
#include "minnorm_experiments/rabbit_restarts.hpp"

#include <filesystem>

#include "check.hpp"
#include "experiments/tiny_rabbit_training.hpp"
#include "minnorm_bullet/rabbit_policy_file.hpp"

using namespace minnorm;
using namespace minnorm::experiments;

namespace {
SacConfig tiny_sac() { return minnorm_test::tiny_rabbit_sac(0); }
std::string read(const std::filesystem::path& p) { return minnorm_test::file_bytes(p); }

RabbitScreen screen(int reached, int period_one, double torque_rms) {
  RabbitScreen s;
  s.walks = 20, s.reached = reached, s.period_one = period_one, s.torque_rms_median = torque_rms;
  return s;
}
}  // namespace

int main() {
  // Ranking: walks to the cap first, then period one, then the least torque; equal is not better.
  CHECK(screens_better(screen(18, 0, 90), screen(17, 17, 20)));
  CHECK(!screens_better(screen(17, 17, 20), screen(18, 0, 90)));
  CHECK(screens_better(screen(18, 5, 90), screen(18, 4, 20)));
  CHECK(screens_better(screen(18, 5, 30), screen(18, 5, 31)));
  CHECK(!screens_better(screen(18, 5, 30), screen(18, 5, 30)));

  const auto dir = std::filesystem::temp_directory_path() / "minnorm_rabbit_restarts_test";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  bullet::RabbitTrainConfig tc = bullet::default_rabbit_train_config();
  tc.env_steps = 400, tc.eval_interval = 200, tc.eval_walk_steps = 2, tc.gait_starts = 0;
  tc.eval_start_seeds = bullet::start_seed_range(bullet::selection_start_seed, 2);
  tc.seed = 7;
  RabbitEvaluationConfig evc;
  evc.starts = 1, evc.max_steps = 2, evc.threads = 2;
  RabbitScreenConfig sc;
  sc.starts = 3, sc.max_steps = 2;
  const auto path = [&](std::uint64_t s) { return (dir / ("seed" + std::to_string(s) + ".ckpt")).string(); };
  std::vector<std::pair<int, std::uint64_t>> runs;
  const RabbitRestarts r = run_rabbit_restarts_with(tc, tiny_sac(), evc, 3, sc, path,
                                                    [&](int k, std::uint64_t s) { runs.emplace_back(k, s); }, {});
  CHECK(runs.size() == 3u && runs[0] == std::make_pair(0, std::uint64_t{7}) && runs[2].second == 9u);
  CHECK(r.screens.size() == 3u && r.env_steps == 3 * tc.env_steps);
  for (size_t k = 0; k < r.screens.size(); ++k) {
    CHECK(r.screens[k].seed == 7 + k && r.screens[k].walks == sc.starts && r.screens[k].plant_steps > 0);
    CHECK(std::filesystem::exists(path(7 + k)));
    // The kept run is the first of the best: none is better, and no earlier one is as good.
    CHECK(!screens_better(r.screens[k], r.screens[static_cast<size_t>(r.kept)]));
    if (static_cast<int>(k) < r.kept) CHECK(screens_better(r.screens[static_cast<size_t>(r.kept)], r.screens[k]));
  }
  // The screen is what its walks measured: walking the kept policy from the screening starts again gives it.
  const std::uint64_t kept_seed = r.screens[static_cast<size_t>(r.kept)].seed;
  const SquashedGaussianPolicy<float> kept = bullet::load_rabbit_policy(path(kept_seed), 0, tiny_sac()).actor;
  const RabbitScreen again = screen_rabbit_policy(kept, tc.env, sc, 1);
  CHECK(again.reached == r.screens[static_cast<size_t>(r.kept)].reached);
  CHECK(again.torque_rms_median == r.screens[static_cast<size_t>(r.kept)].torque_rms_median);
  // The kept run is a single run of its seed, bit for bit, and it is the one evaluated.
  bullet::RabbitTrainConfig one = tc;
  one.seed = kept_seed, one.best_path = (dir / "single.ckpt").string();
  SacConfig s = tiny_sac();
  s.seed = kept_seed;
  Sac<float> learner(s);
  const bullet::RabbitTrainResult single = bullet::train_rabbit(learner, one);
  CHECK(read(dir / "single.ckpt") == read(path(kept_seed)));
  CHECK(single.best_at == r.run.train.best_at && single.best_score == r.run.train.best_score);
  CHECK(r.run.sac.seed == kept_seed);
  CHECK(r.run.evaluation.walks.size() == 3u);  // learned, nominal, true from the one start
  const io::Json j = restarts_json(r, sc);
  CHECK(j.dump().find("\"kept_seed\": " + std::to_string(kept_seed)) != std::string::npos);

  // Refused: no run; snapshots of several runs (their files would share names).
  CHECK_THROWS(run_rabbit_restarts_with(tc, tiny_sac(), evc, 0, sc, path, {}, {}));
  bullet::RabbitTrainConfig snap = tc;
  snap.snapshot_dir = (dir / "snaps").string();
  CHECK_THROWS(run_rabbit_restarts_with(snap, tiny_sac(), evc, 2, sc, path, {}, {}));
  std::filesystem::remove_all(dir);
  return minnorm_test::report();
}
