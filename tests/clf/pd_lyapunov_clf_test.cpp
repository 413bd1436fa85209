// The CLF from PD gains: P solves A'P + PA = -Q (symmetric, positive definite), V falls along the PD loop at the
// rate sigma claims, the double pendulum's hand-written P is the case Kp = 1, Kd = 2, Q = I, and on a nonlinear
// fully actuated system the CLF condition holds where b = L_g V = 0 (the header's argument).
#include "minnorm/clf/pd_lyapunov_clf.hpp"

#include <cmath>

#include "check.hpp"
#include "minnorm/core/random.hpp"
#include "minnorm/core/rk4.hpp"
#include "minnorm/systems/double_pendulum.hpp"
#include "minnorm/systems/double_pendulum_clf.hpp"

using namespace minnorm;

namespace {
// Per-joint gains and a non-diagonal Q on three joints: the Lyapunov equation, P > 0, and V along x' = Ax.
void three_joints(PdSigma sigma) {
  PdLyapunovClfConfig<3> c;
  c.kp = Vector<3>(4.0, 9.0, 1.0);
  c.kd = Vector<3>(3.0, 2.0, 2.5);
  Rng rng(7);
  Matrix<6, 6> L = Matrix<6, 6>::Random();
  c.Q = L * L.transpose() + 0.5 * Matrix<6, 6>::Identity();
  c.sigma = sigma;
  const QuadraticClf<6> V = pd_lyapunov_clf<3>(c);
  const Matrix<6, 6> A = pd_closed_loop<3>(c.kp, c.kd);
  const Matrix<6, 6>& P = V.P();
  CHECK_MATRIX_NEAR(P, P.transpose(), 0.0);
  const bool positive_definite = Eigen::LLT<Matrix<6, 6>>(P).info() == Eigen::Success;
  CHECK(positive_definite);
  CHECK_MATRIX_NEAR(A.transpose() * P + P * A, -c.Q, 1e-9);
  const double rate = guaranteed_rate<6>(P, c.Q);
  CHECK(rate > 0);
  for (int t = 0; t < 5; ++t) {
    Vector<6> x = normal_vector<6>(rng);
    const double V0 = V.value(x);
    // Along the PD loop Vdot = -x'Qx <= -sigma(x), whichever sigma; with the exponential sigma V(T) <= e^(-rate T) V0.
    CHECK_NEAR((V.gradient(x) * (A * x)).value(), -x.dot(c.Q * x), 1e-9 * (1 + x.dot(c.Q * x)));
    CHECK_MSG(V.sigma(x) <= x.dot(c.Q * x) * (1 + 1e-12), "sigma " << V.sigma(x) << " > x'Qx " << x.dot(c.Q * x));
    double prev = V0;
    bool falls = true;
    for (int k = 0; k < 2000; ++k) {  // 2 s at 1 ms
      x = rk4_step([&](const Vector<6>& z) -> Vector<6> { return A * z; }, x, 1e-3);
      falls = falls && V.value(x) < prev;
      prev = V.value(x);
    }
    CHECK_MSG(falls, "V rose along the PD closed loop");
    CHECK_MSG(prev <= std::exp(-rate * 2.0) * V0 * (1 + 1e-6),
              "V(2 s) " << prev << ", bound " << std::exp(-rate * 2.0) * V0);
  }
  if (sigma == PdSigma::exponential)
    CHECK_MATRIX_NEAR(V.S(), rate * P, 1e-12);
  else
    CHECK_MATRIX_NEAR(V.S(), c.Q, 0.0);
}

// The paper's P = [[1.5 I, 0.5 I], [0.5 I, 0.5 I]] and sigma = x'x are the PD pair Kp = 1, Kd = 2, Q = I.
void double_pendulum() {
  const QuadraticClf<4> mine = pd_lyapunov_clf<2>(1.0, 2.0), paper = double_pendulum_clf();
  CHECK_MATRIX_NEAR(mine.P(), paper.P(), 1e-12);
  CHECK_MATRIX_NEAR(mine.S(), paper.S(), 0.0);
  CHECK(mine.level() == paper.level());
  // Other gains give another P: Kd = 1.8 (RABBIT's) is not the paper's.
  CHECK((pd_lyapunov_clf<2>(1.0, 1.8).P() - paper.P()).norm() > 0.1);
}

// Nonlinear, fully actuated: on the set x'P[0; I] = 0 (b = 0) the drift alone must give Vdot <= -sigma, and it does
// with equality (a = L_f V + sigma = 0) for the closed-loop-decrease sigma, whatever the gains and the masses.
void nonlinear_b_zero() {
  PdLyapunovClfConfig<2> c;
  c.kp = Vector<2>(2.0, 3.0);
  c.kd = Vector<2>(1.5, 4.0);
  const QuadraticClf<4> V = pd_lyapunov_clf<2>(c);
  const DoublePendulum sys = DoublePendulum::truth();
  const Matrix<2, 2> P12 = V.P().topRightCorner<2, 2>(), P22 = V.P().bottomRightCorner<2, 2>();
  Rng rng(3);
  for (int t = 0; t < 20; ++t) {
    const Vector<2> q = normal_vector<2>(rng, 2, 0.5);
    Vector<4> x;
    x << q, -P22.ldlt().solve(P12.transpose() * q);  // x'P[0; I] = q'P12 + qdot'P22 = 0
    const double b = (V.gradient(x) * sys.g(x)).norm();
    const double a = (V.gradient(x) * sys.f(x)).value() + V.sigma(x);
    CHECK_MSG(b < 1e-12, "b = " << b);
    CHECK_MSG(std::abs(a) < 1e-9 * (1 + V.sigma(x)), "a = " << a << " where b = 0 (sigma " << V.sigma(x) << ")");
  }
}
}  // namespace

int main() {
  three_joints(PdSigma::closed_loop_decrease);
  three_joints(PdSigma::exponential);
  double_pendulum();
  nonlinear_b_zero();
  PdLyapunovClfConfig<2> bad;
  bad.kd(1) = 0.0;  // an undamped joint: A not Hurwitz
  CHECK_THROWS(pd_lyapunov_clf<2>(bad));
  bad = {};
  bad.rate = -1.0;
  CHECK_THROWS(pd_lyapunov_clf<2>(bad));
  bad = {};
  bad.Q(0, 0) = -1.0;
  CHECK_THROWS(pd_lyapunov_clf<2>(bad));
  return minnorm_test::report();
}
