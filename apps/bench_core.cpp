// bench_core: speed of the core pieces on the double pendulum (medians of repeats): controller and policy
// evaluations, plant transitions, one closed-loop step, and train_pendulum's default run stage by stage (training,
// oracle, test losses, closed loop) on 1 and 2 threads (--threads changes the speed, never the numbers).
#include <cstdio>
#include <vector>

#include "minnorm/control/min_norm_controller.hpp"
#include "minnorm/core/statistics.hpp"
#include "minnorm/eval/controller_metrics.hpp"
#include "minnorm/io/bench.hpp"
#include "minnorm/io/cli.hpp"
#include "minnorm/policy/rbf_policy.hpp"
#include "minnorm/policy/residual_policy.hpp"
#include "minnorm/policy/structured_basis.hpp"
#include "minnorm/systems/double_pendulum.hpp"
#include "minnorm/systems/double_pendulum_clf.hpp"
#include "minnorm/systems/simulated_plant.hpp"
#include "minnorm_experiments/pendulum_experiment.hpp"

int main(int argc, char** argv) {
  using namespace minnorm;
  using namespace minnorm::experiments;
  return io::run_app("bench_core", [&] {
    int repeats = 3;
    bool skip_runs = false;
    io::Cli cli("bench_core", "Times the core pieces and train_pendulum's default run stage by stage; prints medians.");
    cli.add("repeats", repeats, "repeats per measurement", 1, 1000)
        .add_switch("no-runs", skip_runs, "time the pieces only, not the default runs");
    if (!cli.parse(argc, argv)) return 0;
    const QuadraticClf<4> clf = double_pendulum_clf();
    const EllipsoidSampler<4> region(clf.P(), clf.level());
    using Ctrl = MinNormController<DoublePendulum, QuadraticClf<4>>;
    const Ctrl u_m(DoublePendulum::half_model(), clf);
    using Structure = MinNormStructure<Ctrl>;
    const ResidualPolicy policy(u_m, RbfPolicy<4, 2, Structure>(RbfBasis<4>(region, 64, 1.5, 1), Structure{u_m}));
    const SimulatedPlant<DoublePendulum> plant(DoublePendulum::truth(), 0.001, 10);
    Rng rng(1);
    const auto xs = region.sample(rng, 1024);
    VectorX theta(policy.num_params());
    fill_normal(theta, rng, 0.01);
    size_t i = 0;
    const int calls = 100000;
    const double t_mn = io::median_seconds_per_call([&] { io::do_not_optimize(u_m.act(xs[i++ & 1023])); }, calls, 7);
    const double t_pol =
        io::median_seconds_per_call([&] { io::do_not_optimize(policy.act(xs[i++ & 1023], theta)); }, calls, 7);
    const Vector<2> u(0.5, -0.3);
    const double t_plant =
        io::median_seconds_per_call([&] { io::do_not_optimize(plant.transition(xs[i++ & 1023], u)); }, 20000, 7);
    const DoublePendulum truth = DoublePendulum::truth();
    const auto learned = [&](const Vector<4>& x) { return policy.act(x, theta); };
    const std::vector<Vector<4>> one(xs.begin(), xs.begin() + 1);
    const double t_cl =
        io::median_seconds_per_call(
            [&] { io::do_not_optimize(closed_loop_ratios(truth, learned, clf, one, {1.0}, 1e-4)[0][0]); }, 3, 7) /
        1e4;
    std::printf("min-norm controller u_m (closed form):           %8.3f us per call\n", 1e6 * t_mn);
    std::printf("structured residual policy (64 centres, 512 p.): %8.3f us per call\n", 1e6 * t_pol);
    std::printf("plant transition (dt 1 ms, 10 RK4 substeps):     %8.3f us\n", 1e6 * t_plant);
    std::printf("closed-loop step (policy + one RK4 step, 0.1 ms): %7.3f us\n", 1e6 * t_cl);
    if (skip_runs) return 0;
    // train_pendulum's default run, stage by stage (seconds), on 1 and 2 threads.
    for (int threads : {1, 2}) {
      std::vector<double> train, oracle, losses, closed, total;
      for (int r = 0; r < repeats; ++r) {
        PendulumExperimentConfig cfg;
        cfg.threads = threads, cfg.progress = false;
        const PendulumResult res = run_pendulum_experiment(cfg);
        train.push_back(res.wall_seconds), oracle.push_back(res.oracle_seconds);
        closed.push_back(res.closed_loop_seconds);
        losses.push_back(res.eval_seconds - res.oracle_seconds - res.closed_loop_seconds);
        total.push_back(res.wall_seconds + res.eval_seconds);
      }
      std::printf(
          "default run, %d thread%s (median of %d): training %.1f s, oracle %.1f s, closed loop %.1f s, "
          "the rest of the evaluation %.1f s; total %.1f s\n",
          threads, threads > 1 ? "s" : "", repeats, median(train), median(oracle), median(closed), median(losses),
          median(total));
    }
    return 0;
  });
}
