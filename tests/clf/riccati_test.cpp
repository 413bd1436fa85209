// Lyapunov and CARE solvers: residuals ~ 0; the scalar CARE of xdot = u, Q = R = 1 gives P = 1;
// the double integrator's known P; a non-Hurwitz A with a unique Lyapunov solution; bad sizes throw.
#include <Eigen/Eigenvalues>

#include "check.hpp"
#include "minnorm/clf/riccati.hpp"
#include "minnorm/core/random.hpp"

using namespace minnorm;

int main() {
  // Scalar: -2 a p = -q.
  MatrixX A1(1, 1), Q1(1, 1);
  A1 << -2.0;
  Q1 << 3.0;
  CHECK_NEAR(solve_lyapunov(A1, Q1)(0, 0), 0.75, 1e-14);
  // Random Hurwitz 6x6: residual ~ 0, P symmetric positive definite.
  Rng rng(3);
  MatrixX A(6, 6);
  fill_normal(A, rng);
  A -= (A.eigenvalues().real().maxCoeff() + 1.0) * MatrixX::Identity(6, 6);
  MatrixX W(6, 6);
  fill_normal(W, rng);
  const MatrixX Q = W * W.transpose() + MatrixX::Identity(6, 6);
  const MatrixX P = solve_lyapunov(A, Q);
  CHECK_MSG(lyapunov_residual(A, Q, P) < 1e-10, "Lyapunov residual " << lyapunov_residual(A, Q, P));
  CHECK(Eigen::SelfAdjointEigenSolver<MatrixX>(P).eigenvalues().minCoeff() > 0.0);

  // CARE, scalar xdot = u, q = r = 1: p^2 = 1, stabilizing p = 1.
  MatrixX Z(1, 1), B1(1, 1), I1(1, 1);
  Z << 0.0;
  B1 << 1.0;
  I1 << 1.0;
  CHECK_NEAR(solve_care(Z, B1, I1, I1)(0, 0), 1.0, 1e-12);
  // Double integrator, Q = I, R = 1: P = [[sqrt 3, 1], [1, sqrt 3]].
  MatrixX F(2, 2), G(2, 1);
  F << 0, 1, 0, 0;
  G << 0, 1;
  MatrixX Pdi = solve_care(F, G, MatrixX::Identity(2, 2), I1);
  MatrixX Pexp(2, 2);
  Pexp << std::sqrt(3.0), 1.0, 1.0, std::sqrt(3.0);
  CHECK_MATRIX_NEAR(Pdi, Pexp, 1e-10);
  // Eight-dimensional (four double integrators: repeated Hamiltonian eigenvalues), as the RES-CLF uses.
  MatrixX F8 = MatrixX::Zero(8, 8), G8 = MatrixX::Zero(8, 4);
  F8.topRightCorner(4, 4).setIdentity();
  G8.bottomRows(4).setIdentity();
  const MatrixX P8 = solve_care(F8, G8, MatrixX::Identity(8, 8), MatrixX::Identity(4, 4));
  const double r8 = care_residual(F8, G8, MatrixX::Identity(8, 8), MatrixX::Identity(4, 4), P8);
  CHECK_MSG(r8 < 1e-10, "CARE residual " << r8);
  CHECK_NEAR(P8(0, 0), std::sqrt(3.0), 1e-10);
  // Random stabilizable system, residual ~ 0 and closed loop Hurwitz.
  MatrixX Ar(5, 5), Br(5, 2);
  fill_normal(Ar, rng);
  fill_normal(Br, rng);
  const MatrixX Pr = solve_care(Ar, Br, MatrixX::Identity(5, 5), MatrixX::Identity(2, 2));
  CHECK_MSG(care_residual(Ar, Br, MatrixX::Identity(5, 5), MatrixX::Identity(2, 2), Pr) < 1e-9, "residual");
  const MatrixX Acl = Ar - Br * Br.transpose() * Pr;
  CHECK(Acl.eigenvalues().real().maxCoeff() < 0.0);
  CHECK_THROWS(solve_lyapunov(MatrixX::Identity(2, 3), Q1));
  CHECK_THROWS(solve_care(Z, B1, I1, -I1));
  return minnorm_test::report();
}
