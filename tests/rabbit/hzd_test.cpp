// HZD outputs: y = 0 at the gait's start state (the Bezier fit is approximate: small, not exact);
// ydot = (dy/dq) qdot and dy/dq against finite differences; L_f^2 y and L_g L_f y against finite
// differences of ydot along the stance-constrained flow; the decoupling matrix is invertible on the
// orbit; the outputs do not depend on the mass scale, L_g L_f y scales as 1/s and L_f^2 y not at all.
#include <Eigen/SVD>

#include "check.hpp"
#include "minnorm/rabbit/hzd.hpp"

using namespace minnorm::rabbit;

int main() {
  const Model m = default_model();
  const Gait g = published_gait();
  const Outputs o0 = outputs(g, g.q0, g.dq0);
  std::cout << "|y(q0)| " << o0.y.norm() << ", |ydot(q0)| " << o0.ydot.norm() << "\n";
  CHECK_MSG(o0.y.norm() < 2e-3, "y at the start state " << o0.y.transpose());
  CHECK_MSG(o0.ydot.norm() < 0.1, "ydot at the start state " << o0.ydot.transpose());
  // y is built from the Bezier: on a state that satisfies the constraint exactly, y = 0 exactly.
  Q q_on = g.q0;
  q_on.tail<4>() = bezier(g.alpha, phase_tau(g, g.q0)).y;  // q1R, q2R change tau: iterate
  for (int i = 0; i < 300; ++i) q_on.tail<4>() = bezier(g.alpha, phase_tau(g, q_on)).y;
  CHECK_MATRIX_NEAR(outputs(g, q_on, g.dq0).y, Vec4::Zero().eval(), 1e-12);

  const double fd = std::cbrt(1e-16);
  Q q = g.q0, v = g.dq0;
  q(3) += 0.05;
  v(5) -= 0.3;
  // dy/dq and ydot.
  Eigen::Matrix<double, 4, 7> H_fd;
  for (int i = 0; i < 7; ++i) {
    Q dq = Q::Zero();
    dq(i) = fd;
    H_fd.col(i) = (outputs(g, q + dq, v).y - outputs(g, q - dq, v).y) / (2 * fd);
  }
  CHECK_MATRIX_NEAR(output_jacobian(g, q), H_fd, 1e-8);
  CHECK_MATRIX_NEAR(outputs(g, q, v).ydot, (H_fd * v).eval(), 1e-8);
  // yddot = L_f^2 y + L_g L_f y u against d/dt ydot along the stance flow.
  const HzdTerms t = hzd_terms(m, g, q, v);
  const U u(20.0, -10.0, 5.0, 15.0);
  const Q a = t.stance.qddot0 + t.stance.qddot_u * u;
  const Vec4 yddot_fd = (outputs(g, q + fd * v, v + fd * a).ydot - outputs(g, q - fd * v, v - fd * a).ydot) / (2 * fd);
  const Vec4 yddot = t.lf2y + t.lglfy * u;
  CHECK_MATRIX_NEAR(yddot, yddot_fd, 1e-6);
  // L_g L_f y is the derivative of yddot in u.
  for (int j = 0; j < 4; ++j) {
    U e = U::Zero();
    e(j) = 1.0;
    const Q aj = t.stance.qddot0 + t.stance.qddot_u * (u + e);
    const Vec4 yj = (outputs(g, q + fd * v, v + fd * aj).ydot - outputs(g, q - fd * v, v - fd * aj).ydot) / (2 * fd);
    CHECK_MATRIX_NEAR((yj - yddot_fd).eval(), t.lglfy.col(j).eval(), 1e-6);
  }
  const double cond = t.lglfy.jacobiSvd().singularValues()(0) / t.lglfy.jacobiSvd().singularValues()(3);
  CHECK_MSG(cond < 1e3, "condition number of L_g L_f y " << cond);
  // Mass scale: L_f^2 y unchanged (gravity and inertia scale together), L_g L_f y halves at s = 2.
  const HzdTerms t2 = hzd_terms(m.scaled(2.0), g, q, v);
  CHECK_MATRIX_NEAR(t2.lf2y, t.lf2y, 1e-9);
  CHECK_MATRIX_NEAR(t2.lglfy, (0.5 * t.lglfy).eval(), 1e-12);
  CHECK_MATRIX_NEAR(t2.y, t.y, 0.0);
  return minnorm_test::report();
}
