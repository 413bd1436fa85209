// The oracle (evaluation only: it queries the true plant freely): the exact minimizer, over a policy's linear
// parameters, of the mean data loss  (1/n) sum_i ||u_i||^2 + lambda max(0, Delta~_i(u_i))  on a fixed batch of
// states, u_i = o(x_i) + Phi(x_i) theta, with transitions from the true plant. It is the best any learner of the
// same basis and loss can do on that batch; learn/penalty_solver.hpp solves it (the fit learner runs the same
// solver on transitions it fitted from data). ridge adds ridge * mean diag E[Phi' Phi] * ||theta||^2, the fit
// learner's regularization, so the two minimize the same objective.
#pragma once

#include "minnorm/learn/penalty_solver.hpp"

namespace minnorm {

template <class Policy, TransitionPlant Plant, class C>
requires LinearInParameters<Policy, typename Plant::State> && QuadraticClfLike<C, Plant::State::RowsAtCompileTime>
    PenaltySolution oracle_minimize(const Policy& policy, const Plant& plant, const C& clf,
                                    const std::vector<typename Plant::State>& states, double lambda,
                                    const PenaltySolverConfig& cfg = {}, double ridge = 0) {
  MINNORM_REQUIRE(lambda > 0, "oracle_minimize: lambda is ", lambda, ", expected > 0");
  MINNORM_REQUIRE(ridge >= 0, "oracle_minimize: ridge is ", ridge, ", expected >= 0");
  QuadraticPart q = quadratic_part(policy, states, 0.0, false, cfg.threads);
  if (ridge > 0) q.A.diagonal().array() += ridge * q.A.diagonal().mean();
  const auto next = [&](int i, const typename Plant::Input& u) { return plant.transition(states[i], u); };
  return minimize_penalty_loss(policy, q, states, next, clf, plant.dt(), lambda, cfg);
}

}  // namespace minnorm
