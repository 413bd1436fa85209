// label: slow
// Long walks on the Bullet plant against the reference table (an independent numpy simulation made for this
// project) and the Eigen reference simulator (rabbit/hybrid_sim.hpp):
// 100 steps with the nominal law on the x1 plant and with the true-model law on the x2 plant, torque rms
// within 20% of the reference's; and on the x2 plant with the nominal model, each law falls after about
// as many steps as in the reference simulation (2, 5, 10 to 11). The nominal x1 walk settles to a
// periodic gait: its state on the pre-impact Poincare section (walk.hpp) changes by less than 1e-2 from
// step to step over the last 5 steps and on 90% of the steps after the first 20.
#include <cstdio>

#include "check.hpp"
#include "minnorm/rabbit/controllers.hpp"
#include "minnorm/rabbit/hybrid_sim.hpp"
#include "minnorm_bullet/walk.hpp"

using namespace minnorm;
using rabbit::Q;

namespace {
bullet::WalkResult bullet_walk(double ctrl_scale, double plant_scale, rabbit::Law law, int steps) {
  const rabbit::Gait gait = rabbit::published_gait();
  rabbit::ControllerConfig cc;
  cc.law = law;
  cc.torque_limit = 150;
  const rabbit::RabbitController ctrl(rabbit::default_model(ctrl_scale), gait, cc);
  bullet::RabbitPlant plant(rabbit::default_model(plant_scale));
  plant.set_state(gait.q0, gait.dq0);
  bullet::WalkConfig wc;
  wc.max_steps = steps;
  wc.record = false;
  return bullet::walk(
      plant, [&](const Q& q, const Q& v) { return ctrl.act(q, v); }, gait, ctrl.clf(), wc);
}

void walks_100_steps(double ctrl_scale, double plant_scale, double ref_torque_rms, bool check_periodic) {
  const auto r = bullet_walk(ctrl_scale, plant_scale, rabbit::Law::min_norm_u, 100);
  CHECK_MSG(!r.fell && r.steps_walked == 100, "(c, p) = (" << ctrl_scale << ", " << plant_scale
                                                           << "): " << r.steps_walked << " steps, " << r.fall_reason);
  CHECK_MSG(r.mean_speed > 0.70 && r.mean_speed < 0.85, "speed " << r.mean_speed);
  CHECK_MSG(std::abs(r.torque_rms - ref_torque_rms) < 0.2 * ref_torque_rms, "torque rms " << r.torque_rms);
  CHECK_MSG(r.min_stance_fz > 0, "stance toe pulled: min Fz " << r.min_stance_fz);
  if (check_periodic) {
    CHECK_MSG(r.final_pre_impact_change() < 1e-2,
              "Poincare section change over the last 5 steps " << r.final_pre_impact_change());
    CHECK_MSG(r.pre_impact_change_quantile(0.9) < 1e-2,
              "Poincare section change p90 " << r.pre_impact_change_quantile(0.9));
    // One section crossing per step: the section figure is not missing steps.
    CHECK_MSG(r.pre_impact_change.size() + 1 == static_cast<size_t>(r.steps_walked),
              r.pre_impact_change.size() << " section changes for " << r.steps_walked << " steps");
  }
  std::printf(
      "(c, p) = (%g, %g): %d steps, %.3f m/s, torque rms %.2f (reference %.1f), peak %.1f, step-to-step change "
      "(last 5): post-impact sample %.3g, Poincare section %.3g (after step 20: median %.3g, p90 %.3g, max %.3g)\n",
      ctrl_scale, plant_scale, r.steps_walked, r.mean_speed, r.torque_rms, ref_torque_rms, r.torque_peak,
      r.final_post_impact_change(), r.final_pre_impact_change(), r.pre_impact_change_quantile(0.5),
      r.pre_impact_change_quantile(0.9), r.pre_impact_change_quantile(1.0));
}

void nominal_on_heavy_plant(rabbit::Law law) {
  const auto b = bullet_walk(1.0, 2.0, law, 50);
  const rabbit::Gait gait = rabbit::published_gait();
  rabbit::ControllerConfig cc;
  cc.law = law;
  cc.torque_limit = 150;
  const rabbit::RabbitController ctrl(rabbit::default_model(1.0), gait, cc);
  const auto e = rabbit::simulate_hybrid(
      rabbit::default_model(2.0), gait, [&](const Q& q, const Q& v) { return ctrl.act(q, v); }, gait.q0, gait.dq0);
  CHECK(b.fell);
  CHECK(e.fell);
  CHECK_MSG(std::abs(b.steps_walked - e.steps) <= 2,
            rabbit::law_name(law) << ": Bullet " << b.steps_walked << " steps, reference " << e.steps);
  // Fall times agree closely; the reference's pinned toe can pull on the ground (Fz < 0), so a falling
  // robot there keeps touching down with its swing toe after its stance toe would have lifted.
  CHECK_MSG(std::abs(b.fall_time - e.fall_time) < 0.3, "fall times " << b.fall_time << " vs " << e.fall_time);
  std::printf(
      "nominal law %s on the x2 plant: Bullet falls after %d steps (%.2f s), reference after %d (%.2f s; its "
      "pinned toe first pulls at %.2f s after %d steps)\n",
      rabbit::law_name(law), b.steps_walked, b.fall_time, e.steps, e.fall_time, e.first_pull_time, e.steps_before_pull);
}
}  // namespace

int main() {
  walks_100_steps(1.0, 1.0, 21.5, true);
  walks_100_steps(2.0, 2.0, 43.0, false);
  for (auto law : {rabbit::Law::min_norm_u, rabbit::Law::min_norm_yddot, rabbit::Law::pd}) nominal_on_heavy_plant(law);
  return minnorm_test::report();
}
