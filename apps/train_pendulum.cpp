// train_pendulum: learn the min-norm stabilizing controller of the true double pendulum from one-step transitions,
// starting from the half-size model's controller (Westenbroek et al. IV-A); or re-evaluate a saved one (--evaluate).
#include <cstdio>
#include <cstring>

#include "minnorm/io/cli.hpp"
#include "minnorm/io/memory_budget.hpp"
#include "minnorm_experiments/pendulum_controller_file.hpp"
#include "minnorm_experiments/pendulum_report.hpp"

int main(int argc, char** argv) {
  using namespace minnorm;
  using namespace minnorm::experiments;
  return io::run_app("train_pendulum", [&] {
    // A preset sets the defaults; flags after it override them.
    std::string preset = "default", evaluate_file;
    for (int i = 1; i < argc; ++i) {
      if (std::strcmp(argv[i], "--preset") == 0 && i + 1 < argc) preset = argv[i + 1];
      if (std::strncmp(argv[i], "--preset=", 9) == 0) preset = argv[i] + 9;
    }
    PendulumExperimentConfig cfg = preset == "paper" ? pendulum_paper_preset() : PendulumExperimentConfig{};
    auto& fit = std::get<LocalModelFitConfig>(cfg.learners);
    auto& terms = std::get<ClfTermsFitConfig>(cfg.learners);
    auto& pg = std::get<PolicyGradientConfig>(cfg.learners);
    auto& ars = std::get<ArsConfig>(cfg.learners);
    auto& sac = std::get<SacLearnerConfig>(cfg.learners);
    std::string out = "out/pendulum";
    bool quiet = false;
    double max_memory_gb = io::default_max_memory_gb;
    using R = PendulumRanges;
    io::Cli cli("train_pendulum",
                "Learn u = u_m + delta_u(x, theta) for the true double pendulum from transitions (u_m: the half-size\n"
                "model's min-norm controller); compare with the true min-norm controller u* in open and closed loop.");
    cli.add("preset", preset,
            "defaults: ours (structured basis, dt 1 ms, lambda 1e4, fit, 60 s of data) or the "
            "paper's (500 plain RBFs, dt 0.05, lambda 10, pg, 500 s)",
            {"default", "paper"})
        .add("learner", cfg.learner,
             "learner: terms (learned CLF terms a, b + exact min-norm law), fit (local "
             "models + exact solve of the penalty loss), pg (the paper's policy gradient), ars, sac",
             pendulum_learner_names())
        .add("basis", cfg.basis, "basis of delta_u", {"rbf", "structured"})
        .add("dt", cfg.dt, "control period of the data (s)", R::dt.lo, R::dt.hi)
        .add("epochs", cfg.epochs, "training epochs", R::epochs.lo, R::epochs.hi)
        .add("rollouts", cfg.rollouts, "one-step rollouts per epoch (even for pg)", R::rollouts.lo, R::rollouts.hi)
        .add("centres", cfg.centres, "RBF centres (parameters: 2 per centre for rbf, 8 for structured)", R::centres.lo,
             R::centres.hi)
        .add("width", cfg.width, "RBF width in centre spacings", R::width.lo, R::width.hi)
        .add("lambda", cfg.lambda, "penalty weight lambda", R::lambda.lo, R::lambda.hi)
        .add("noise", pg.noise, "probing noise std s (pg, N m)", 1e-9, 1e3)
        .add("step", pg.step, "policy-gradient step eta_0 (pg)", 1e-9, 1.0)
        .add("ars-step", ars.step, "ARS step alpha", 1e-9, 1e3)
        .add("probe", fit.probe, "probing step length for the local models (fit, N m)", 1e-6, 100.0)
        .add("theta-ridge", cfg.theta_ridge,
             "ridge on theta in the fit learner's and the oracle's objective, relative "
             "to mean diag E[Phi'Phi]",
             R::theta_ridge.lo, R::theta_ridge.hi)
        .add("terms-centres", terms.centres, "terms: RBF centres over q", R::terms_centres.lo, R::terms_centres.hi)
        .add("terms-width", terms.width, "terms: RBF width over q (rad)", R::terms_width.lo, R::terms_width.hi)
        .add("margin", terms.margin, "terms: the law asks dV/dt <= -(1 + margin) sigma", R::margin.lo, R::margin.hi)
        .add("sac-scale", sac.scale, "SAC residual range (N m)", 1e-6, 1e4)
        .add("measurement-noise", cfg.measurement_noise,
             "std of normal noise on every coordinate of the next state "
             "the learner measures (rad, rad/s)",
             0.0, 1.0)
        .add("torque-limit", cfg.torque_limit, "actuator limit |u_j| (N m; default: none)", R::torque_limit.lo,
             R::torque_limit.hi)
        .add("threads", cfg.threads, "worker threads (the numbers do not depend on it)", 1, 256)
        .add("seed", cfg.seed, "random seed (training data and RBF centres)")
        .add("oracle-states", cfg.oracle_states, "states in the oracle's fixed batch", 10, 1000000)
        .add("test-states", cfg.test_states, "states on which losses and loss_gap are measured", 10, 10000000)
        .add("stabilize-states", cfg.stabilize_states, "closed-loop starts (stabilized and converged shares)",
             R::stabilize_states.lo, R::stabilize_states.hi)
        .add("evaluate", evaluate_file,
             "re-evaluate a saved controller (policy.ckpt of a run) with its own settings "
             "instead of training (takes only --out, --quiet, --threads, --oracle-states, --test-states)")
        .add("max-memory-gb", max_memory_gb, "refuse a run whose estimated memory exceeds this many GB", 0.01, 1e6)
        .add("out", out, "output directory")
        .add_switch("quiet", quiet, "no progress output");
    if (!cli.parse(argc, argv)) return 0;
    // The file fixes the controller and the settings it was learned and evaluated with.
    cli.only_with("evaluate", {"out", "quiet", "threads", "oracle-states", "test-states", "max-memory-gb"});
    if (cfg.learner == "pg" && cfg.rollouts % 2 != 0)
      throw io::UsageError("--rollouts must be even for pg (antithetic pairs), got " + std::to_string(cfg.rollouts));
    cfg.progress = !quiet;
    PendulumControllerFile file;
    if (!evaluate_file.empty())
      io::load_flag_file("--evaluate", [&] { file = load_pendulum_controller(evaluate_file); });
    const PendulumExperimentConfig sized = evaluate_file.empty() ? cfg : pendulum_config_of(file, cfg);
    const auto num = [](long v) { return std::to_string(v); };
    io::require_memory(pendulum_memory_bytes(sized), max_memory_gb,
                       "--learner " + sized.learner + " --basis " + sized.basis + " --centres " + num(sized.centres) +
                           " --epochs " + num(sized.epochs) + " --rollouts " + num(sized.rollouts) +
                           " --oracle-states " + num(sized.oracle_states));
    io::OutputSet outputs(io::prepare_out_dir(out));  // every file appears at publish(), together
    const PendulumResult r =
        evaluate_file.empty() ? run_pendulum_experiment(cfg) : evaluate_pendulum_controller(file, cfg);
    if (!evaluate_file.empty()) cfg = pendulum_config_of(file, cfg);  // report the file's settings, not the defaults
    std::string policy_file;
    if (evaluate_file.empty() && r.controller) {
      policy_file = outputs.final_path("policy.ckpt");
      save_pendulum_controller(outputs.path("policy.ckpt"), *r.controller);
    }
    write_pendulum_report(outputs, cfg, r, evaluate_file.empty() ? policy_file : evaluate_file);
    outputs.publish();
    std::printf(
        "learner %s, basis %s (%d learned parameters): %ld env steps = %.1f s of data, train %.1f s, "
        "eval %.1f s\n",
        cfg.learner.c_str(), cfg.basis.c_str(), r.num_params, r.env_steps, r.data_seconds, r.wall_seconds,
        r.eval_seconds);
    std::printf("%-16s %8s %8s %10s %8s %11s %10s %8s\n", "controller", "R", "R_total", "violation", "excess",
                "stabilized", "converged", "mean_u2");
    const auto row = [](const char* n, const ControllerReport& c) {
      std::printf("%-16s %8.3f %8.3f %10.3f %8.4f %11.3f %10.3f %8.2f\n", n, c.R, c.R_total, c.violation_fraction,
                  c.mean_excess, c.stabilized_fraction, c.converged_fraction, c.mean_u2);
    };
    row("learned", r.learned);
    row("model only", r.model_only);
    row("oracle", r.oracle);
    row("true min-norm", r.true_min_norm);
    std::printf(
        "loss %.4f, oracle loss %.4f, loss_gap %.4f (%d test states); figure starts: max |q - q*| %.3f %.3f "
        "%.3f %.3f rad; paper's R: 0.044\n",
        r.loss, r.oracle_loss, r.loss_gap, cfg.test_states, r.figure_max_q_deviation[0], r.figure_max_q_deviation[1],
        r.figure_max_q_deviation[2], r.figure_max_q_deviation[3]);
    if (!evaluate_file.empty()) {
      const ControllerReport& m = file.metrics;
      const bool same = m.R == r.learned.R && m.R_total == r.learned.R_total &&
                        m.violation_fraction == r.learned.violation_fraction &&
                        m.stabilized_fraction == r.learned.stabilized_fraction &&
                        m.converged_fraction == r.learned.converged_fraction;
      std::printf("saved run: R %.6g, R_total %.6g, violation %.6g, stabilized %.6g, converged %.6g: %s\n", m.R,
                  m.R_total, m.violation_fraction, m.stabilized_fraction, m.converged_fraction,
                  same ? "reproduced exactly" : "DIFFERENT (other evaluation settings?)");
    }
    std::printf("wrote %s\n", out.c_str());
    return 0;
  });
}
