// robustness_rabbit: how many steps (cap 100) the nominal, true-model and learned RABBIT controllers walk on
// the Bullet plant across mass scales (1 to 3) and sensor / actuator noise, optionally seen through a low-pass
// filter (--obs-filter-hz). The learned residual is trained once by the library's train_rabbit (its defaults) or
// loaded with --policy (several side by side).
// Writes robustness.csv (one row per mass, noise level and seed), robustness.svg (heat maps of the mean
// steps over seeds) and summary.json. Walks run on --threads threads with identical results for any count.
#include <chrono>
#include <cstdio>
#include <sstream>
#include <thread>

#include "minnorm/io/cli.hpp"
#include "minnorm/io/format.hpp"
#include "minnorm/io/heatmap_svg.hpp"
#include "minnorm/io/json.hpp"
#include "minnorm/io/progress.hpp"
#include "minnorm/rabbit/model_files.hpp"
#include "minnorm_experiments/robustness_report.hpp"

int main(int argc, char** argv) {
  using namespace minnorm;
  using experiments::RobustController;
  return io::run_app("robustness_rabbit", [&] {
    std::vector<std::string> policy_files;
    std::string out = "out/robustness";
    // Noise levels (standard deviations per 1 ms period), each varied alone with the others at zero: zero, a
    // middle level and one at which the true-model controller fails at x2. Measured at x2 (3 seeds, 30-step
    // cap), true-model / learned (train_rabbit --seed 0) steps: q 1e-4: 30 / 30, 3e-4: 22 / 30, 1e-3: 8 / 6; qdot 1e-3:
    // 30 / 30,
    // 5e-3: 16 / 30, 2e-2: 6 / 4; u 5: 30 / 30, 10: 28 / 30, 20: 13 / 30, 40: 8 / 7. The fragile one is law (a)
    // itself: laws (b) and (c) on the same true model walked 30 of 30 at q 1e-3 and at qdot 2e-2. Noise on the
    // hip's x, z alone changes nothing (the dynamics and outputs do not depend on them).
    std::vector<double> q_levels = {3e-4, 1e-3}, qdot_levels = {5e-3, 2e-2}, u_levels = {10, 40};
    double mass_min = 1.0, mass_max = 3.0, mass_step = 0.25, residual_limit = 0, obs_filter_hz = 0;
    int seeds = 3, max_steps = 100, threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    long seed = 1, train_seed = 0;
    bool quiet = false;
    rabbit::RabbitModelFiles files;
    io::Cli cli("robustness_rabbit",
                "Steps walked (cap --max-steps) by the nominal, true-model and learned RABBIT controllers on the\n"
                "Bullet plant over mass scales and sensor (q, qdot) / actuator (u) noise, each noise varied alone.\n"
                "The learned controller is trained once at x2 (train_rabbit's defaults, --train-seed) or loaded.");
    cli.add_list("policy", policy_files,
                 "policy.ckpt files of train_rabbit, comma-separated, one learned panel each; "
                 "empty: train one with train_rabbit's defaults (about 1 minute)")
        .add("train-seed", train_seed, "seed of that training (without --policy)", 0L, std::numeric_limits<long>::max())
        .add("residual-limit", residual_limit,
             "residual bound S, N m: with --policy, 0 takes each file's own (a file of an older train_rabbit records "
             "none) and another value must agree with it; without, the bound of the training here (0: "
             "train_rabbit's default)",
             0.0, 150.0)
        .add("mass-min", mass_min, "smallest plant mass scale", 0.1, 10.0)
        .add("mass-max", mass_max, "largest plant mass scale", 0.1, 10.0)
        .add("mass-step", mass_step, "mass scale step", 0.01, 10.0)
        // Ranges: a std dev beyond a radian (or 10 rad/s, 1000 N m) is no longer sensor or actuator noise.
        .add_list("q-levels", q_levels,
                  "nonzero std devs of the sensor noise on q, rad (m for x, z), comma-separated; empty: none", 1e-9,
                  1.0)
        .add_list("qdot-levels", qdot_levels,
                  "nonzero std devs of the sensor noise on qdot, rad/s, comma-separated; empty: none", 1e-9, 10.0)
        .add_list("u-levels", u_levels,
                  "nonzero std devs of the actuator noise on u, N m, comma-separated; empty: none", 1e-9, 1000.0)
        .add("obs-filter-hz", obs_filter_hz,
             "first-order low-pass cut-off on what every controller sees, after the sensor noise, Hz (0: none; 30 is "
             "the setting measured in docs/beyond_the_paper.md)",
             0.0, 500.0)
        .add("seeds", seeds, "walks per noisy cell (noiseless cells are deterministic: walked once)", 1, 1000)
        .add("seed", seed, "base seed of every walk's noise (each derived from its cell)", 0L,
             std::numeric_limits<long>::max())
        .add("max-steps", max_steps, "step cap of one walk", 1, 100000)
        .add("threads", threads, "worker threads for the walks (results do not depend on it)", 1, 256)
        .add("out", out, "output directory")
        .add_switch("quiet", quiet, "no progress output");
    files.add_flags(cli);
    if (!cli.parse(argc, argv)) return 0;
    files.load();
    if (mass_max < mass_min) throw io::UsageError("--mass-max is below --mass-min");
    experiments::RobustnessConfig rc;
    rc.mass_scales.clear();
    for (int i = 0; mass_min + i * mass_step <= mass_max + 1e-9; ++i)
      rc.mass_scales.push_back(mass_min + i * mass_step);
    rc.noises = {bullet::NoiseLevel{}};
    for (double s : q_levels) rc.noises.push_back({s, 0, 0});
    for (double s : qdot_levels) rc.noises.push_back({0, s, 0});
    for (double s : u_levels) rc.noises.push_back({0, 0, s});
    rc.seeds = seeds, rc.seed = static_cast<std::uint64_t>(seed), rc.max_steps = max_steps, rc.threads = threads;
    rc.obs_filter_hz = obs_filter_hz;
    bullet::RabbitTrainConfig tc = bullet::default_rabbit_train_config();
    tc.seed = static_cast<std::uint64_t>(train_seed);
    tc.threads = threads;
    if (policy_files.empty() && residual_limit > 0) tc.env.residual_limit = residual_limit;
    bullet::use_model_files(tc.env, files);
    rc.env = tc.env;
    std::vector<bullet::RabbitPolicy> actors(std::max<size_t>(1, policy_files.size()));
    for (size_t i = 0; i < policy_files.size(); ++i)  // checked before any work
      io::load_flag_file("--policy", [&] { actors[i] = bullet::load_rabbit_policy(policy_files[i], residual_limit); });
    const auto dir = io::prepare_out_dir(out);
    // All outputs (a policy trained here too) are published together at the end (io/atomic_file.hpp).
    io::OutputSet outputs(dir);
    const auto wall0 = std::chrono::steady_clock::now();

    // The learned controller: loaded, or trained here (the best policy by evaluation walks, as train_rabbit).
    double train_seconds = 0;
    if (policy_files.empty()) {
      tc.best_path = outputs.path("policy.ckpt");
      Sac<float> trainer(bullet::rabbit_sac_config(tc.seed));
      io::ProgressBar bar(tc.env_steps, "train", !quiet);
      const bullet::RabbitTrainResult tr = bullet::train_rabbit(
          trainer, tc, end_step_callback([&](auto&, const bullet::RabbitTrainStep& i) {
            if (i.progress_due)
              bar.update(static_cast<long>(i.sac.env_step), "eval walk " + std::to_string(i.last_eval_walk));
          }));
      bar.finish();
      train_seconds = tr.wall_seconds;
      actors[0] = bullet::load_rabbit_policy(tc.best_path);
    }
    rc.controllers = {RobustController::nominal, RobustController::true_model};
    experiments::LearnedPolicies learned;
    std::vector<std::string> learned_titles;
    for (size_t i = 0; i < actors.size(); ++i) {
      rc.controllers.push_back(RobustController::learned);
      learned.push_back(&actors[i]);
      const std::string bound = "S = " + io::short_number(actors[i].residual_limit) + " N m";
      learned_titles.push_back(policy_files.empty()
                                   ? "learned (trained here, seed " + std::to_string(train_seed) + ", " + bound + ")"
                                   : "learned: " + policy_files[i] + " (" + bound + ")");
    }

    const auto walks0 = std::chrono::steady_clock::now();
    io::ProgressBar bar(experiments::robustness_walk_count(rc), "walks", !quiet);
    const std::vector<experiments::RobustnessWalk> walks =
        experiments::run_robustness(rc, learned, [&](long done, long) { bar.update(done); });
    bar.finish();
    const double walk_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - walks0).count();

    const experiments::RobustnessSummary sum = experiments::summarize_robustness(rc, walks, learned_titles);
    experiments::write_robustness_csv(outputs, "robustness.csv", rc, walks, sum);
    io::write_heatmap_svg(
        outputs.path("robustness.svg"),
        experiments::robustness_heatmap(
            rc, sum,
            {"Noise: i.i.d. normal each 1 ms period, one kind at a time; sensor noise on what the controller sees,",
             "actuator noise added to u before the 150 N m box. Every walk starts from the published gait state."}));

    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    io::Json j;
    experiments::set_robustness_json(j, rc, sum);
    j.set("seeds", seeds).set("seed", seed).set("max_steps", max_steps).set("threads", threads);
    j.set("obs_filter_hz", obs_filter_hz);
    std::vector<std::string> used = policy_files;
    if (used.empty()) used.push_back((dir / "policy.ckpt").string());
    j.set("policies", used).set("trained_here", policy_files.empty()).set("train_seed", train_seed);
    j.set("walks", experiments::robustness_walk_count(rc)).set("results", static_cast<long>(walks.size()));
    j.set("wall_seconds", wall).set("train_seconds", train_seconds).set("walk_seconds", walk_seconds);
    std::printf("%-8s %s\n", "", "mean steps over seeds, by noise level (rows) and mass scale (columns)");
    for (size_t k = 0; k < sum.keys.size(); ++k) {
      std::printf("%s (mean %.1f steps, %.0f%% of walks at the cap)\n", sum.titles[k].c_str(),
                  sum.overall_mean_steps[k], 100 * sum.fraction_at_cap[k]);
      for (size_t n = 0; n < rc.noises.size(); ++n) {
        std::printf("  %-24s", experiments::noise_level_label(rc.noises[n]).c_str());
        for (double v : sum.mean_steps[k][n]) std::printf(" %5.1f", v);
        std::printf("\n");
      }
    }
    j.set("model", files.model_path).set("gait", files.gait_path);
    j.write(outputs.path("summary.json"));
    outputs.publish();
    std::printf(
        "%ld walks (%zu results: noiseless cells are copied to every seed) on %d threads in %.1f s "
        "(training %.1f s); wall %.1f s; wrote %s\n",
        experiments::robustness_walk_count(rc), walks.size(), threads, walk_seconds, train_seconds, wall, out.c_str());
    return 0;
  });
}
