// The pendulum's learners by name (pendulum_learner_names, pendulum_learner_uses_basis), the paper's preset of the
// experiment's settings and the memory estimate of a run (pendulum_memory_bytes: an upper bound from the settings
// alone, so an app can refuse a run up front, --max-memory-gb); the dispatch by name is in pendulum_learners.hpp.
#include <string>
#include <vector>

#include "minnorm_experiments/pendulum_experiment.hpp"

namespace minnorm::experiments {

namespace {

template <template <class> class... Ls>
std::vector<std::string> names(LearnerList<Ls...>) {
  return {std::string(Ls<PendulumRbfProblem>::name)...};
}
// A learner whose answer does not depend on the basis says so (LearnerTraits, learn/learner.hpp).
template <template <class> class... Ls>
bool uses_basis_by_name(LearnerList<Ls...>, const std::string& name) {
  bool uses = true;
  ((name == Ls<PendulumRbfProblem>::name ? (uses = LearnerTraits<Ls<PendulumRbfProblem>>::uses_basis) : false), ...);
  return uses;
}

}  // namespace

std::vector<std::string> pendulum_learner_names() { return names(PendulumLearners{}); }

bool pendulum_learner_uses_basis(const std::string& learner) { return uses_basis_by_name(PendulumLearners{}, learner); }

PendulumExperimentConfig pendulum_paper_preset() {
  PendulumExperimentConfig c;
  c.learner = "pg", c.basis = "rbf", c.centres = 500, c.dt = 0.05, c.lambda = 10, c.epochs = 200;
  c.oracle_states = 10000;
  c.theta_ridge = 0;  // the paper's problem as it was: no regularization
  return c;
}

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

}  // namespace minnorm::experiments
