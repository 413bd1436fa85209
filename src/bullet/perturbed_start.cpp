// Perturbed starts near the gait (minnorm_bullet/perturbed_start.hpp).
#include "minnorm_bullet/perturbed_start.hpp"

#include <cmath>

#include "minnorm/core/random.hpp"
#include "minnorm/core/require.hpp"
#include "minnorm/rabbit/planar_dynamics.hpp"

namespace minnorm::bullet {

PerturbedStart make_perturbed_start(const rabbit::Model& m, const rabbit::Gait& g, std::uint64_t seed,
                                    const StartPerturbation& p) {
  MINNORM_REQUIRE(p.sq >= 0 && p.sv >= 0, "make_perturbed_start: sq ", p.sq, ", sv ", p.sv, ", expected >= 0");
  PerturbedStart s;
  Rng rng(seed);
  Q& q = s.q;
  Q& qdot = s.qdot;
  q = g.q0;
  qdot = g.dq0;
  for (int i = 2; i < 7; ++i) q(i) += p.sq * standard_normal(rng);
  for (int i = 2; i < 7; ++i) qdot(i) += p.sv * standard_normal(rng);
  q.head<2>() -= rabbit::toe_position(m, q, rabbit::Leg::right);
  qdot.head<2>() -= rabbit::toe_jacobian(m, q, rabbit::Leg::right) * qdot;
  s.raw_swing_toe_z = rabbit::toe_position(m, q, rabbit::Leg::left)(1);
  if (p.lift_swing_toe && s.raw_swing_toe_z < 0) {
    // Smallest (q1L, q2L) change to z = 0: Gauss-Newton on one equation in two unknowns. The stance toe
    // does not depend on the swing leg, so the hip placement above still holds.
    const Q q_raw = q;
    for (int it = 0; it < 50; ++it) {
      // Aim a hair above the ground (1e-9 m) so rounding cannot leave the toe below it.
      const double err = 1e-9 - rabbit::toe_position(m, q, rabbit::Leg::left)(1);
      if (std::abs(err) < 1e-12) break;
      const Eigen::Vector2d grad = rabbit::toe_jacobian(m, q, rabbit::Leg::left).row(1).segment<2>(rabbit::kQ1L);
      q.segment<2>(rabbit::kQ1L) += grad * (err / grad.squaredNorm());
    }
    s.swing_lift_angle = (q - q_raw).norm();
  }
  s.swing_toe_z = rabbit::toe_position(m, q, rabbit::Leg::left)(1);
  s.swing_toe_vz = (rabbit::toe_jacobian(m, q, rabbit::Leg::left) * qdot)(1);
  MINNORM_REQUIRE(!p.lift_swing_toe || s.swing_toe_z >= 0, "make_perturbed_start: seed ", seed,
                  ": the swing toe stays below the ground (z = ", s.swing_toe_z, ")");
  return s;
}

void perturbed_start(const rabbit::Model& m, const rabbit::Gait& g, std::uint64_t seed, double sq, double sv, Q& q,
                     Q& qdot) {
  const PerturbedStart s = make_perturbed_start(m, g, seed, {sq, sv, true});
  q = s.q;
  qdot = s.qdot;
}

}  // namespace minnorm::bullet
