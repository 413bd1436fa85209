// Perturbed starts (minnorm_bullet/perturbed_start.hpp): the stance toe is on the ground and at rest; a draw
// that puts the swing toe below the ground is lifted onto it by a small change of the swing hip and knee,
// other draws are returned unchanged; and the physics behind the lift: from a raw draw with the swing toe in
// the ground, Bullet's first 1 ms period throws the robot (a velocity jump of several rad/s whatever the
// input in the 150 N m box), from the lifted state it does not.
#include "minnorm_bullet/perturbed_start.hpp"

#include <cstdio>

#include "check.hpp"
#include "minnorm/rabbit/planar_dynamics.hpp"
#include "minnorm_bullet/rabbit_plant.hpp"

using namespace minnorm;
using rabbit::Q;
using rabbit::U;

namespace {
// Velocity jump over the first 1 ms period from (q, qdot) under a constant input u.
double first_period_jump(const rabbit::Model& m, const Q& q, const Q& v, const U& u) {
  bullet::RabbitPlant plant(m, {});
  plant.set_state(q, v);
  plant.step(u);
  return (plant.qdot() - v).norm();
}
}  // namespace

int main() {
  const rabbit::Model m = rabbit::default_model(2.0);
  const rabbit::Gait g = rabbit::published_gait();
  int lifted = 0, unchanged = 0;
  std::uint64_t below_seed = 0;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    const auto raw = bullet::make_perturbed_start(m, g, seed, {0.025, 0.1, false});
    const auto s = bullet::make_perturbed_start(m, g, seed);
    // The stance toe on the ground and at rest, in both.
    for (const auto* p : {&raw, &s}) {
      CHECK_MATRIX_NEAR(rabbit::toe_position(m, p->q, rabbit::Leg::right), Eigen::Vector2d::Zero(), 1e-12);
      CHECK_MATRIX_NEAR(rabbit::toe_jacobian(m, p->q, rabbit::Leg::right) * p->qdot, Eigen::Vector2d::Zero(), 1e-12);
    }
    CHECK_NEAR(raw.raw_swing_toe_z, s.raw_swing_toe_z, 0.0);
    CHECK(s.swing_toe_z >= 0);
    CHECK_MATRIX_NEAR(s.qdot, raw.qdot, 0.0);  // velocities stay as drawn
    if (raw.raw_swing_toe_z < 0) {
      ++lifted;
      if (below_seed == 0 || raw.raw_swing_toe_z < bullet::make_perturbed_start(m, g, below_seed).raw_swing_toe_z)
        below_seed = seed;
      CHECK_NEAR(s.swing_toe_z, 0.0, 1e-6);
      // Only the swing hip and knee moved, by about the toe's depth / 0.4 m.
      CHECK_MATRIX_NEAR(s.q.head<5>(), raw.q.head<5>(), 0.0);
      CHECK(s.swing_lift_angle > 0 && s.swing_lift_angle < 0.1);
    } else {
      ++unchanged;
      CHECK_MATRIX_NEAR(s.q, raw.q, 0.0);
      CHECK(s.swing_lift_angle == 0);
    }
    Q q, v;
    bullet::perturbed_start(m, g, seed, 0.025, 0.1, q, v);
    CHECK_MATRIX_NEAR(q, s.q, 0.0);
  }
  std::printf("seeds 1..20: %d lifted, %d unchanged; deepest draw seed %llu\n", lifted, unchanged,
              static_cast<unsigned long long>(below_seed));
  CHECK(lifted >= 3 && unchanged >= 10);  // about a third of the draws are in the ground (6 of 20 measured)

  // The deepest raw draw: every input of the box gets the same kick; the lifted state none.
  const auto raw = bullet::make_perturbed_start(m, g, below_seed, {0.025, 0.1, false});
  const auto s = bullet::make_perturbed_start(m, g, below_seed);
  for (double u : {-150.0, 0.0, 150.0}) {
    const double kick = first_period_jump(m, raw.q, raw.qdot, U::Constant(u));
    const double calm = first_period_jump(m, s.q, s.qdot, U::Constant(u));
    std::printf("u = %+.0f: first-period velocity jump %.2f rad/s from the raw draw (toe at %.4f m), %.2f lifted\n", u,
                kick, raw.raw_swing_toe_z, calm);
    CHECK(kick > 5.0);
    CHECK(calm < 1.0);
  }
  return minnorm_test::report();
}
