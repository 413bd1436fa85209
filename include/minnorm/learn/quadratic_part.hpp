// The known part of the penalty loss of a policy linear in theta, u = o(x) + Phi(x) theta:
// Q(theta) = E_x ||o(x) + Phi(x) theta||^2 = theta' A theta + 2 c' theta + const, A = E[Phi' Phi],
// c = E[Phi' o]. It needs no plant data (only the policy's features), so learners use it exactly.
#pragma once

#include <algorithm>
#include <optional>
#include <vector>

#include "minnorm/core/concepts.hpp"
#include "minnorm/core/parallel.hpp"
#include "minnorm/core/require.hpp"
#include "minnorm/core/types.hpp"

namespace minnorm {

struct QuadraticPart {
  MatrixX A;      // E[Phi' Phi]
  VectorX c;      // E[Phi' o]
  double c0 = 0;  // E[o' o]
  // Of A + ridge I, when factorized. Optional because a default-constructed Eigen::LLT leaves its status
  // unset, and copying or moving it then reads an indeterminate value (UBSan flags it).
  std::optional<Eigen::LLT<MatrixX>> A_llt;

  double value(const VectorX& theta) const { return theta.dot(A * theta) + 2 * c.dot(theta) + c0; }
  VectorX gradient(const VectorX& theta) const { return 2 * (A * theta + c); }
  // argmin_theta Q(theta) (with the ridge).
  VectorX minimizer() const { return llt().solve(-c); }
  const Eigen::LLT<MatrixX>& llt() const {
    MINNORM_REQUIRE(A_llt.has_value(), "QuadraticPart: built without factorization");
    return *A_llt;
  }
};

// sum_i R_i' R_i for row blocks R_i = rows(i, chunk) (k x P each): in gram_chunks chunks (independent of
// the thread count, so results are too), each stacking 64 items into one matrix for a blocked update.
// rows also learns which chunk item i is in, so callers can accumulate their own per-chunk sums.
inline constexpr int gram_chunks = 8;
template <class Rows>
MatrixX gram_matrix(int n, int P, int threads, Rows&& rows) {
  constexpr int chunks = gram_chunks, stack = 64;
  std::vector<MatrixX> part(chunks, MatrixX::Zero(P, P));
  const int per = (n + chunks - 1) / chunks;
  parallel_for_blocks(chunks, threads, [&](int c) {
    MatrixX F;
    for (int i0 = c * per, end = std::min(n, (c + 1) * per); i0 < end; i0 += stack) {
      const int m = std::min(stack, end - i0);
      int k = -1;
      for (int j = 0; j < m; ++j) {
        const MatrixX R = rows(i0 + j, c);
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

template <class Pol, class State>
requires LinearInParameters<Pol, State> QuadraticPart quadratic_part(const Pol& policy,
                                                                     const std::vector<State>& states, double ridge,
                                                                     bool factorize = true, int threads = 1) {
  MINNORM_REQUIRE(!states.empty(), "quadratic_part: no states");
  const int P = policy.num_params(), n = static_cast<int>(states.size());
  QuadraticPart q;
  // c and c0 in the same pass as A (features computed once per state), per chunk, combined in order.
  std::vector<VectorX> c(gram_chunks, VectorX::Zero(P));
  std::vector<double> c0(gram_chunks, 0.0);
  q.A = gram_matrix(n, P, threads, [&](int i, int chunk) {
    MatrixX F = policy.features(states[i]);
    const auto o = policy.offset(states[i]);
    c[chunk].noalias() += F.transpose() * o;
    c0[chunk] += o.squaredNorm();
    return F;
  });
  q.c = VectorX::Zero(P);
  for (int k = 0; k < gram_chunks; ++k) q.c += c[k], q.c0 += c0[k];
  q.A /= n, q.c /= n, q.c0 /= n;
  if (!factorize) return q;
  MatrixX reg = q.A;
  reg.diagonal().array() += ridge * q.A.diagonal().mean();
  q.A_llt.emplace(reg);
  MINNORM_REQUIRE(q.A_llt->info() == Eigen::Success, "quadratic_part: E[Phi' Phi] + ridge is not positive definite");
  return q;
}

}  // namespace minnorm
