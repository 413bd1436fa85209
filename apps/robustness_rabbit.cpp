// robustness_rabbit: how many steps (cap 100) the nominal, true-model and learned RABBIT controllers walk on
// the Bullet plant across mass scales (1 to 3) and sensor / actuator noise. The learned
// residual is trained once at x2 by the library's train_rabbit (its defaults) or loaded with --policy.
// Writes robustness.csv (one row per mass, noise level and seed), robustness.svg (heat maps of the mean
// steps over seeds) and summary.json. Walks run on --threads threads with identical results for any count.
#include <chrono>
#include <cstdio>
#include <sstream>
#include <thread>

#include "minnorm/io/cli.hpp"
#include "minnorm/io/csv.hpp"
#include "minnorm/io/format.hpp"
#include "minnorm/io/heatmap_svg.hpp"
#include "minnorm/io/json.hpp"
#include "minnorm/io/progress.hpp"
#include "minnorm/rabbit/model_files.hpp"
#include "minnorm_bullet/robustness.hpp"

namespace {
using namespace minnorm;

std::string level_label(const bullet::NoiseLevel& n) {
  char b[64];
  if (n.sigma_q > 0) std::snprintf(b, sizeof b, "q noise %g rad", n.sigma_q);
  else if (n.sigma_qdot > 0) std::snprintf(b, sizeof b, "qdot noise %g rad/s", n.sigma_qdot);
  else if (n.sigma_u > 0) std::snprintf(b, sizeof b, "u noise %g N m", n.sigma_u);
  else std::snprintf(b, sizeof b, "no noise");
  return b;
}
}  // namespace

