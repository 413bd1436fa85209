// HZD outputs of RABBIT and their Lie derivatives from the stance-constrained dynamics
// (minnorm/rabbit/hzd.hpp).
#include "minnorm/rabbit/hzd.hpp"

#include "minnorm/core/require.hpp"

namespace minnorm::rabbit {

Outputs outputs(const Gait& g, const Q& q, const Q& qdot) {
  Outputs o;
  o.tau = phase_tau(g, q);
  o.tau_dot = phase_tau_dot(g, qdot);
  const BezierEval b = bezier(g.alpha, o.tau);
  o.y = q.tail<4>() - b.y;
  o.ydot = qdot.tail<4>() - b.dy * o.tau_dot;
  return o;
}

Eigen::Matrix<double, 4, 7> output_jacobian(const Gait& g, const Q& q) {
  Eigen::Matrix<double, 4, 7> H = Eigen::Matrix<double, 4, 7>::Zero();
  H.rightCols<4>().setIdentity();
  const BezierEval b = bezier(g.alpha, phase_tau(g, q));
  H.noalias() -= b.dy * phase_row().transpose() / (g.theta_plus - g.theta_minus);
  return H;
}

HzdTerms hzd_terms(const Model& m, const Gait& g, const Q& q, const Q& qdot) {
  HzdTerms t;
  static_cast<Outputs&>(t) = outputs(g, q, qdot);
  t.stance = stance_affine(m, q, qdot);
  const Eigen::Matrix<double, 4, 7> H = output_jacobian(g, q);
  const BezierEval b = bezier(g.alpha, t.tau);
  t.lf2y = H * t.stance.qddot0 - b.ddy * (t.tau_dot * t.tau_dot);
  t.lglfy = H * t.stance.qddot_u;
  MINNORM_CHECK_FINITE(t.lf2y, "hzd_terms: L_f^2 y at tau = ", t.tau);
  MINNORM_CHECK_FINITE(t.lglfy, "hzd_terms: L_g L_f y at tau = ", t.tau);
  return t;
}

}  // namespace minnorm::rabbit
