// The known part of the penalty loss of a policy linear in theta, u = o(x) + Phi(x) theta:
// Q(theta) = E_x ||o(x) + Phi(x) theta||^2 = theta' A theta + 2 c' theta + const, A = E[Phi' Phi],
// c = E[Phi' o]. It needs no plant data (only the policy's features), so learners use it exactly.
#pragma once

#include <vector>

#include "minnorm/core/require.hpp"
#include "minnorm/core/types.hpp"

namespace minnorm {

struct QuadraticPart {
  MatrixX A;   // E[Phi' Phi]
  VectorX c;   // E[Phi' o]
  double c0 = 0;  // E[o' o]
  Eigen::LLT<MatrixX> A_llt;  // of A + ridge I

  double value(const VectorX& theta) const { return theta.dot(A * theta) + 2 * c.dot(theta) + c0; }
  VectorX gradient(const VectorX& theta) const { return 2 * (A * theta + c); }
  // argmin_theta Q(theta) (with the ridge).
  VectorX minimizer() const { return A_llt.solve(-c); }
};

template <class Policy, class State>
QuadraticPart quadratic_part(const Policy& policy, const std::vector<State>& states, double ridge, bool factorize = true) {
  MINNORM_REQUIRE(!states.empty(), "quadratic_part: no states");
  const int P = policy.num_params();
  QuadraticPart q;
  q.A = MatrixX::Zero(P, P);
  q.c = VectorX::Zero(P);
  for (const auto& x : states) {
    const MatrixX F = policy.features(x);
    const auto o = policy.offset(x);
    q.A.selfadjointView<Eigen::Lower>().rankUpdate(F.transpose());
    q.c.noalias() += F.transpose() * o;
    q.c0 += o.squaredNorm();
  }
  const double n = static_cast<double>(states.size());
  q.A = q.A.selfadjointView<Eigen::Lower>();
  q.A /= n, q.c /= n, q.c0 /= n;
  if (!factorize) return q;
  MatrixX reg = q.A;
  reg.diagonal().array() += ridge * q.A.diagonal().mean();
  q.A_llt.compute(reg);
  MINNORM_REQUIRE(q.A_llt.info() == Eigen::Success, "quadratic_part: E[Phi' Phi] + ridge is not positive definite");
  return q;
}

}  // namespace minnorm
