// The pendulum experiment under a torque limit: no learned action exceeds it (terms, fit, pg and SAC, over the
// evaluation and test states), while without the limit the same runs do exceed it (so the limit binds);
// u* and u_m are the bounded min-norm controllers; the same seed gives the same numbers, and so do
// 1 and 2 threads; the learners are listed by name and unknown ones refused; a saved controller re-evaluates to
// the same numbers.
#include <cmath>

#include "check.hpp"
#include "minnorm_experiments/pendulum_experiment.hpp"

using namespace minnorm;
using namespace minnorm::experiments;

static PendulumExperimentConfig small(const std::string& learner, double limit) {
  PendulumExperimentConfig c;
  c.learner = learner;
  c.basis = "rbf", c.centres = 30, c.dt = 0.05, c.lambda = 10, c.epochs = 12, c.rollouts = 50;
  c.eval_states = 200, c.stabilize_states = 2, c.oracle_states = 200, c.test_states = 500;
  c.stabilize_T = 0.5, c.eval_control_dt = 1e-3;
  c.torque_limit = limit;
  c.progress = false;
  return c;
}

int main() {
  const double limit = 1.5;
  for (const std::string learner : {"terms", "fit", "pg", "sac"}) {
    const PendulumResult free = run_pendulum_experiment(small(learner, INFINITY));
    CHECK_MSG(free.max_abs_learned_input > limit, learner << ": unlimited max |u| " << free.max_abs_learned_input);
    const PendulumResult r = run_pendulum_experiment(small(learner, limit));
    CHECK_MSG(r.max_abs_learned_input <= limit, learner << ": max |u| " << r.max_abs_learned_input);
    for (const auto& u : r.u_hat) CHECK(u.cwiseAbs().maxCoeff() <= limit);
    // The reference and the model controller are the bounded min-norm ones.
    for (const auto& u : r.u_star) CHECK(u.cwiseAbs().maxCoeff() <= limit + 1e-12);
    for (const auto& u : r.u_model) CHECK(u.cwiseAbs().maxCoeff() <= limit + 1e-12);
    std::printf("%s: max |u| %.3f unlimited, %.3f with limit %.1f; R_total %.3f / %.3f\n", learner.c_str(),
                free.max_abs_learned_input, r.max_abs_learned_input, limit, free.learned.R_total, r.learned.R_total);
    const PendulumResult again = run_pendulum_experiment(small(learner, limit));
    CHECK(again.loss == r.loss && again.learned.R_total == r.learned.R_total);
  }
  // --threads changes the speed, never the numbers: fit, pg and ars, training and evaluation.
  for (const std::string learner : {"fit", "pg", "ars"}) {
    PendulumExperimentConfig c = small(learner, INFINITY);
    const PendulumResult one = run_pendulum_experiment(c);
    c.threads = 2;
    const PendulumResult two = run_pendulum_experiment(c);
    CHECK_MSG(one.theta == two.theta, learner << ": theta differs between 1 and 2 threads");
    CHECK_MSG(one.loss == two.loss && one.oracle_loss == two.oracle_loss && one.model_only_loss == two.model_only_loss,
              learner << ": losses " << one.loss << " vs " << two.loss);
    CHECK(one.learned.R_total == two.learned.R_total &&
          one.learned.stabilized_fraction == two.learned.stabilized_fraction);
    CHECK(one.oracle.stabilized_fraction == two.oracle.stabilized_fraction);
    CHECK_MSG(one.curve.size() == two.curve.size() && one.curve.back().loss == two.curve.back().loss,
              learner << ": learning curve differs between 1 and 2 threads");
  }
  CHECK_THROWS(run_pendulum_experiment(small("fit", -1.0)));
  CHECK_THROWS(run_pendulum_experiment(small("sgd", INFINITY)));
  CHECK((pendulum_learner_names() == std::vector<std::string>{"terms", "fit", "pg", "ars", "sac"}));
  CHECK(pendulum_learner_uses_basis("fit") && !pendulum_learner_uses_basis("sac"));
  CHECK(!pendulum_learner_uses_basis("terms"));
  {
    // The default learner (terms) at the defaults' shape on a small budget: its controller is saved as learned CLF
    // terms, and the saved file's re-evaluation gives the same numbers.
    PendulumExperimentConfig c;
    CHECK(c.learner == "terms");
    c.centres = 8, c.epochs = 60, c.eval_states = 200, c.stabilize_states = 4, c.oracle_states = 300;
    c.test_states = 500, c.stabilize_T = 0.5, c.converge_T = 1.0, c.progress = false;
    std::get<ClfTermsFitConfig>(c.learners).centres = 16;
    const PendulumResult r = run_pendulum_experiment(c);
    CHECK(r.env_steps == 3000 && r.controller && r.num_params == 16 * 18);
    CHECK(r.controller && r.controller->controller == "clf_terms" && r.controller->terms.theta.size() == 16 * 18);
    CHECK(r.learned.mean_u2 > 0 && r.true_min_norm.mean_excess < 1e-12 && r.model_only.mean_excess > 0.1);
    if (r.controller) {
      const PendulumResult again = evaluate_pendulum_controller(*r.controller, c);
      CHECK(again.learned.R == r.learned.R && again.learned.R_total == r.learned.R_total);
      CHECK(again.learned.stabilized_fraction == r.learned.stabilized_fraction && again.loss == r.loss);
      CHECK(again.learned.mean_u2 == r.learned.mean_u2 && again.learned.mean_excess == r.learned.mean_excess);
    }
  }
  {
    // The defaults' shape (structured basis, dt 1 ms) on a small budget; the saved controller's re-evaluation
    // gives the same numbers.
    PendulumExperimentConfig c;
    c.learner = "fit";
    c.centres = 8, c.epochs = 60, c.eval_states = 200, c.stabilize_states = 4, c.oracle_states = 300;
    c.test_states = 500, c.stabilize_T = 0.5, c.converge_T = 1.0, c.progress = false;
    const PendulumResult r = run_pendulum_experiment(c);
    CHECK(r.num_params == 64 && r.env_steps == 3000 && r.controller);
    CHECK(r.controller && r.controller->theta == r.theta && r.controller->metrics.R == r.learned.R);
    if (r.controller) {
      const PendulumResult again = evaluate_pendulum_controller(*r.controller, c);
      CHECK(again.learned.R == r.learned.R && again.learned.R_total == r.learned.R_total);
      CHECK(again.learned.violation_fraction == r.learned.violation_fraction);
      CHECK(again.learned.stabilized_fraction == r.learned.stabilized_fraction);
      CHECK(again.learned.converged_fraction == r.learned.converged_fraction && again.loss == r.loss);
    }
    for (double d : r.figure_max_q_deviation) CHECK(d >= 0);
    CHECK(r.trajectories.size() == 12u);
  }
  return minnorm_test::report();
}
