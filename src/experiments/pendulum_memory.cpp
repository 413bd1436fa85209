// The pendulum experiment's memory estimate (pendulum_memory_bytes): an upper bound from the settings alone, so
// an app can refuse a run up front (--max-memory-gb).
#include "minnorm/experiments/pendulum_experiment.hpp"

namespace minnorm {

double pendulum_memory_bytes(const PendulumExperimentConfig& cfg) {
  using Fit = LocalModelFit<PendulumRbfProblem>;
  const double P = (cfg.basis == "structured" ? 8.0 : 2.0) * cfg.centres;
  // The oracle solves as the fit learner does, on oracle_states states (one epoch of that many rollouts).
  double bytes = Fit::estimated_bytes(P, 1, 3.0 * cfg.oracle_states);
  if (cfg.learner == "fit") bytes += Fit::estimated_bytes(P, cfg.epochs, cfg.rollouts);
  if (cfg.learner == "pg") bytes += PolicyGradient<PendulumRbfProblem>::estimated_bytes(P, cfg.epochs);
  // The batches with their inputs and next states, a few copies of 4 doubles each; then the program itself.
  bytes += 8.0 * 4 * 6 * (cfg.test_states + cfg.eval_states + cfg.oracle_states + cfg.stabilize_states);
  return bytes + 1e8;
}

}  // namespace minnorm
