// HZD outputs of RABBIT and their Lie derivatives from the stance-constrained dynamics
// (minnorm/rabbit/hzd.hpp).
#include "minnorm/rabbit/hzd.hpp"

#include "minnorm/core/require.hpp"

namespace minnorm::rabbit {

namespace {
// y, ydot from the Bezier evaluated at the state's phase (shared by outputs and hzd_terms).
Outputs outputs_at(const Q& q, const Q& qdot, double tau, double tau_dot, const BezierEval& b) {
  Outputs o;
  o.tau = tau;
  o.tau_dot = tau_dot;
  o.y = q.tail<4>() - b.y;
  o.ydot = qdot.tail<4>() - b.dy * o.tau_dot;
  return o;
}
// dy/dq from y_d'(tau) (shared by output_jacobian and hzd_terms).
Eigen::Matrix<double, 4, 7> output_jacobian_at(const Gait& g, const BezierEval& b) {
  Eigen::Matrix<double, 4, 7> H = Eigen::Matrix<double, 4, 7>::Zero();
  H.rightCols<4>().setIdentity();
  H.noalias() -= b.dy * phase_row().transpose() / (g.theta_plus - g.theta_minus);
  return H;
}
}  // namespace

Outputs outputs(const Gait& g, const Q& q, const Q& qdot) {
  const double tau = phase_tau(g, q);
  return outputs_at(q, qdot, tau, phase_tau_dot(g, qdot), bezier(g.alpha, tau));
}

Eigen::Matrix<double, 4, 7> output_jacobian(const Gait& g, const Q& q) {
  return output_jacobian_at(g, bezier(g.alpha, phase_tau(g, q)));
}

// One Bezier evaluation serves y, ydot, dy/dq and y_d'' (the header-only version evaluated it three
// times at the same tau; out of line the compiler can no longer merge them).
HzdTerms hzd_terms(const Model& m, const Gait& g, const Q& q, const Q& qdot) {
  HzdTerms t;
  const double tau = phase_tau(g, q);
  const BezierEval b = bezier(g.alpha, tau);
  static_cast<Outputs&>(t) = outputs_at(q, qdot, tau, phase_tau_dot(g, qdot), b);
  t.stance = stance_affine(m, q, qdot);
  const Eigen::Matrix<double, 4, 7> H = output_jacobian_at(g, b);
  t.lf2y = H * t.stance.qddot0 - b.ddy * (t.tau_dot * t.tau_dot);
  t.lglfy = H * t.stance.qddot_u;
  MINNORM_CHECK_FINITE(t.lf2y, "hzd_terms: L_f^2 y at tau = ", t.tau);
  MINNORM_CHECK_FINITE(t.lglfy, "hzd_terms: L_g L_f y at tau = ", t.tau);
  return t;
}

}  // namespace minnorm::rabbit
