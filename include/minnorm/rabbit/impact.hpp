// Rigid, plastic, no-slip impact of the swing toe with the ground, then leg relabelling
// (Westervelt et al. 2007, sec. 3.4.2; FACTS 2): solve [D, -J^T; J, 0] [dq+; Lambda] = [D dq-; 0],
// D = M(q-), J the 2x7 Jacobian of the swing (left) toe; swap legs with the index map
// [1,2,3,6,7,4,5] (1-based) and re-reference x to the new stance toe.
#pragma once

#include <Eigen/LU>
#include <array>
#include <cmath>

#include "minnorm/rabbit/planar_dynamics.hpp"

namespace minnorm::rabbit {

// 0-based form of [1,2,3,6,7,4,5]: the new right (stance) leg is the old left one.
inline constexpr std::array<int, 7> kLegSwap = {0, 1, 2, 5, 6, 3, 4};

inline Q swap_legs(const Q& v) {
  Q out;
  for (int i = 0; i < 7; ++i) out(i) = v(kLegSwap[static_cast<std::size_t>(i)]);
  return out;
}

struct ImpactResult {
  Q q;              // post-impact, legs swapped, x measured from the new stance toe
  Q qdot;           // post-impact velocity, legs swapped
  Q qdot_unswapped; // dq+ before the relabelling
  Vec2 impulse;     // Lambda: ground impulse on the landing toe (x, z), N s
  Vec2 landing_toe; // position of the landing toe before re-referencing (its x is the step length)
  double friction_ratio = 0.0;    // |Lambda_x / Lambda_z|
  double liftoff_velocity = 0.0;  // vertical velocity of the old stance toe just after impact
  bool valid = false;             // Lambda_z > 0, friction_ratio <= mu_max and the old stance toe lifts off
};

// mu_max: the friction-cone bound of the validity test (2/3 in FACTS 2).
inline ImpactResult impact(const Model& m, const Q& q_minus, const Q& qdot_minus, double mu_max = 2.0 / 3.0) {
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
