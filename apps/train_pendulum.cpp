// train_pendulum: learn the min-norm stabilizing controller of the true double pendulum from one-step
// transitions, starting from the half-size model's controller (Westenbroek et al. IV-A).
#include <cstdio>

#include "minnorm/experiments/pendulum_report.hpp"
#include "minnorm/io/cli.hpp"

int main(int argc, char** argv) {
  return minnorm::io::run_app("train_pendulum", [&] {
    minnorm::PendulumExperimentConfig cfg;
    std::string out = "out/pendulum";
    bool quiet = false;
    minnorm::io::Cli cli("train_pendulum",
                         "Learn u = u_m + delta_u(x, theta) for the true double pendulum from transitions (u_m: the\n"
                         "half-size model's min-norm controller); compare with the true min-norm controller u*.");
    cli.add("learner", cfg.learner, "learner: fit (local models + exact solve), pg (the paper's), ars, sac",
            {"fit", "pg", "ars", "sac"})
        .add("basis", cfg.basis, "basis of delta_u", {"rbf", "structured"})
        .add("dt", cfg.dt, "control period of the data (s)", 1e-4, 1.0)
        .add("epochs", cfg.epochs, "training epochs", 1, 1000000)
        .add("rollouts", cfg.rollouts, "one-step rollouts per epoch (even for pg)", 2, 1000000)
        .add("rbf", cfg.rbf, "RBF centres (structured: rbf/4 centres, same parameter count)", 1, 100000)
        .add("width", cfg.width, "RBF width in centre spacings", 1e-3, 100.0)
        .add("lambda", cfg.lambda, "penalty weight lambda", 1e-9, 1e9)
        .add("noise", cfg.noise, "probing noise std s (N m)", 1e-9, 1e3)
        .add("step", cfg.pg_step, "policy-gradient step eta_0 (pg)", 1e-9, 1.0)
        .add("probe", cfg.fit_probe, "probing step length for the local models (fit, N m)", 1e-6, 100.0)
        .add("torque-limit", cfg.torque_limit, "actuator limit |u_j| (N m; default: none)", 1e-6, 1e9)
        .add("sac-scale", cfg.sac_scale, "SAC residual range (N m)", 1e-6, 1e4)
        .add("threads", cfg.threads, "worker threads (the numbers do not depend on it)", 1, 256)
        .add("seed", cfg.seed, "random seed (training data and RBF centres)")
        .add("oracle-states", cfg.oracle_states, "states in the oracle's fixed batch", 10, 1000000)
        .add("test-states", cfg.test_states, "states on which losses and loss_gap are measured", 10, 10000000)
        .add("stabilize-states", cfg.stabilize_states, "closed-loop starts for stabilized_fraction", 1, 100000)
        .add("out", out, "output directory")
        .add_switch("quiet", quiet, "no progress output");
    if (!cli.parse(argc, argv)) return 0;
    MINNORM_REQUIRE(cfg.learner != "pg" || cfg.rollouts % 2 == 0,
                    "--rollouts must be even for pg (antithetic pairs), got ", cfg.rollouts);
    cfg.progress = !quiet;
    const auto dir = minnorm::io::prepare_out_dir(out);
    const minnorm::PendulumResult r = minnorm::run_pendulum_experiment(cfg);
    minnorm::write_pendulum_report(dir, cfg, r);
    std::printf("learner %s, basis %s: %ld env steps = %.0f s of data, %.1f s wall (eval %.1f s)\n", cfg.learner.c_str(),
                cfg.basis.c_str(), r.env_steps, r.data_seconds, r.wall_seconds, r.eval_seconds);
    std::printf("%-16s %8s %8s %10s %10s\n", "controller", "R", "R_total", "violation", "stabilized");
    const auto row = [](const char* n, const minnorm::ControllerReport& c) {
      std::printf("%-16s %8.3f %8.3f %10.3f %10.2f\n", n, c.R, c.R_total, c.violation_fraction, c.stabilized_fraction);
    };
    row("learned", r.learned);
    row("model only", r.model_only);
    row("oracle", r.oracle);
    row("true min-norm", r.true_min_norm);
    std::printf("loss %.4f, oracle loss %.4f, loss_gap %.4f (%d test states; on the oracle's own batch: %.4f); "
                "paper's R: 0.044\nwrote %s\n", r.loss, r.oracle_loss, r.loss_gap, cfg.test_states, r.loss_gap_oracle_batch,
                out.c_str());
    return 0;
  });
}
