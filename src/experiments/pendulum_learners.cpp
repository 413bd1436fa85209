// The pendulum's learners by name (pendulum_learner_names, pendulum_learner_uses_basis) and the paper's preset of
// the experiment's settings; the dispatch by name and each learner's settings are in pendulum_learners.hpp.
#include <string>
#include <vector>

#include "minnorm/experiments/pendulum_experiment.hpp"

namespace minnorm {

namespace {

template <template <class> class... Ls>
std::vector<std::string> names(LearnerList<Ls...>) {
  return {std::string(Ls<PendulumRbfProblem>::name)...};
}
// A learner whose answer does not depend on the basis says so (LearnerTraits, learn/learner.hpp).
template <template <class> class... Ls>
bool uses_basis_by_name(LearnerList<Ls...>, const std::string& name) {
  bool uses = true;
  ((name == Ls<PendulumRbfProblem>::name ? (uses = LearnerTraits<Ls<PendulumRbfProblem>>::uses_basis) : false),
   ...);
  return uses;
}

}  // namespace

std::vector<std::string> pendulum_learner_names() { return names(PendulumLearners{}); }

bool pendulum_learner_uses_basis(const std::string& learner) {
  return uses_basis_by_name(PendulumLearners{}, learner);
}

PendulumExperimentConfig pendulum_paper_preset() {
  PendulumExperimentConfig c;
  c.learner = "pg", c.basis = "rbf", c.centres = 500, c.dt = 0.05, c.lambda = 10, c.epochs = 200;
  c.oracle_states = 10000;
  c.theta_ridge = 0;  // the paper's problem as it was: no regularization
  return c;
}

}  // namespace minnorm
