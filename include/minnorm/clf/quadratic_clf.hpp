// Quadratic control Lyapunov function V(x) = x' P x with required decay sigma(x) = x' S x
// (the double pendulum's CLF: P = [[1.5 I, 0.5 I], [0.5 I, 0.5 I]], S = I; Westenbroek et al. IV-A),
// and the sublevel set W^c = {V <= c} on which the controller is learned.
#pragma once

#include <Eigen/Cholesky>

#include "minnorm/core/concepts.hpp"
#include "minnorm/core/require.hpp"
#include "minnorm/core/types.hpp"

namespace minnorm {

template <int N>
class QuadraticClf {
 public:
  QuadraticClf(const Matrix<N, N>& P, const Matrix<N, N>& S, double c) : P_(P), S_(S), c_(c) {
    MINNORM_REQUIRE(P.isApprox(P.transpose(), 1e-12), "QuadraticClf: P is not symmetric:\n", P);
    MINNORM_REQUIRE(c > 0, "QuadraticClf: level c is ", c, ", expected > 0");
    // Cholesky rather than an eigen decomposition: same verdict, and far cheaper to compile in every unit.
    const bool positive_definite = Eigen::LLT<Matrix<N, N>>(P).info() == Eigen::Success;
    MINNORM_REQUIRE(positive_definite, "QuadraticClf: P is not positive definite:\n", P);
  }

  double value(const Vector<N>& x) const { return x.dot(P_ * x); }
  Matrix<1, N> gradient(const Vector<N>& x) const { return 2.0 * (P_ * x).transpose(); }
  double sigma(const Vector<N>& x) const { return x.dot(S_ * x); }
  double level() const { return c_; }
  bool inside(const Vector<N>& x) const { return value(x) <= c_; }
  const Matrix<N, N>& P() const { return P_; }
  const Matrix<N, N>& S() const { return S_; }

 private:
  Matrix<N, N> P_, S_;
  double c_;
};
static_assert(QuadraticClfLike<QuadraticClf<4>, 4>);

}  // namespace minnorm
