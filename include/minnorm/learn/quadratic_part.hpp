// The known part of the penalty loss of a policy linear in theta, u = o(x) + Phi(x) theta:
// Q(theta) = E_x ||o(x) + Phi(x) theta||^2 = theta' A theta + 2 c' theta + const, A = E[Phi' Phi],
// c = E[Phi' o]. It needs no plant data (only the policy's features), so learners use it exactly.
#pragma once

#include <algorithm>
#include <vector>

#include "minnorm/core/parallel.hpp"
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

// sum_i R_i' R_i for row blocks R_i = rows(i) (k x P each): in a fixed number of chunks (independent of
// the thread count, so results are too), each stacking 64 items into one matrix for a blocked update.
template <class Rows>
MatrixX gram_matrix(int n, int P, int threads, Rows&& rows) {
  constexpr int chunks = 8, stack = 64;
  std::vector<MatrixX> part(chunks, MatrixX::Zero(P, P));
  const int per = (n + chunks - 1) / chunks;
  parallel_for_blocks(chunks, threads, [&](int c) {
    MatrixX F;
    for (int i0 = c * per, end = std::min(n, (c + 1) * per); i0 < end; i0 += stack) {
      const int m = std::min(stack, end - i0);
      int k = -1;
      for (int j = 0; j < m; ++j) {
        const MatrixX R = rows(i0 + j);
        if (k < 0) k = static_cast<int>(R.rows()), F.resize(m * k, P);
        F.middleRows(j * k, k) = R;
      }
      part[c].selfadjointView<Eigen::Lower>().rankUpdate(F.transpose());
    }
  });
  MatrixX A = MatrixX::Zero(P, P);
  for (const auto& a : part) A += a;
  return A.selfadjointView<Eigen::Lower>();
}

template <class Policy, class State>
QuadraticPart quadratic_part(const Policy& policy, const std::vector<State>& states, double ridge, bool factorize = true,
                             int threads = 1) {
  MINNORM_REQUIRE(!states.empty(), "quadratic_part: no states");
  const int P = policy.num_params(), n = static_cast<int>(states.size());
  QuadraticPart q;
  q.A = gram_matrix(n, P, threads, [&](int i) { return MatrixX(policy.features(states[i])); });
  q.c = VectorX::Zero(P);
  for (const auto& x : states) {
    const auto o = policy.offset(x);
    q.c.noalias() += policy.features(x).transpose() * o;
    q.c0 += o.squaredNorm();
  }
  q.A /= n, q.c /= n, q.c0 /= n;
  if (!factorize) return q;
  MatrixX reg = q.A;
  reg.diagonal().array() += ridge * q.A.diagonal().mean();
  q.A_llt.compute(reg);
  MINNORM_REQUIRE(q.A_llt.info() == Eigen::Success, "quadratic_part: E[Phi' Phi] + ridge is not positive definite");
  return q;
}

}  // namespace minnorm
