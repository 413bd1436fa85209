// Continuous-time Lyapunov and algebraic Riccati equations in Eigen, for CLFs of linear(ized) systems:
// Lyapunov A^T P + P A = -Q (Kronecker form, exact for the small n we use);
// CARE A^T P + P A - P B R^-1 B^T P + Q = 0 by the stable invariant subspace of the Hamiltonian
// (Laub 1979), refined by Newton-Kleinman steps (Kleinman 1968), each a Lyapunov solve.
#pragma once

#include <Eigen/Dense>
#include <Eigen/Eigenvalues>
#include <complex>
#include <type_traits>

#include "minnorm/core/require.hpp"
#include "minnorm/core/types.hpp"

namespace minnorm {

// Each solver is a template on the matrix type (default MatrixX; arguments convert to it, nothing is deduced)
// only so that a unit that includes this header without calling a solver does not instantiate EigenSolver
// and FullPivLU: with them inline, every RABBIT unit paid several CPU seconds of compile time for nothing.
template <class Mat>
using SameMatrix = std::type_identity_t<Mat>;

// Solves A^T P + P A = -Q for symmetric P; A must be Hurwitz for P > 0 (not required for a solution).
template <class Mat = MatrixX>
Mat solve_lyapunov(const SameMatrix<Mat>& A, const SameMatrix<Mat>& Q) {
  const Eigen::Index n = A.rows();
  MINNORM_REQUIRE(A.cols() == n && Q.rows() == n && Q.cols() == n, "solve_lyapunov: A is ", A.rows(), "x", A.cols(),
                  ", Q is ", Q.rows(), "x", Q.cols());
  MINNORM_REQUIRE(n <= 40, "solve_lyapunov: n = ", n, " is too large for the Kronecker form (n <= 40)");
  MINNORM_CHECK_FINITE(A, "solve_lyapunov: A");
  MINNORM_CHECK_FINITE(Q, "solve_lyapunov: Q");
  // vec(A^T P + P A) = (I kron A^T + A^T kron I) vec(P), column-major vec.
  const Mat I = Mat::Identity(n, n);
  Mat K = Mat::Zero(n * n, n * n);
  for (Eigen::Index j = 0; j < n; ++j)
    for (Eigen::Index i = 0; i < n; ++i) {
      K.block(j * n, i * n, n, n) += A(i, j) * I;  // (A^T kron I): block (j, i) = A^T(j, i) I
      if (i == j) K.block(j * n, j * n, n, n) += A.transpose();
    }
  Eigen::FullPivLU<Mat> lu(K);
  MINNORM_REQUIRE(lu.isInvertible(), "solve_lyapunov: A and -A share an eigenvalue (no unique solution)");
  using Vec = Eigen::Matrix<typename Mat::Scalar, Eigen::Dynamic, 1>;
  const Vec p = lu.solve(-Eigen::Map<const Vec>(Q.data(), n * n));
  Mat P = Eigen::Map<const Mat>(p.data(), n, n);
  return 0.5 * (P + P.transpose());
}

template <class Mat = MatrixX>
double lyapunov_residual(const SameMatrix<Mat>& A, const SameMatrix<Mat>& Q, const SameMatrix<Mat>& P) {
  return (A.transpose() * P + P * A + Q).norm();
}
template <class Mat = MatrixX>
double care_residual(const SameMatrix<Mat>& A, const SameMatrix<Mat>& B, const SameMatrix<Mat>& Q,
                     const SameMatrix<Mat>& R, const SameMatrix<Mat>& P) {
  return (A.transpose() * P + P * A - P * B * R.llt().solve(B.transpose()) * P + Q).norm();
}

// Stabilizing solution of the CARE. Requires (A, B) stabilizable and (A, Q^1/2) detectable; R > 0.
template <class Mat = MatrixX>
Mat solve_care(const SameMatrix<Mat>& A, const SameMatrix<Mat>& B, const SameMatrix<Mat>& Q, const SameMatrix<Mat>& R,
               int newton_steps = 20, double tol = 1e-12) {
  const Eigen::Index n = A.rows(), m = B.cols();
  MINNORM_REQUIRE(A.cols() == n && B.rows() == n && Q.rows() == n && Q.cols() == n && R.rows() == m && R.cols() == m,
                  "solve_care: A ", A.rows(), "x", A.cols(), ", B ", B.rows(), "x", B.cols(), ", Q ", Q.rows(), "x",
                  Q.cols(), ", R ", R.rows(), "x", R.cols());
  const Eigen::LLT<Mat> Rllt(R);
  MINNORM_REQUIRE(Rllt.info() == Eigen::Success, "solve_care: R is not positive definite");
  const Mat S = B * Rllt.solve(B.transpose());
  // Hamiltonian [A, -S; -Q, -A^T]; its n stable eigenvectors [X1; X2] give P = X2 X1^-1.
  Mat H(2 * n, 2 * n);
  H << A, -S, -Q, -A.transpose();
  Eigen::EigenSolver<Mat> es(H);
  MINNORM_REQUIRE(es.info() == Eigen::Success, "solve_care: eigen decomposition of the Hamiltonian failed");
  Eigen::Matrix<std::complex<typename Mat::Scalar>, Eigen::Dynamic, Eigen::Dynamic> X(2 * n, n);
  Eigen::Index k = 0;
  for (Eigen::Index i = 0; i < 2 * n; ++i)
    if (es.eigenvalues()(i).real() < 0.0 && k < n) X.col(k++) = es.eigenvectors().col(i);
  MINNORM_REQUIRE(k == n, "solve_care: found ", k, " stable Hamiltonian eigenvalues, expected ", n,
                  " (eigenvalues on the imaginary axis: not stabilizable/detectable)");
  Mat P = (X.bottomRows(n) * X.topRows(n).inverse()).real();
  P = 0.5 * (P + P.transpose());
  // Newton-Kleinman refinement: (A - S P)^T P' + P' (A - S P) = -(Q + P S P).
  for (int it = 0; it < newton_steps && care_residual<Mat>(A, B, Q, R, P) > tol * (1.0 + P.norm()); ++it)
    P = solve_lyapunov<Mat>(A - S * P, Q + P * S * P);
  MINNORM_CHECK_FINITE(P, "solve_care: P");
  return P;
}

}  // namespace minnorm
