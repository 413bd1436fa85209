// compare_learners: policy gradient, ARS and SAC (and the fit learner) on the double pendulum with the same
// data budget, several training seeds and both bases; learning curves of R_total and of
// the loss gap to the oracle (median and spread over the seeds) in compare_learners.csv / .svg.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <thread>

#include "minnorm/io/cli.hpp"
#include "minnorm/io/memory_budget.hpp"
#include "minnorm_experiments/learner_comparison_report.hpp"

int main(int argc, char** argv) {
  using namespace minnorm;
  using namespace minnorm::experiments;
  return io::run_app("compare_learners", [&] {
    LearnerComparisonConfig cfg;
    cfg.run.test_states = 20000;
    cfg.threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    std::string out = "out/compare_learners";
    std::vector<std::string> learners = pendulum_learner_names(), bases = {"rbf", "structured"};
    double data_seconds = 60;
    bool quiet = false;
    double max_memory_gb = io::default_max_memory_gb;
    std::string curve = "doubling";
    cfg.run.curve_closed_loop_starts = 20;
    using R = PendulumRanges;
    io::Cli cli("compare_learners",
                "The CLF-terms learner, the fit learner, policy gradient, ARS and SAC on the double pendulum with the\n"
                "same data budget\n"
                "(one-step transitions), --seeds training seeds and both bases (sharing the RBF centres of\n"
                "train_pendulum --seed 1, so one oracle per basis). Learning curves of R_total against u* and of\n"
                "the loss gap to the oracle, loss / oracle_loss - 1 on the same --test-states states; median and\n"
                "min-max over the seeds; at each point also mean ||u||^2 and, from --closed-loop-starts starts, the\n"
                "stabilized and converged shares. SAC and terms do not use the basis: their runs are shared.\n"
                "Defaults: train_pendulum's problem (dt 1 ms, lambda 1e4), 3 seeds, 60 s of data per run, curve\n"
                "points at 1/8, 1/4, 1/2 and all of the data, 20,000 test states.");
    cli.add_list("learners", learners, "comma-separated, each at most once", pendulum_learner_names())
        .add_list("bases", bases, "comma-separated, each at most once", {"rbf", "structured"})
        .add("seeds", cfg.seeds, "training seeds 1..N per learner and basis", 1, 1000)
        .add("data-seconds", data_seconds, "data budget per run (s): epochs = this / (rollouts x dt)", 0.0, 1e6)
        .add("rollouts", cfg.run.rollouts, "one-step rollouts per epoch (even, for pg)", R::rollouts.lo, R::rollouts.hi)
        .add("centres", cfg.run.centres, "RBF centres (parameters: 2 per centre for rbf, 8 for structured)",
             R::centres.lo, R::centres.hi)
        .add("dt", cfg.run.dt, "control period of the data (s)", R::dt.lo, R::dt.hi)
        .add("lambda", cfg.run.lambda, "penalty weight lambda", R::lambda.lo, R::lambda.hi)
        .add("curve", curve,
             "learning-curve points: doubling (1/8, 1/4, 1/2, all) or even (--curve-points; fit and "
             "terms: doubling)",
             {"doubling", "even"})
        .add("curve-points", cfg.run.curve_points, "learning-curve evaluations per run with --curve even", 1, 10000)
        .add("closed-loop-starts", cfg.run.curve_closed_loop_starts, "closed-loop starts at each curve point (0: none)",
             0, 100000)
        .add("test-states", cfg.run.test_states, "states on which curve losses and the oracle's loss are measured", 10,
             10000000)
        .add("oracle-states", cfg.run.oracle_states, "states in the oracle's fixed batch", 10, 1000000)
        .add("eval-states", cfg.run.eval_states, "states on which R and R_total are measured", R::eval_states.lo,
             R::eval_states.hi)
        .add("threads", cfg.threads, "runs in parallel (the numbers do not depend on it)", 1, 256)
        .add("max-memory-gb", max_memory_gb,
             "refuse when one run's estimated memory exceeds this many GB (--threads runs go in parallel)", 0.01, 1e6)
        .add("out", out, "output directory")
        .add_switch("quiet", quiet, "no progress output");
    if (!cli.parse(argc, argv)) return 0;
    cfg.learners = learners;
    cfg.bases = bases;
    cfg.run.curve_by_doubling = curve == "doubling";
    if (cfg.run.rollouts % 2 != 0)
      throw io::UsageError("--rollouts must be even (pg's antithetic pairs), got " + std::to_string(cfg.run.rollouts));
    // In double first: the quotient can exceed any int (858993 s at 2 rollouts of 0.1 ms is 4.3e9 epochs).
    const double epochs = std::round(data_seconds / (cfg.run.rollouts * cfg.run.dt));
    if (epochs < 1) throw io::UsageError("--data-seconds: less than one epoch of data");
    if (epochs > R::epochs.hi) {
      std::ostringstream os;
      os << "--data-seconds: " << data_seconds << " s at --rollouts " << cfg.run.rollouts << " and --dt " << cfg.run.dt
         << " is " << epochs << " epochs, more than " << R::epochs.hi << " (train_pendulum --epochs' limit)";
      throw io::UsageError(os.str());
    }
    cfg.run.epochs = static_cast<int>(epochs);
    cfg.progress = !quiet;
    io::require_memory(learner_comparison_run_memory_bytes(cfg), max_memory_gb,
                       "one run at --centres " + std::to_string(cfg.run.centres) + " and " +
                           std::to_string(cfg.run.epochs) + " epochs");
    io::OutputSet outputs(io::prepare_out_dir(out));
    const LearnerComparison c = compare_learners(cfg);
    write_comparison_report(outputs, cfg, c);
    outputs.publish();
    std::printf("%zu runs of %.0f s of data (%d epochs x %d rollouts), %d seeds: %.0f s wall, %.0f s CPU, %d threads\n",
                c.runs.size(), cfg.run.epochs * cfg.run.rollouts * cfg.run.dt, cfg.run.epochs, cfg.run.rollouts,
                cfg.seeds, c.wall_seconds, c.cpu_seconds, cfg.threads);
    for (const auto& o : c.oracles)
      std::printf("oracle, %s basis: loss %.4f, R_total %.3f (u_m: loss %.4f, R_total %.3f)\n", o.basis.c_str(),
                  o.report.oracle_loss, o.report.oracle.R_total, o.report.model_only_loss, o.report.model_only.R_total);
    std::printf("%-6s %-11s %24s %24s %8s\n", "", "", "R_total med [min, max]", "loss_gap med [min, max]", "train s");
    for (const auto& b : c.bands)
      std::printf("%-6s %-11s %7.3f [%6.3f, %6.3f] %7.3f [%6.3f, %6.3f] %8.1f\n", b.learner.c_str(), b.basis.c_str(),
                  b.R_total.median.back(), b.R_total.min.back(), b.R_total.max.back(), b.loss_gap.median.back(),
                  b.loss_gap.min.back(), b.loss_gap.max.back(), b.median_train_seconds);
    std::printf("\n%-6s %-11s %8s %8s %8s %8s %10s %10s  (medians over seeds)\n", "", "", "data s", "R", "R_total",
                "mean_u2", "stabilized", "converged");
    for (const auto& b : c.bands)
      for (size_t i = 0; i < b.data_seconds.size(); ++i)
        std::printf("%-6s %-11s %8.1f %8.3f %8.3f %8.2f %10.2f %10.2f\n", b.learner.c_str(), b.basis.c_str(),
                    b.data_seconds[i], b.R.median[i], b.R_total.median[i], b.mean_u2.median[i], b.stabilized.median[i],
                    b.converged.median[i]);
    std::printf("paper (pg): R = %.3f at %.0f s of data\nwrote %s\n", kPaperR, kPaperDataSeconds, out.c_str());
    return 0;
  });
}
