// The pendulum experiment's oracle report (pendulum_oracle, the oracle alone for a basis) and the figure's starts;
// the evaluation of a learned controller, and the oracle's solve, are in pendulum_evaluation.hpp.
#include "pendulum_evaluation.hpp"

namespace minnorm::experiments {

using namespace pendulum_detail;

std::array<Vector<4>, 4> pendulum_figure_starts() {
  return {State(0.6, -0.4, 0.0, 0.0), State(-0.5, 0.8, 0.0, 0.0), State(0.3, 0.3, -0.6, 0.2),
          State(-0.7, 0.2, 0.5, -0.5)};
}

PendulumOracleReport pendulum_oracle(const PendulumExperimentConfig& cfg) {
  const Setup s = make_setup(cfg);
  return with_policy(cfg, s, nullptr, [&](const auto& policy) {
    const auto t0 = Clock::now();
    const Batches batches = sample_batches(cfg, s.region);
    const PenaltySolution orc = solve_oracle(cfg, s, policy, batches);
    const double L = cfg.torque_limit;
    const auto oracle = [&](const State& x) { return clip_to(L, policy.act(x, orc.theta)); };
    const auto model = [&](const State& x) { return policy.base().act(x); };
    PendulumOracleReport r;
    r.oracle_loss = controller_data_loss(oracle, s.plant, s.clf, batches.test, cfg.lambda, cfg.threads);
    r.model_only_loss = controller_data_loss(model, s.plant, s.clf, batches.test, cfg.lambda, cfg.threads);
    r.oracle_loss_oracle_batch = orc.loss;
    r.oracle_kkt_violation = orc.kkt_violation, r.oracle_iterations = orc.newton_iterations;
    r.num_params = policy.num_params();
    r.oracle = open_loop_report(oracle, s.u_star, batches.eval);
    r.model_only = open_loop_report(model, s.u_star, batches.eval);
    r.true_min_norm = open_loop_report([&](const State& x) { return s.u_star.act(x); }, s.u_star, batches.eval);
    r.wall_seconds = io::seconds_since(t0);
    return r;
  });
}

}  // namespace minnorm::experiments
