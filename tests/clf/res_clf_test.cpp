// RES-CLF: c3 = 0.596 and rate 8.51 1/s for the default (public RABBIT code's gains), 0.366 / 5.23 with the CARE;
// P solves its equation; V = eta' P_eps eta and its gradient; Vdot through yddot = mu equals the
// derivative along eta' = F eta + G mu; under the PD law mu = -(Kp/eps^2) y - (Kd/eps) ydot,
// Vdot <= -(c3/eps) V (the RES property); bad configs throw.
#include "minnorm/clf/res_clf.hpp"
#include "check.hpp"
#include "minnorm/core/random.hpp"

using namespace minnorm;

int main() {
  const ResClf<4> clf;
  std::cout << "c3 " << clf.c3() << ", rate " << clf.rate_constant() << "\n";
  CHECK_NEAR(clf.c3(), 0.596, 5e-4);
  CHECK_NEAR(clf.rate_constant(), 8.51, 5e-3);
  ResClfConfig care;
  care.p_source = ResClfPSource::care;
  const ResClf<4> clf_care(care);
  CHECK_NEAR(clf_care.c3(), 0.366, 5e-4);
  CHECK_NEAR(clf_care.rate_constant(), 5.23, 5e-3);

  Rng rng(11);
  using E = Vector<8>;
  for (int trial = 0; trial < 10; ++trial) {
    E eta;
    fill_normal(eta, rng, 0.1);
    Vector<4> mu;
    fill_normal(mu, rng);
    const double h = 1e-6;
    E etadot;
    etadot.head<4>() = eta.tail<4>();
    etadot.tail<4>() = mu;
    const double vdot_fd = (clf.value(eta + h * etadot) - clf.value(eta - h * etadot)) / (2 * h);
    const auto l = clf.lie_mu(eta);
    CHECK_NEAR(l.lf_v + l.lg_v.dot(mu.transpose()), vdot_fd, 1e-6 * (1.0 + std::abs(vdot_fd)));
    CHECK_NEAR(clf.gradient(eta).dot(etadot.transpose()), vdot_fd, 1e-6 * (1.0 + std::abs(vdot_fd)));
    // PD law: the closed loop eta' = A_eps eta satisfies Vdot = -(1/eps) eta' diag Q diag eta <= -(c3/eps) V.
    const double eps = clf.config().eps;
    const Vector<4> mu_pd = -(1.0 / (eps * eps)) * eta.head<4>() - (1.8 / eps) * eta.tail<4>();
    const double vdot_pd = l.lf_v + l.lg_v.dot(mu_pd.transpose());
    CHECK_MSG(vdot_pd <= -clf.rate(eta) * (1 - 1e-9), "Vdot " << vdot_pd << " rate " << clf.rate(eta));
    // Through a decoupling matrix: L_f V = lf + lg lf2y, L_g V = lg lglfy.
    Vector<4> lf2y;
    fill_normal(lf2y, rng);
    Matrix<4, 4> D;
    fill_normal(D, rng);
    const auto lu = clf.lie_u<4>(eta, lf2y, D);
    Vector<4> u;
    fill_normal(u, rng);
    CHECK_NEAR(lu.lf_v + lu.lg_v.dot(u.transpose()), l.lf_v + l.lg_v.dot((lf2y + D * u).transpose()), 1e-9);
  }
  // P solves the Lyapunov equation of the PD gains.
  MatrixX A = MatrixX::Zero(8, 8);
  A.topRightCorner(4, 4).setIdentity();
  A.bottomLeftCorner(4, 4) = -MatrixX::Identity(4, 4);
  A.bottomRightCorner(4, 4) = -1.8 * MatrixX::Identity(4, 4);
  CHECK_MSG(lyapunov_residual(A, MatrixX::Identity(8, 8), clf.P()) < 1e-12, "residual");
  ResClfConfig bad;
  bad.eps = 0.0;
  CHECK_THROWS(ResClf<4>{bad});
  bad = {};
  bad.kd = -1.0;
  CHECK_THROWS(ResClf<4>{bad});
  return minnorm_test::report();
}
