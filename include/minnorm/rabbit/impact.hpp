// Rigid, plastic, no-slip impact of the swing toe with the ground, then leg relabelling
// (Westervelt et al. 2007, sec. 3.4.2): solve [D, -J^T; J, 0] [dq+; Lambda] = [D dq-; 0],
// D = M(q-), J the 2x7 Jacobian of the swing (left) toe; swap legs with the index map
// [1,2,3,6,7,4,5] (1-based) and re-reference x to the new stance toe.
#pragma once

#include <array>

#include "minnorm/rabbit/planar_dynamics.hpp"

namespace minnorm::rabbit {

// 0-based form of [1,2,3,6,7,4,5]: the new right (stance) leg is the old left one.
inline constexpr std::array<int, 7> kLegSwap = {0, 1, 2, 5, 6, 3, 4};

Q swap_legs(const Q& v);

struct ImpactResult {
  Q q;                            // post-impact, legs swapped, x measured from the new stance toe
  Q qdot;                         // post-impact velocity, legs swapped
  Q qdot_unswapped;               // dq+ before the relabelling
  Vec2 impulse;                   // Lambda: ground impulse on the landing toe (x, z), N s
  Vec2 landing_toe;               // position of the landing toe before re-referencing (its x is the step length)
  double friction_ratio = 0.0;    // |Lambda_x / Lambda_z|
  double liftoff_velocity = 0.0;  // vertical velocity of the old stance toe just after impact
  bool valid = false;             // Lambda_z > 0, friction_ratio <= mu_max and the old stance toe lifts off
};

// mu_max: the friction-cone bound of the validity test, |Lambda_x / Lambda_z| <= mu_max (default 2/3).
ImpactResult impact(const Model& m, const Q& q_minus, const Q& qdot_minus, double mu_max = 2.0 / 3.0);

}  // namespace minnorm::rabbit
