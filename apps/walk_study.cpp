// walk_study: long walks of the RABBIT controllers on the x2 Bullet plant from many perturbed starts, reported as
// distributions: per controller, how many starts reach 100 and 1,000 steps, the median steps and why
// the falls happen. Controllers: learned (one per --policy file, train_rabbit's policy.ckpt), nominal (law (a) on
// the x1 model) and true (law (a) on the exact x2 model). Starts: perturbed_start seeds first-seed ..
// first-seed + starts - 1 (1000+ by default, disjoint from training and model selection). Writes summary.json,
// walks.csv and walks.svg. The walks run on --threads threads; every thread count gives the same numbers.
// Optional seeded sensor and actuator noise (--q-noise, --qdot-noise, --u-noise; walk.hpp's noisy_controller).
// Optional low-pass filter on what the controller sees (--obs-filter-hz; walk.hpp's filtered_controller).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <map>
#include <thread>

#include "minnorm/io/cli.hpp"
#include "minnorm/io/format.hpp"
#include "minnorm/io/progress.hpp"
#include "minnorm/io/svg.hpp"
#include "minnorm/rabbit/model_files.hpp"
#include "minnorm_bullet/rabbit_policy_file.hpp"
#include "minnorm_bullet/rabbit_training.hpp"
#include "minnorm_bullet/walk_study.hpp"

