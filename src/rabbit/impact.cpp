// Impact map and leg relabelling of RABBIT (minnorm/rabbit/impact.hpp).
#include "minnorm/rabbit/impact.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>

#include "minnorm/core/require.hpp"

namespace minnorm::rabbit {

Q swap_legs(const Q& v) {
  Q out;
  for (int i = 0; i < 7; ++i) out(i) = v(kLegSwap[static_cast<std::size_t>(i)]);
  return out;
}

ImpactResult impact(const Model& m, const Q& q_minus, const Q& qdot_minus, double mu_max) {
  MINNORM_CHECK_FINITE(q_minus, "impact: q-");
  MINNORM_CHECK_FINITE(qdot_minus, "impact: qdot-");
  const Mat7 D = mass_matrix(m, q_minus);
  const Jac J = toe_jacobian(m, q_minus, Leg::left);
  Eigen::Matrix<double, 9, 9> K = Eigen::Matrix<double, 9, 9>::Zero();
  K.topLeftCorner<7, 7>() = D;
  K.topRightCorner<7, 2>() = -J.transpose();
  K.bottomLeftCorner<2, 7>() = J;
  Eigen::Matrix<double, 9, 1> rhs = Eigen::Matrix<double, 9, 1>::Zero();
  rhs.head<7>() = D * qdot_minus;
  const Eigen::Matrix<double, 9, 1> sol = K.partialPivLu().solve(rhs);

  ImpactResult r;
  r.qdot_unswapped = sol.head<7>();
  r.impulse = sol.tail<2>();
  r.landing_toe = toe_position(m, q_minus, Leg::left);
  r.friction_ratio = std::abs(r.impulse(0)) / std::max(std::abs(r.impulse(1)), 1e-300);
  r.liftoff_velocity = (toe_jacobian(m, q_minus, Leg::right) * r.qdot_unswapped)(1);
  r.valid = r.impulse(1) > 0.0 && r.friction_ratio <= mu_max && r.liftoff_velocity > 0.0;
  r.q = swap_legs(q_minus);
  r.q(kX) -= r.landing_toe(0);
  r.qdot = swap_legs(r.qdot_unswapped);
  MINNORM_CHECK_FINITE(r.qdot, "impact: dq+");
  return r;
}

}  // namespace minnorm::rabbit
