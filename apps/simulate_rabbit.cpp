// simulate_rabbit: walk the Bullet RABBIT plant (any mass scale) with a model-based RES-CLF controller
// built on the nominal (x1) or the true (x plant scale) model, one of the three laws of rabbit/controllers.hpp;
// write summary.json, log.csv and SVG plots (paper's figure 5 panels, a stick-figure strip, an animated walk).
// Optional seeded sensor and actuator noise (--q-noise, --qdot-noise, --u-noise; walk.hpp's noisy_controller).
// Optional low-pass filter on what the controller sees (--obs-filter-hz; walk.hpp's filtered_controller).
#include <cstdio>

#include "minnorm/io/cli.hpp"
#include "minnorm/io/format.hpp"
#include "minnorm/io/progress.hpp"
#include "minnorm/rabbit/controllers.hpp"
#include "minnorm/rabbit/model_files.hpp"
#include "minnorm_bullet/perturbed_start.hpp"
#include "minnorm_bullet/rabbit_policy_file.hpp"
#include "minnorm_bullet/rabbit_training.hpp"
#include "minnorm_experiments/walk_report.hpp"

int main(int argc, char** argv) {
  using namespace minnorm;
  using rabbit::Q;
  return io::run_app("simulate_rabbit", [&] {
    std::string controller = "nominal", law = "min-norm", out = "out/rabbit", policy_file;
    double residual_limit = 0, obs_filter_hz = 0;
    double mass_scale = 1.0, torque_limit = 150.0, eps = 0.07, anim_start = 0, anim_seconds = 4;
    int steps = 100, iterations = bullet::RabbitPlantConfig{}.solver_iterations,
        substeps = bullet::RabbitPlantConfig{}.substeps;
    long seed = -1, noise_seed = 0;
    bullet::NoiseLevel noise;
    bool quiet = false;
    rabbit::RabbitModelFiles files;
    io::Cli cli("simulate_rabbit",
                "Walk RABBIT in Bullet (1 ms control period) with a RES-CLF controller of the nominal (x1) or\n"
                "the true (x mass-scale) model; the paper's plant is --mass-scale 2.");
    cli.add("controller", controller,
            "model the controller is built on; learned: nominal law (a) plus the residual of --policy",
            {"nominal", "true", "learned"})
        .add("policy", policy_file, "policy.ckpt of train_rabbit (with --controller learned)")
        .add("residual-limit", residual_limit,
             "residual bound S the policy was trained with, N m: 0 takes the one the policy file records (a "
             "file of an older train_rabbit records none); another value must agree with it",
             0.0, 150.0)
        .add("law", law,
             "control law: min-norm = (a) min-norm over u (the paper's u_m), min-norm-yddot = (b) min-norm over "
             "yddot, pd = (c) feedback linearization plus PD",
             {"min-norm", "min-norm-yddot", "pd"})
        .add("mass-scale", mass_scale, "plant mass scale (masses, inertias, rotor)", 0.1, 10.0)
        .add("steps", steps, "walking steps to simulate", 1, 100000)
        .add("torque-limit", torque_limit,
             "per-joint torque bound in N m, at most the model's effort limit; 0 = that limit alone (public code: 150)",
             0.0, 1e4)
        .add("eps", eps, "RES-CLF eps", 1e-3, 1.0)
        .add("seed", seed, "perturb the start (0.025 rad, 0.1 rad/s normal) with this seed; -1 = none", -1L,
             std::numeric_limits<long>::max())
        .add("q-noise", noise.sigma_q, "sensor noise std on every coordinate of q the controller sees, rad (x, z: m)",
             0.0, 1.0)
        .add("qdot-noise", noise.sigma_qdot, "sensor noise std on every coordinate of qdot, rad/s (m/s)", 0.0, 100.0)
        .add("u-noise", noise.sigma_u, "actuator noise std added to the torque before the box, N m", 0.0, 1e4)
        .add("noise-seed", noise_seed, "seed of the sensor and actuator noise", 0L, std::numeric_limits<long>::max())
        .add("obs-filter-hz", obs_filter_hz,
             "first-order low-pass cut-off on what the controller sees, after the sensor noise, Hz (0: none): it "
             "keeps sensor noise out of the torque at the price of lag (30 is the setting measured in "
             "docs/beyond_the_paper.md; the default policy falls at 15)",
             0.0, 500.0)
        .add("iterations", iterations, "Bullet solver iterations", 1, 1000)
        .add("substeps", substeps, "Bullet steps per 1 ms period", 1, 100)
        .add("animation-start", anim_start, "walk_animation.svg: sim time of its first frame, s", 0.0, 1e6)
        .add("animation-seconds", anim_seconds, "walk_animation.svg: length, s (25 frames per second)", 0.04, 60.0)
        .add("out", out, "output directory")
        .add_switch("quiet", quiet, "no progress output");
    files.add_flags(cli);
    if (!cli.parse(argc, argv)) return 0;
    files.load();

    const rabbit::Gait gait = files.gait;
    const rabbit::Model plant_model = files.model(mass_scale);
    const rabbit::Model ctrl_model = files.model(controller == "true" ? mass_scale : 1.0);
    // The box the actuators apply: the flag's, cut to the model's effort limit (with 0, that limit alone).
    const double box = plant_model.torque_box(torque_limit);
    rabbit::ControllerConfig cc;
    cc.law = rabbit::parse_law(law);
    cc.clf.eps = eps;
    if (torque_limit > 0) cc.torque_limit = box;
    const rabbit::RabbitController ctrl(ctrl_model, gait, cc);
    // The learned residual (train_rabbit): u = u_m + S tanh(mu(obs)) on the x1 model's law (a).
    std::shared_ptr<bullet::LearnedRabbitController<float>> learned;
    if (controller == "learned") {
      if (policy_file.empty()) throw io::UsageError("--controller learned needs --policy FILE");
      if (law != "min-norm") throw io::UsageError("--controller learned uses the min-norm law (a)");
      bullet::RabbitPolicy policy;
      io::load_flag_file("--policy", [&] { policy = bullet::load_rabbit_policy(policy_file, residual_limit); });
      residual_limit = policy.residual_limit;
      learned = std::make_shared<bullet::LearnedRabbitController<float>>(policy.actor, gait, residual_limit, box,
                                                                         files.model());
    } else if (!policy_file.empty()) {
      throw io::UsageError("--policy needs --controller learned");
    } else if (residual_limit > 0) {
      throw io::UsageError("--residual-limit needs --controller learned");
    }
    // Only now, with every flag and file checked: a usage error leaves no folder behind.
    const auto dir = io::prepare_out_dir(out);
    io::OutputSet outputs(dir);

    bullet::RabbitPlantConfig pc;
    pc.gait = gait;
    pc.toe_radius = files.description.toe_radius;
    pc.solver_iterations = iterations;
    pc.substeps = substeps;
    bullet::RabbitPlant plant(plant_model, pc);
    Q q0 = gait.q0, dq0 = gait.dq0;
    if (seed >= 0) bullet::perturbed_start(plant_model, gait, static_cast<std::uint64_t>(seed), 0.025, 0.1, q0, dq0);
    plant.set_state(q0, dq0);

    bullet::WalkConfig wc;
    wc.max_steps = steps;
    wc.torque_limit = box;
    io::ProgressBar bar(steps, "walk", !quiet);
    bullet::LearnedRabbitController<float>::Workspace learned_ws;
    const rabbit::TorqueLaw control = bullet::noisy_controller(
        bullet::filtered_controller(
            [&](const Q& q, const Q& v) { return learned ? learned->act(q, v, learned_ws) : ctrl.act(q, v); },
            obs_filter_hz),
        noise, static_cast<std::uint64_t>(noise_seed));
    const auto r = bullet::walk(plant, control, gait, ctrl.clf(), wc, [&](const bullet::WalkSample& s) {
      if (!quiet && static_cast<long>(std::lround(s.t * 1000)) % 500 == 0) bar.update(s.step);
    });
    bar.update(r.steps_walked);
    bar.finish();

    const rabbit::GaitDesign design = rabbit::gait_design(files.model(1.0), gait);
    io::Json j = experiments::walk_summary(r, plant_model.total_mass(), design);
    j.set("controller", controller)
        .set("law", law)
        .set("mass_scale", mass_scale)
        .set("controller_mass_scale", ctrl_model.mass_scale);
    if (learned) j.set("policy", policy_file).set("residual_limit", residual_limit);
    j.set("torque_limit", box).set("eps", eps).set("seed", seed).set("steps_requested", steps);
    j.set("solver_iterations", iterations).set("substeps", substeps);
    j.set("q_noise", noise.sigma_q).set("qdot_noise", noise.sigma_qdot).set("u_noise", noise.sigma_u);
    j.set("noise_seed", noise_seed).set("obs_filter_hz", obs_filter_hz);
    j.set("model", files.model_path).set("gait", files.gait_path);
    j.write(outputs.path("summary.json"));
    const int every = r.samples.size() > 20000 ? 10 : 1;  // decimate long logs to 10 ms
    experiments::write_walk_log(outputs.path("log.csv"), r, every);
    const std::string title = controller + " controller (" + law + "), plant mass x" + io::short_number(mass_scale);
    experiments::write_walk_plots(outputs.path("tracking.svg"), r, title, every);
    experiments::write_stick_strip(outputs.path("walk.svg"), plant_model, r, 0.1);
    experiments::WalkAnimation anim;
    anim.t0 = std::min(anim_start, std::max(0.0, r.sim_seconds - 0.04));
    anim.seconds = anim_seconds;
    anim.title = title;
    experiments::write_walk_animation(outputs.path("walk_animation.svg"), plant_model, r, anim);
    outputs.publish();

    std::printf("%s, %s law, plant x%g: %d steps%s, %.2f s simulated in %.2f s wall\n", controller.c_str(), law.c_str(),
                mass_scale, r.steps_walked,
                r.fell ? (" then fell at " + io::short_number(r.fall_time) + " s (" + r.fall_reason + ")").c_str() : "",
                r.sim_seconds, r.wall_seconds);
    std::printf("speed %.3f m/s, torque rms %.2f / peak %.1f N m, ||y|| rms %.4f rad\n", r.mean_speed, r.torque_rms,
                r.torque_peak, r.tracking_error_rms);
    // Periodicity (walk.hpp): the raw post-impact sample is mostly the 1 ms clock's jitter against the
    // impact; the Poincare section (swing toe descending through 2 cm, interpolated) is the gait's own.
    std::printf(
        "step-to-step change, last 5 steps: post-impact sample (raw) %.2g, Poincare section %.2g "
        "(after step 20: median %.2g, p90 %.2g, max %.2g)\n",
        r.final_post_impact_change(), r.final_pre_impact_change(), r.pre_impact_change_quantile(0.5),
        r.pre_impact_change_quantile(0.9), r.pre_impact_change_quantile(1.0));
    std::printf("%s\n", experiments::gait_metrics_line(r, design).c_str());
    std::printf("wrote %s\n", out.c_str());
    return 0;
  });
}