int main(int argc, char** argv) {
  using namespace minnorm;
  return io::run_app("walk_study", [&] {
    std::vector<std::string> policies, controllers = {"learned", "nominal", "true"};
    std::string out = "out/walk_study";
    rabbit::RabbitModelFiles files;
    double residual_limit = 0, torque_limit = 150, mass_scale = 2, sq = 0.025, sv = 0.1;
    int starts = 20, steps = 1000, threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    long first_seed = static_cast<long>(bullet::evaluation_start_seed), noise_seed = 0, mass_seed = 0;
    bullet::WalkStudyConfig sc;
    bullet::NoiseLevel noise;
    bool raw_starts = false, quiet = false, curve = false;
    io::Cli cli("walk_study",
                "Walk the RABBIT controllers from many perturbed starts on the Bullet plant and report\n"
                "the distribution of steps walked per controller (with why the falls happen).");
    cli.add_list("policy", policies, "train_rabbit policy.ckpt files, comma-separated (one learned controller each)")
        .add_list("controllers", controllers, "comma-separated, each at most once", {"learned", "nominal", "true"})
        .add("starts", starts, "perturbed starts", 1, 100000)
        .add("first-seed", first_seed, "perturbed_start seed of the first start (training and selection use others)",
             0L, std::numeric_limits<long>::max())
        .add("steps", steps, "step cap of each walk", 1, 1000000)
        .add("threads", threads, "worker threads (the numbers do not depend on it)", 1, 256)
        .add("sq", sq, "start perturbation of the joint angles, rad (std)", 0.0, 1.0)
        .add("sv", sv, "start perturbation of the joint velocities, rad/s (std)", 0.0, 10.0)
        .add_switch("curve", curve,
                    "the policies are train_rabbit --snapshots files (<run>/snapshots/policy_<env "
                    "step>.ckpt): also write curve.csv/.svg, walks to the cap against env steps per run")
        .add_switch("raw-starts", raw_starts, "keep draws that put the swing toe below the ground (not lifted)")
        .add("q-noise", noise.sigma_q, "sensor noise std on every coordinate of q the controllers see, rad (x, z: m)",
             0.0, 1.0)
        .add("qdot-noise", noise.sigma_qdot, "sensor noise std on every coordinate of qdot, rad/s (m/s)", 0.0, 100.0)
        .add("u-noise", noise.sigma_u, "actuator noise std added to the torque before the box, N m", 0.0, 1e4)
        .add("noise-seed", noise_seed, "seed of the noise (each start draws its own stream from it)", 0L,
             std::numeric_limits<long>::max())
        .add("obs-filter-hz", sc.obs_filter_hz,
             "first-order low-pass cut-off on what the controllers see, after the sensor noise, Hz (0: none): it "
             "keeps sensor noise out of the torque at the price of lag (30 is the setting measured in "
             "docs/beyond_the_paper.md; the default policy falls at 15)",
             0.0, 500.0)
        .add("mass-scale", mass_scale, "plant mass scale", 0.1, 10.0)
        .add("mass-min", sc.link_mass_min,
             "robots that are not the model: with --mass-max, each start's plant has "
             "each link's mass drawn independently in [min, max] x the model's, from --mass-seed (the true-model "
             "controller stays on the --mass-scale model); 0: --mass-scale for every link",
             0.0, 10.0)
        .add("mass-max", sc.link_mass_max, "upper end of the link-mass draw (see --mass-min)", 0.0, 10.0)
        .add("mass-seed", mass_seed, "seed of the link-mass draws (each start its own robot)", 0L,
             std::numeric_limits<long>::max())
        .add("residual-limit", residual_limit,
             "residual bound S the policies were trained with, N m: 0 takes each policy file's own (a file of an "
             "older train_rabbit records none); another value must agree with every file's",
             0.0, 150.0)
        .add("torque-limit", torque_limit, "actuator box, N m", 1.0, 1e4)
        .add("out", out, "output directory")
        .add_switch("quiet", quiet, "no progress output");
    files.add_flags(cli);
    if (!cli.parse(argc, argv)) return 0;
    files.load();

    // A flag that would be ignored is a mistake (a policy named but never walked used to exit 0 without a word).
    const bool learned = std::find(controllers.begin(), controllers.end(), "learned") != controllers.end();
    if (!policies.empty() && !learned)
      throw io::UsageError("--policy is given but --controllers has no 'learned' to walk it");
    if (curve && !learned) throw io::UsageError("--curve needs the learned controller in --controllers");
    if (residual_limit > 0 && !learned)
      throw io::UsageError("--residual-limit is given but --controllers has no 'learned' to walk");
    if (!bullet::valid_link_mass_range(sc.link_mass_min, sc.link_mass_max))
      throw io::UsageError("--mass-min and --mass-max go together, with 0 < min <= max");
    sc.mass_seed = static_cast<std::uint64_t>(mass_seed);

    sc.start_seeds = bullet::start_seed_range(static_cast<std::uint64_t>(first_seed), starts);
    sc.perturbation = {sq, sv, !raw_starts};
    sc.max_steps = steps;
    sc.milestones = bullet::walk_milestones(steps);
    sc.threads = threads;
    sc.noise = noise;
    sc.noise_seed = static_cast<std::uint64_t>(noise_seed);
    sc.env.plant_mass_scale = mass_scale;
    sc.env.torque_limit = torque_limit;
    bullet::use_model_files(sc.env, files);
    torque_limit = sc.env.torque_limit;  // cut to the model's effort limit
    std::vector<bullet::StudyController> cs;
    std::vector<long long> curve_steps;  // env step and run of each controller's snapshot (--curve)
    std::vector<std::string> curve_runs;
    std::map<std::string, double> bounds;  // residual bound of each learned controller, from its file
    for (const std::string& c : controllers) {
      if (c == "learned") {
        if (policies.empty()) throw io::UsageError("--controllers learned needs --policy FILE[,FILE...]");
        for (const std::string& p : policies)
          if (std::count(policies.begin(), policies.end(), p) > 1)
            throw io::UsageError("--policy: '" + p + "' is given twice");
        // Distinct names (the report is keyed by them); snapshots of one run share the run's name plus their step.
        const std::vector<std::string> names = curve ? policies : bullet::policy_names(policies);
        for (size_t i = 0; i < policies.size(); ++i) {
          const std::string& p = policies[i];
          bullet::RabbitPolicy policy;
          io::load_flag_file("--policy", [&] { policy = bullet::load_rabbit_policy(p, residual_limit); });
          std::filesystem::path parent = std::filesystem::path(p).parent_path();
          if (curve) {
            const long long step = bullet::snapshot_env_step(p);
            if (step < 0) throw io::UsageError("--curve: '" + p + "' is not named policy_<env step>.ckpt");
            curve_steps.resize(cs.size() + 1, -1);
            curve_steps[cs.size()] = step;
            if (parent.filename() == "snapshots") parent = parent.parent_path();
          }
          const std::string run = !curve                               ? names[i]
                                  : parent.filename().string().empty() ? p
                                                                       : parent.filename().string();
          if (curve) curve_runs.resize(cs.size() + 1), curve_runs[cs.size()] = run;
          const std::string tag = curve ? " @" + std::to_string(curve_steps[cs.size()]) : "";
          bullet::RabbitEnvConfig ec = sc.env;  // each policy with its own bound
          ec.residual_limit = policy.residual_limit;
          cs.push_back(bullet::learned_study_controller("learned " + run + tag, policy.actor, ec));
          bounds[cs.back().name] = policy.residual_limit;
        }
      } else {
        cs.push_back(bullet::reference_study_controller(c, sc.env));  // --controllers allows only these
      }
    }
    if (cs.empty()) throw io::UsageError("--controllers: none given");
    // Every flag and input file is checked above; the outputs are published together at the end.
    io::OutputSet outputs(io::prepare_out_dir(out));

    const auto wall0 = std::chrono::steady_clock::now();
    io::ProgressBar bar(static_cast<long>(cs.size()) * starts, "walks", !quiet);
    const auto walks = bullet::run_walk_study(sc, cs, [&](long done, long) { bar.update(done); });
    bar.finish();
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    const auto dist = bullet::summarize_walk_study(sc, cs, walks);

    io::Json j;
    j.set("starts", starts).set("first_seed", first_seed).set("steps", steps).set("sq", sq).set("sv", sv);
    j.set("swing_toe_lifted", !raw_starts).set("mass_scale", mass_scale);
    j.set("torque_limit", torque_limit).set("threads", threads).set("wall_seconds", wall);
    j.set("q_noise", noise.sigma_q).set("qdot_noise", noise.sigma_qdot).set("u_noise", noise.sigma_u);
    j.set("link_mass_min", sc.link_mass_min).set("link_mass_max", sc.link_mass_max).set("mass_seed", mass_seed);
    j.set("noise_seed", noise_seed).set("obs_filter_hz", sc.obs_filter_hz);
    int lifted = 0;
    for (const auto& w : walks) lifted += w.controller == 0 && w.start_state.raw_swing_toe_z < 0;
    j.set("starts_with_swing_toe_below_ground", lifted);
    double sim = 0;
    for (const auto& d : dist) sim += d.sim_seconds;
    j.set("sim_seconds", sim);
    io::Json per;
    for (const auto& d : dist) {
      io::Json c = bullet::distribution_json(d);
      if (bounds.count(d.name)) c.set("residual_limit", bounds.at(d.name));
      per.set(d.name, c);
    }
    j.set("controllers", per);
    j.write(outputs.path("summary.json"));
    bullet::write_study_walks_csv(outputs.path("walks.csv"), cs, walks);
    bullet::write_study_svg(outputs.path("walks.svg"),
                            "steps walked from " + std::to_string(starts) + " perturbed starts (x" +
                                io::short_number(mass_scale) + " plant, cap " + std::to_string(steps) + ")",
                            dist, steps);
    if (curve) {
      std::vector<bullet::StudyCurvePoint> pts;
      for (const auto& d : dist) {
        const size_t k = static_cast<size_t>(&d - dist.data());
        if (k >= curve_runs.size() || curve_runs[k].empty()) continue;
        bullet::StudyCurvePoint p;
        p.run = curve_runs[k];
        p.env_step = curve_steps[k];
        p.reached = d.reached.back(), p.walks = d.walks, p.median_steps = d.median_steps;
        pts.push_back(p);
      }
      bullet::write_study_curve(outputs.path("curve.csv"), outputs.path("curve.svg"),
                                "learning curve: " + std::to_string(starts) + " perturbed starts (seeds " +
                                    std::to_string(first_seed) + "+), cap " + std::to_string(steps) + " steps",
                                pts, steps);
    }
    outputs.publish();
    for (const auto& d : dist) std::printf("%s\n", bullet::distribution_line(d).c_str());
    std::printf(
        "%d of %d raw draws put the swing toe below the ground (%s); %.0f s simulated in %.1f s wall on %d "
        "threads\nwrote %s\n",
        lifted, starts, raw_starts ? "kept as drawn" : "lifted onto it", sim, wall, threads, out.c_str());
    return 0;
  });
}