int main(int argc, char** argv) {
  using bullet::RobustController;
  return io::run_app("robustness_rabbit", [&] {
    std::string policy_file, out = "out/robustness";
    // Noise levels (standard deviations per 1 ms period), each varied alone with the others at zero: zero, a
    // middle level and one at which the true-model controller fails at x2. Measured at x2 (3 seeds, 30-step
    // cap), true-model / learned (train_rabbit --seed 0) steps: q 1e-4: 30 / 30, 3e-4: 22 / 30, 1e-3: 8 / 6; qdot 1e-3: 30 / 30,
    // 5e-3: 16 / 30, 2e-2: 6 / 4; u 5: 30 / 30, 10: 28 / 30, 20: 13 / 30, 40: 8 / 7. The fragile one is law (a)
    // itself: laws (b) and (c) on the same true model walked 30 of 30 at q 1e-3 and at qdot 2e-2. Noise on the
    // hip's x, z alone changes nothing (the dynamics and outputs do not depend on them).
    std::vector<double> q_levels = {3e-4, 1e-3}, qdot_levels = {5e-3, 2e-2}, u_levels = {10, 40};
    double mass_min = 1.0, mass_max = 3.0, mass_step = 0.25;
    int seeds = 3, max_steps = 100, threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    long seed = 1, train_seed = 0;
    bool quiet = false;
    rabbit::RabbitModelFiles files;
    io::Cli cli("robustness_rabbit",
                "Steps walked (cap --max-steps) by the nominal, true-model and learned RABBIT controllers on the\n"
                "Bullet plant over mass scales and sensor (q, qdot) / actuator (u) noise, each noise varied alone.\n"
                "The learned controller is trained once at x2 (train_rabbit's defaults, --train-seed) or loaded.");
    cli.add("policy", policy_file, "policy.ckpt of train_rabbit; empty: train one at x2 (about 1-2 minutes)")
        .add("train-seed", train_seed, "seed of that training (without --policy)", 0L, std::numeric_limits<long>::max())
        .add("mass-min", mass_min, "smallest plant mass scale", 0.1, 10.0)
        .add("mass-max", mass_max, "largest plant mass scale", 0.1, 10.0)
        .add("mass-step", mass_step, "mass scale step", 0.01, 10.0)
        // Ranges: a std dev beyond a radian (or 10 rad/s, 1000 N m) is no longer sensor or actuator noise.
        .add_list("q-levels", q_levels,
                  "nonzero std devs of the sensor noise on q, rad (m for x, z), comma-separated; empty: none", 1e-9, 1.0)
        .add_list("qdot-levels", qdot_levels,
                  "nonzero std devs of the sensor noise on qdot, rad/s, comma-separated; empty: none", 1e-9, 10.0)
        .add_list("u-levels", u_levels, "nonzero std devs of the actuator noise on u, N m, comma-separated; empty: none",
                  1e-9, 1000.0)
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
    bullet::RobustnessConfig rc;
    rc.mass_scales.clear();
    for (int i = 0; mass_min + i * mass_step <= mass_max + 1e-9; ++i) rc.mass_scales.push_back(mass_min + i * mass_step);
    rc.noises = {bullet::NoiseLevel{}};
    for (double s : q_levels) rc.noises.push_back({s, 0, 0});
    for (double s : qdot_levels) rc.noises.push_back({0, s, 0});
    for (double s : u_levels) rc.noises.push_back({0, 0, s});
    rc.seeds = seeds, rc.seed = static_cast<std::uint64_t>(seed), rc.max_steps = max_steps, rc.threads = threads;
    bullet::RabbitTrainConfig tc = bullet::default_rabbit_train_config();
    tc.seed = static_cast<std::uint64_t>(train_seed);
    tc.threads = threads;
    bullet::use_model_files(tc.env, files);
    rc.env = tc.env;
    policy::SquashedGaussianPolicy<float> actor;
    if (!policy_file.empty())  // checked before any work
      io::load_flag_file("--policy", [&] { actor = bullet::load_rabbit_actor(policy_file); });
    const auto dir = io::prepare_out_dir(out);
    // All outputs (a policy trained here too) are published together at the end (io/atomic_file.hpp).
    io::OutputSet outputs(dir);
    const auto wall0 = std::chrono::steady_clock::now();

    // The learned controller: loaded, or trained here (the best policy by evaluation walks, as train_rabbit).
    double train_seconds = 0;
    if (policy_file.empty()) {
      tc.best_path = outputs.path("policy.ckpt");
      learn::Sac<float> trainer(bullet::rabbit_sac_config(tc.seed));
      io::ProgressBar bar(tc.env_steps, "train", !quiet);
      const bullet::RabbitTrainResult tr = bullet::train_rabbit(trainer, tc, [&](long long k, long, double, int walk) {
        bar.update(static_cast<long>(k), "eval walk " + std::to_string(walk));
      });
      bar.finish();
      train_seconds = tr.wall_seconds;
      actor = bullet::load_rabbit_actor(tc.best_path);
    }

    const auto walks0 = std::chrono::steady_clock::now();
    io::ProgressBar bar(bullet::robustness_walk_count(rc), "walks", !quiet);
    const std::vector<bullet::RobustnessWalk> walks =
        bullet::run_robustness(rc, &actor, [&](long done, long) { bar.update(done); });
    bar.finish();
    const double walk_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - walks0).count();

    // robustness.csv: one row per (mass, noise, seed); walks come in that order, controllers innermost.
    const size_t nk = rc.controllers.size(), nm = rc.mass_scales.size(), nn = rc.noises.size();
    std::vector<std::string> header = {"mass_scale", "sigma_q", "sigma_qdot", "sigma_u", "seed"};
    for (RobustController k : rc.controllers) header.push_back(std::string("steps_") + bullet::robust_controller_name(k));
    for (RobustController k : rc.controllers) header.push_back(std::string("torque_rms_") + bullet::robust_controller_name(k));
    io::CsvWriter csv(outputs.path("robustness.csv"), header);
    // mean[k][noise][mass]: mean steps over seeds.
    std::vector<std::vector<std::vector<double>>> mean(nk, std::vector<std::vector<double>>(nn, std::vector<double>(nm, 0)));
    for (size_t i = 0; i < walks.size(); i += nk) {
      const bullet::RobustnessWalk& w = walks[i];
      std::vector<double> row = {w.mass_scale, w.noise.sigma_q, w.noise.sigma_qdot, w.noise.sigma_u,
                                 static_cast<double>(w.seed_index)};
      for (size_t k = 0; k < nk; ++k) row.push_back(walks[i + k].steps_walked);
      for (size_t k = 0; k < nk; ++k) row.push_back(walks[i + k].torque_rms);
      csv.row(row);
      for (size_t k = 0; k < nk; ++k)
        mean[k][static_cast<size_t>(w.noise_index)][static_cast<size_t>(w.mass_index)] +=
            walks[i + k].steps_walked / static_cast<double>(rc.seeds);
    }
    csv.close();

    io::Heatmap hm;
    hm.title = "RABBIT on Bullet: steps walked (mean of " + std::to_string(seeds) + " seeds, cap " +
               std::to_string(max_steps) + ")";
    hm.xlabel = "plant mass scale";
    hm.colorbar_label = "steps";
    hm.vmin = 0, hm.vmax = max_steps;
    for (double m : rc.mass_scales) hm.col_labels.push_back(io::short_number(m));
    for (const auto& n : rc.noises) hm.row_labels.push_back(level_label(n));
    const char* titles[] = {"nominal (x1 model)", "true model (x mass)", "learned (trained at x2)"};
    for (size_t k = 0; k < nk; ++k) hm.panels.push_back({titles[static_cast<int>(rc.controllers[k])], mean[k]});
    hm.notes = {"Noise: i.i.d. normal each 1 ms period, one kind at a time; sensor noise on what the controller sees,",
                "actuator noise added to u before the 150 N m box. Every walk starts from the published gait state.",
                std::string("Learned: ") + (policy_file.empty() ? "trained here by train_rabbit (seed " +
                                                                      std::to_string(train_seed) + ")"
                                                                : policy_file)};
    io::write_heatmap_svg(outputs.path("robustness.svg"), hm);

    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    io::Json j;
    j.set("mass_scales", rc.mass_scales);
    std::vector<double> sq, sv, su;
    for (const auto& n : rc.noises) sq.push_back(n.sigma_q), sv.push_back(n.sigma_qdot), su.push_back(n.sigma_u);
    j.set("sigma_q", sq).set("sigma_qdot", sv).set("sigma_u", su);
    j.set("seeds", seeds).set("seed", seed).set("max_steps", max_steps).set("threads", threads);
    j.set("policy", policy_file.empty() ? (dir / "policy.ckpt").string() : policy_file);
    j.set("trained_here", policy_file.empty()).set("train_seed", train_seed);
    j.set("walks", bullet::robustness_walk_count(rc)).set("results", static_cast<long>(walks.size())).set("wall_seconds", wall).set("train_seconds", train_seconds);
    j.set("walk_seconds", walk_seconds);
    std::printf("%-8s %s\n", "", "mean steps over seeds, by noise level (rows) and mass scale (columns)");
    for (size_t k = 0; k < nk; ++k) {
      io::Json m;
      double total = 0;
      int full = 0;
      for (size_t i = k; i < walks.size(); i += nk) total += walks[i].steps_walked, full += walks[i].steps_walked >= max_steps;
      const double cells = static_cast<double>(walks.size() / nk);
      m.set("mean_steps", total / cells).set("fraction_at_cap", full / cells);
      for (size_t n = 0; n < nn; ++n) m.set(level_label(rc.noises[n]), mean[k][n]);
      j.set(bullet::robust_controller_name(rc.controllers[k]), m);
      std::printf("%s (mean %.1f steps, %.0f%% of walks at the cap)\n", titles[static_cast<int>(rc.controllers[k])],
                  total / cells, 100 * full / cells);
      for (size_t n = 0; n < nn; ++n) {
        std::printf("  %-24s", level_label(rc.noises[n]).c_str());
        for (size_t mi = 0; mi < nm; ++mi) std::printf(" %5.1f", mean[k][n][mi]);
        std::printf("\n");
      }
    }
    j.set("model", files.model_path).set("gait", files.gait_path);
    j.write(outputs.path("summary.json"));
    outputs.publish();
    std::printf("%ld walks (%zu results: noiseless cells are copied to every seed) on %d threads in %.1f s "
                "(training %.1f s); wall %.1f s; wrote %s\n",
                bullet::robustness_walk_count(rc), walks.size(), threads, walk_seconds, train_seconds, wall, out.c_str());
    return 0;
  });
}
