// bench_core: speed of the core pieces on the double pendulum (medians of repeats): min-norm
// controller evaluation, RBF policy evaluation, plant transitions, default training runs and an oracle
// solve on 1 and 2 threads (--threads speeds them up without changing their numbers).
#include <cstdio>

#include "minnorm/control/min_norm_controller.hpp"
#include "minnorm/experiments/pendulum_experiment.hpp"
#include "minnorm/learn/oracle.hpp"
#include "minnorm/policy/rbf_policy.hpp"
#include "minnorm/policy/residual_policy.hpp"
#include "minnorm/systems/double_pendulum.hpp"
#include "minnorm/systems/double_pendulum_clf.hpp"
#include "minnorm/systems/simulated_plant.hpp"
#include "minnorm/io/bench.hpp"
#include "minnorm/io/cli.hpp"

int main(int argc, char** argv) {
  using namespace minnorm;
  return io::run_app("bench_core", [&] {
    int repeats = 7;
    io::Cli cli("bench_core", "Times the core pieces; prints medians of repeats.");
    cli.add("repeats", repeats, "repeats per measurement", 1, 1000);
    if (!cli.parse(argc, argv)) return 0;
    const QuadraticClf<4> clf = double_pendulum_clf();
    const EllipsoidSampler<4> region(clf.P(), clf.level());
    const MinNormController u_m(DoublePendulum::half_model(), clf);
    const ResidualPolicy policy(u_m, RbfPolicy<4, 2>(RbfBasis<4>(region, 500, 1.5, 1)));
    const SimulatedPlant<DoublePendulum> plant(DoublePendulum::truth(), 0.05, 10);
    Rng rng(1);
    const auto xs = region.sample(rng, 1024);
    VectorX theta(policy.num_params());
    fill_normal(theta, rng, 0.1);
    size_t i = 0;
    const double t_mn = io::median_seconds_per_call([&] { io::do_not_optimize(u_m.act(xs[i++ & 1023])); }, 100000, repeats);
    const Vector<2> lo = Vector<2>::Constant(-5), hi = Vector<2>::Constant(5);
    const MinNormController u_b(DoublePendulum::half_model(), clf, lo, hi);
    const double t_mnb = io::median_seconds_per_call([&] { io::do_not_optimize(u_b.act(xs[i++ & 1023])); }, 100000, repeats);
    const double t_rbf = io::median_seconds_per_call([&] { io::do_not_optimize(policy.act(xs[i++ & 1023], theta)); }, 20000, repeats);
    const Vector<2> u(0.5, -0.3);
    const double t_plant = io::median_seconds_per_call([&] { io::do_not_optimize(plant.transition(xs[i++ & 1023], u)); }, 20000, repeats);
    // Default training runs and an oracle solve on 1 and 2 threads (same numbers, see the tests).
    const int rt = std::min(repeats, 3);
    double t_train[2][2];
    const char* learners[2] = {"fit", "pg"};
    for (int l = 0; l < 2; ++l)
      for (int t = 0; t < 2; ++t) {
        PendulumExperimentConfig cfg;
        cfg.learner = learners[l], cfg.threads = t + 1;
        cfg.progress = false, cfg.evaluate = false;
        t_train[l][t] = io::median_seconds_per_call([&] { io::do_not_optimize(run_pendulum_experiment(cfg).env_steps); }, 1, rt);
      }
    Rng orng(3);
    const auto oracle_states = region.sample(orng, 2000);
    double t_oracle[2];
    for (int t = 0; t < 2; ++t) {
      OracleConfig oc;
      oc.threads = t + 1;
      t_oracle[t] = io::median_seconds_per_call([&] { io::do_not_optimize(oracle_minimize(policy, plant, clf, oracle_states, 10.0, oc).loss); }, 1, rt);
    }
    std::printf("min-norm controller (closed form):      %8.3f us per call\n", 1e6 * t_mn);
    std::printf("min-norm controller (torque-bounded):   %8.3f us per call\n", 1e6 * t_mnb);
    std::printf("RBF residual policy (500 centres):      %8.3f us per call\n", 1e6 * t_rbf);
    std::printf("plant transition (dt 0.05, 10 RK4):     %8.3f us = %.0f transitions/s\n", 1e6 * t_plant, 1 / t_plant);
    for (int l = 0; l < 2; ++l)
      std::printf("default training run (%s, 500 s data): %8.3f s on 1 thread, %.3f s on 2 (x%.2f), median of %d\n",
                  learners[l], t_train[l][0], t_train[l][1], t_train[l][0] / t_train[l][1], rt);
    std::printf("oracle solve (2000 states, 1000 params): %7.3f s on 1 thread, %.3f s on 2 (x%.2f), median of %d\n",
                t_oracle[0], t_oracle[1], t_oracle[0] / t_oracle[1], rt);
    return 0;
  });
}
