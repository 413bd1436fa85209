// Impact: the published pre-impact state maps to the published post-impact state (FROST's gait) within
// 1e-3; the landing toe stops; the impact is valid (friction cone, lift-off); without the rotor
// inertia the knee velocity is very different (4.08 rad/s instead of -0.55).
#include "minnorm/rabbit/impact.hpp"
#include "check.hpp"
#include "minnorm/rabbit/gait.hpp"

using namespace minnorm::rabbit;

int main() {
  const Model m = default_model();
  const Gait g = published_gait();
  const ImpactResult r = impact(m, g.q_minus, g.dq_minus);
  CHECK_MATRIX_NEAR(r.q, g.q0, 1e-3);
  CHECK_MATRIX_NEAR(r.qdot, g.dq0, 1e-3);
  std::cout << "impact: |q+ - q0| " << (r.q - g.q0).cwiseAbs().maxCoeff() << ", |dq+ - dq0| "
            << (r.qdot - g.dq0).cwiseAbs().maxCoeff() << ", Lambda " << r.impulse.transpose() << ", |Lx/Lz| "
            << r.friction_ratio << ", lift-off " << r.liftoff_velocity << "\n";
  CHECK(r.valid);
  CHECK(r.impulse(1) > 0.0);
  CHECK_NEAR(r.landing_toe(0), 0.361, 2e-3);  // the step length
  CHECK_NEAR(r.landing_toe(1), 0.0, 1e-3);
  // The landing toe stops (plastic, no slip): its velocity after impact is zero.
  const Vec2 v_toe = toe_jacobian(m, g.q_minus, Leg::left) * r.qdot_unswapped;
  CHECK_MATRIX_NEAR(v_toe, Vec2::Zero(), 1e-12);
  // The new stance toe is at x = 0 after re-referencing.
  CHECK_NEAR(toe_position(m, r.q, Leg::right)(0), 0.0, 1e-12);
  // Momentum balance: D (dq+ - dq-) = J^T Lambda.
  const Q lhs = mass_matrix(m, g.q_minus) * (r.qdot_unswapped - g.dq_minus);
  const Q rhs = toe_jacobian(m, g.q_minus, Leg::left).transpose() * r.impulse;
  CHECK_MATRIX_NEAR(lhs, rhs, 1e-10);
  // Mass scaling leaves the map unchanged (every inertia scales together).
  CHECK_MATRIX_NEAR(impact(m.scaled(2.0), g.q_minus, g.dq_minus).qdot, r.qdot, 1e-10);
  // The swap is an involution.
  CHECK_MATRIX_NEAR(swap_legs(swap_legs(g.q0)), g.q0, 0.0);
  // Without the rotor inertia the published gait is not periodic.
  Model no_rotor = m;
  no_rotor.rotor_inertia = 0.0;
  const ImpactResult r0 = impact(no_rotor, g.q_minus, g.dq_minus);
  std::cout << "without rotor inertia: knee velocity " << r0.qdot(kQ2R) << "\n";
  CHECK_NEAR(r0.qdot(kQ2R), 4.08, 0.05);
  CHECK_THROWS(impact(m, Q::Constant(std::nan("")), g.dq_minus));
  return minnorm_test::report();
}
