// A quadratic CLF for a fully actuated mechanical system, x = (q, qdot) with n joints, from PD gains: P solves
// the Lyapunov equation A'P + PA = -Q of the PD closed loop qddot = -Kp q - Kd qdot, A = [[0, I], [-Kp, -Kd]],
// V = x'Px; sigma is x'Qx (that loop's own decrease) or rate * V (e.g. the bound lambda_min(Q) / lambda_max(P)).
// Why it is a CLF for the nonlinear system M(q) qddot + h(q, qdot) = u (M invertible): b = L_g V = 2 x'P[0; I] M^-1
// vanishes only where x'P[0; I] = 0, and there Vdot = 2 x'P[qdot; 0], the same as the PD loop's Vdot = -x'Qx, so the
// CLF condition a = L_f V + sigma <= 0 holds there whenever sigma <= x'Qx; elsewhere u can meet it. The double
// pendulum's P (systems/double_pendulum_clf.hpp) is the case Kp = I, Kd = 2 I, Q = I, sigma = x'Qx.
#pragma once

#include <Eigen/Eigenvalues>

#include "minnorm/clf/quadratic_clf.hpp"
#include "minnorm/clf/riccati.hpp"
#include "minnorm/core/require.hpp"
#include "minnorm/core/types.hpp"

namespace minnorm {

// A = [[0, I], [-diag(kp), -diag(kd)]]: Hurwitz iff every kp, kd > 0 (each joint is a damped oscillator).
template <int NQ>
Matrix<2 * NQ, 2 * NQ> pd_closed_loop(const Vector<NQ>& kp, const Vector<NQ>& kd) {
  MINNORM_REQUIRE((kp.array() > 0).all() && (kd.array() > 0).all(), "pd_closed_loop: gains kp = ", kp.transpose(),
                  ", kd = ", kd.transpose(), " must be positive (A Hurwitz)");
  Matrix<2 * NQ, 2 * NQ> A = Matrix<2 * NQ, 2 * NQ>::Zero();
  A.template topRightCorner<NQ, NQ>().setIdentity();
  A.template bottomLeftCorner<NQ, NQ>() = Matrix<NQ, NQ>((-kp).asDiagonal());
  A.template bottomRightCorner<NQ, NQ>() = Matrix<NQ, NQ>((-kd).asDiagonal());
  return A;
}

// How sigma is chosen: the PD loop's own decrease x'Qx (the largest that keeps the CLF condition feasible where
// b = 0, see above), or rate * V with the rate given or, if not, the guaranteed lambda_min(Q) / lambda_max(P)
// (x'Qx >= lambda_min(Q) |x|^2 >= lambda_min(Q) / lambda_max(P) V: a uniform exponential rate, as RES-CLFs use).
enum class PdSigma { closed_loop_decrease, exponential };

template <int NQ>
struct PdLyapunovClfConfig {
  static constexpr int NX = 2 * NQ;
  Vector<NQ> kp = Vector<NQ>::Ones();
  Vector<NQ> kd = Vector<NQ>::Constant(2.0);
  Matrix<NX, NX> Q = Matrix<NX, NX>::Identity();
  double level = 2.0;  // c of W^c = {V <= c}
  PdSigma sigma = PdSigma::closed_loop_decrease;
  double rate = 0.0;  // PdSigma::exponential: sigma = rate V (1/s); 0 takes lambda_min(Q) / lambda_max(P)
};

// lambda_min(Q) / lambda_max(P): the decay rate of V the Lyapunov pair (P, Q) guarantees.
template <int NX>
double guaranteed_rate(const Matrix<NX, NX>& P, const Matrix<NX, NX>& Q) {
  return Eigen::SelfAdjointEigenSolver<Matrix<NX, NX>>(Q, Eigen::EigenvaluesOnly).eigenvalues().minCoeff() /
         Eigen::SelfAdjointEigenSolver<Matrix<NX, NX>>(P, Eigen::EigenvaluesOnly).eigenvalues().maxCoeff();
}

template <int NQ>
QuadraticClf<2 * NQ> pd_lyapunov_clf(const PdLyapunovClfConfig<NQ>& c) {
  constexpr int NX = 2 * NQ;
  using Llt = Eigen::LLT<Matrix<NX, NX>>;  // a named type: the comma in Matrix<NX, NX> would split the macro
  MINNORM_REQUIRE(c.Q.isApprox(c.Q.transpose(), 1e-12) && Llt(c.Q).info() == Eigen::Success,
                  "pd_lyapunov_clf: Q must be symmetric positive definite:\n", c.Q);
  MINNORM_REQUIRE(c.rate >= 0.0, "pd_lyapunov_clf: rate is ", c.rate, ", expected >= 0");
  const Matrix<NX, NX> A = pd_closed_loop<NQ>(c.kp, c.kd);
  const Matrix<NX, NX> P = solve_lyapunov<MatrixX>(A, c.Q);  // A Hurwitz and Q > 0: P > 0
  if (c.sigma == PdSigma::closed_loop_decrease) return QuadraticClf<NX>(P, c.Q, c.level);
  const double rate = c.rate > 0.0 ? c.rate : guaranteed_rate<NX>(P, c.Q);
  return QuadraticClf<NX>(P, rate * P, c.level);
}

// Same gain on every joint.
template <int NQ>
QuadraticClf<2 * NQ> pd_lyapunov_clf(double kp, double kd, double level = 2.0) {
  PdLyapunovClfConfig<NQ> c;
  c.kp.setConstant(kp);
  c.kd.setConstant(kd);
  c.level = level;
  return pd_lyapunov_clf<NQ>(c);
}

}  // namespace minnorm
