// Planar rigid-body dynamics of RABBIT in Eigen: M(q) qddot + h(q, qdot) = B u (+ J^T F in stance),
// M with the reflected rotor inertia I_r N^2 = 3.32e-4 * 50^2 = 0.83 kg m^2 on the 4 actuated diagonal entries
// (Westervelt et al. 2007; the published gait is periodic only with it), h = C qdot + G,
// from the projected Newton-Euler equations (sum over links of m Jv^T a + I Jw^T alpha; planar, so
// no gyroscopic term). Stance: the right toe pinned, J qddot + Jdot qdot = 0 (Westervelt et al. 2007, ch. 3).
#pragma once

#include <Eigen/Core>

#include "minnorm/rabbit/model.hpp"

namespace minnorm::rabbit {

using Vec2 = Eigen::Vector2d;
using Mat7 = Eigen::Matrix<double, 7, 7>;
using Mat74 = Eigen::Matrix<double, 7, 4>;
using Jac = Eigen::Matrix<double, 2, 7>;

enum class Leg : int { right = 0, left = 1 };  // right = stance leg in our coordinates
inline int hip_index(Leg leg) { return leg == Leg::right ? kQ1R : kQ1L; }

// Input matrix: torques act on q1R, q2R, q1L, q2L.
Mat74 input_matrix();

Mat7 mass_matrix(const Model& m, const Q& q);

// Gravity vector G(q) = dV/dq.
Q gravity_vector(const Model& m, const Q& q);

// h(q, qdot) = C(q, qdot) qdot + G(q).
Q nonlinear_effects(const Model& m, const Q& q, const Q& qdot);

double kinetic_energy(const Model& m, const Q& q, const Q& qdot);
double potential_energy(const Model& m, const Q& q);
double total_energy(const Model& m, const Q& q, const Q& qdot);

// The toe (end of the tibia): position, Jacobian, Jdot qdot.
Vec2 toe_position(const Model& m, const Q& q, Leg leg);
Jac toe_jacobian(const Model& m, const Q& q, Leg leg);
Vec2 toe_jdot_qdot(const Model& m, const Q& q, const Q& qdot, Leg leg);
Vec2 knee_position(const Model& m, const Q& q, Leg leg);
Vec2 torso_top(const Model& m, const Q& q);
Vec2 center_of_mass(const Model& m, const Q& q);

// Flight (no contact): qddot = M^-1 (B u - h).
Q flight_acceleration(const Model& m, const Q& q, const Q& qdot, const U& u);

// Stance with the right toe pinned, affine in u:
//   qddot = qddot0 + qddot_u u,  F = force0 + force_u u  (F: ground force on the toe, world x/z).
// From [M, -J^T; J, 0] [qddot; F] = [B u - h; -Jdot qdot].
struct StanceAffine {
  Q qddot0;
  Mat74 qddot_u;
  Vec2 force0;
  Eigen::Matrix<double, 2, 4> force_u;
};

StanceAffine stance_affine(const Model& m, const Q& q, const Q& qdot);

struct StanceAcceleration {
  Q qddot;
  Vec2 force;  // ground reaction on the stance toe (Fx, Fz); Fz < 0 means the toe would lift off
};
StanceAcceleration stance_dynamics(const Model& m, const Q& q, const Q& qdot, const U& u);

}  // namespace minnorm::rabbit
