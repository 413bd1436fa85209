// train_rabbit's training, final evaluation and report (minnorm_bullet/rabbit_training.hpp, rabbit_report.hpp)
// on a tiny budget: one and two threads give the same selection walks, the same kept policy (byte-identical
// checkpoint) and the same final evaluation; the report writes its files with the old and the new keys.
#include "minnorm_experiments/rabbit_report.hpp"

#include <cstdio>
#include <filesystem>

#include "check.hpp"
#include "experiments/tiny_rabbit_training.hpp"
#include "minnorm_bullet/rabbit_policy_file.hpp"

using namespace minnorm;
using namespace minnorm::experiments;

namespace {
SacConfig tiny_sac() { return minnorm_test::tiny_rabbit_sac(2); }
std::string read(const std::filesystem::path& p) { return minnorm_test::file_bytes(p); }
}  // namespace

int main() {
  const auto dir = std::filesystem::temp_directory_path() / "minnorm_rabbit_report_test";
  std::filesystem::create_directories(dir);
  bullet::RabbitTrainConfig tc = bullet::default_rabbit_train_config();
  tc.env_steps = 500, tc.eval_interval = 100, tc.eval_walk_steps = 2;
  tc.eval_start_seeds = bullet::start_seed_range(bullet::selection_start_seed, 2);
  tc.gait_starts = 1, tc.gait_skip = 0;  // the gait walks too are the same on one and two threads
  bullet::RabbitTrainResult res[2];
  for (int t = 0; t < 2; ++t) {
    tc.threads = t + 1;
    tc.best_path = (dir / ("policy" + std::to_string(t) + ".ckpt")).string();
    Sac<float> sac(tiny_sac());
    res[t] = bullet::train_rabbit(sac, tc);
  }
  CHECK(res[0].evals.size() == 5 && res[1].evals.size() == 5);  // at 100, 200, 300, 400 and the end
  for (size_t i = 0; i < res[0].evals.size() && i < res[1].evals.size(); ++i) {
    CHECK(res[0].evals[i].env_step == res[1].evals[i].env_step);
    CHECK(res[0].evals[i].steps_walked == res[1].evals[i].steps_walked);
    CHECK(res[0].evals[i].gait_steps == res[1].evals[i].gait_steps && res[0].evals[i].gait_steps.size() == 1u);
    CHECK(res[0].evals[i].score == res[1].evals[i].score);
    CHECK(res[0].evals[i].kept == res[1].evals[i].kept);
  }
  CHECK(res[0].best_at == res[1].best_at && res[0].best_score == res[1].best_score);
  CHECK(res[0].eval_env_steps == res[1].eval_env_steps && res[0].eval_env_steps > 0);
  CHECK(read(dir / "policy0.ckpt") == read(dir / "policy1.ckpt"));
  int kept = 0;
  for (const auto& e : res[0].evals) kept += e.kept;
  CHECK(kept == 1);

  const bullet::RabbitPolicy policy = bullet::load_rabbit_policy((dir / "policy0.ckpt").string(), 0, tiny_sac());
  CHECK(policy.residual_limit == tc.env.residual_limit);
  experiments::RabbitEvaluationConfig evc;
  evc.starts = 2, evc.max_steps = 2;
  evc.threads = 1;
  const auto e1 = experiments::evaluate_rabbit(policy.actor, tc.env, evc);
  evc.threads = 2;
  const auto e2 = experiments::evaluate_rabbit(policy.actor, tc.env, evc);
  CHECK(e1.walks.size() == 6 && e2.walks.size() == 6);
  for (size_t i = 0; i < e1.walks.size() && i < e2.walks.size(); ++i) {
    CHECK(e1.walks[i].result.steps_walked == e2.walks[i].result.steps_walked);
    CHECK(e1.walks[i].result.torque_rms == e2.walks[i].result.torque_rms);
  }
  CHECK(!e1.first_walk(0).samples.empty() && e1.walks[1].result.samples.empty());
  CHECK(e1.study.start_seeds.front() == bullet::evaluation_start_seed);

  {
    io::OutputSet outputs(dir);
    experiments::write_rabbit_report(outputs, tc, res[0], e1, {2, 1, 1.0, tiny_sac(), "model.urdf", "gait.txt"});
    outputs.publish();
  }
  for (const char* f : {"summary.json", "learning_curve.csv", "learning_curve.svg", "eval_walks.csv", "final_walks.csv",
                        "comparison.csv", "comparison.svg"})
    CHECK_MSG(std::filesystem::exists(dir / f), f << " missing");
  const std::string j = read(dir / "summary.json");
  for (const char* key : {"\"env_steps\"",
                          "\"eval_env_steps\"",
                          "\"eval_start_seed\"",
                          "\"best_policy_env_step\"",
                          "\"time_seconds\"",
                          "\"learned\"",
                          "\"nominal\"",
                          "\"true\"",
                          "\"steps_walked\"",
                          "\"torque_rms\"",
                          "\"distribution\"",
                          "\"reached_2\"",
                          "\"median_steps\"",
                          "\"selection\"",
                          "\"model\": \"model.urdf\"",
                          "\"design_speed\"",
                          "\"speed_ratio\"",
                          "\"step_time_mean\"",
                          "\"step_length_q3\"",
                          "\"pre_impact_change2_median\"",
                          "\"period\"",
                          "\"torque_change_mean\"",
                          "\"torque_power_above_50hz\"",
                          "\"speed_ratio_median\"",
                          "\"periods\""})
    CHECK_MSG(j.find(key) != std::string::npos, key << " missing in summary.json");
  std::filesystem::remove_all(dir);
  return minnorm_test::report();
}
