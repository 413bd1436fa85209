// Reference hybrid simulator, quick runs (rows of the reference table, rabbit/hybrid_sim.hpp): the nominal min-norm law
// on the nominal plant walks 20 steps, settles (post-impact change shrinking below 1e-3) at about 0.798 m/s with torque
// rms 21.5 N m; the same law on the x2 plant falls within a few steps; the true-model law on the x2 plant walks with
// twice the torque. The full 50-step table is in hybrid_sim_table_test (slow).
// The gait's design step, time and speed (gait_design).
#include "minnorm/rabbit/hybrid_sim.hpp"
#include "check.hpp"
#include "minnorm/rabbit/controllers.hpp"

using namespace minnorm::rabbit;

namespace {
HybridSimResult run(double c, double p, Law law, int steps) {
  const Gait g = published_gait();
  ControllerConfig cc;
  cc.law = law;
  const RabbitController ctl(default_model(c), g, cc);
  HybridSimConfig sc;
  sc.max_steps = steps;
  return simulate_hybrid(
      default_model(p), g, [&](const Q& q, const Q& v) { return ctl.act(q, v); }, g.q0, g.dq0, sc);
}
void print(const char* name, const HybridSimResult& r) {
  std::cout << name << ": steps " << r.steps << (r.fell ? " FELL at " : " ") << (r.fell ? r.fall_time : r.time)
            << " s, speed " << r.mean_speed << ", torque rms " << r.torque_rms << " peak " << r.torque_peak
            << ", ||y|| rms " << r.y_rms << ", min Fz " << r.min_stance_fz << ", last change "
            << (r.records.empty() ? 0.0 : r.records.back().state_change) << "\n";
}
}  // namespace

int main() {
  const HybridSimResult a11 = run(1, 1, Law::min_norm_u, 20);
  print("(a) (1,1)", a11);
  CHECK(!a11.fell);
  CHECK(a11.steps == 20);
  CHECK_NEAR(a11.mean_speed, 0.798, 0.015);
  CHECK_NEAR(a11.torque_rms, 21.5, 1.0);  // 20.9 over 20 steps; 21.5 over 50 (hybrid_sim_table_test)
  CHECK_NEAR(a11.torque_peak, 57.6, 1.0);
  CHECK_NEAR(a11.y_rms, 0.031, 0.003);
  CHECK(a11.min_stance_fz > 100.0);
  CHECK(a11.invalid_impacts == 0);
  CHECK(a11.records.back().state_change < 1e-3);
  CHECK(a11.records.back().state_change < a11.records[5].state_change);
  // Step length about 0.345 m, step time about 0.43 s on the converged gait.
  CHECK_NEAR(a11.records.back().step_length, 0.345, 0.01);
  CHECK_NEAR(a11.records.back().t - a11.records[a11.records.size() - 2].t, 0.43, 0.02);

  const HybridSimResult a12 = run(1, 2, Law::min_norm_u, 20);
  print("(a) (1,2)", a12);
  CHECK(a12.fell);
  CHECK(a12.steps <= 5);
  CHECK(a12.fall_time < 2.0);
  CHECK(a12.steps_before_pull == 2);

  const HybridSimResult a22 = run(2, 2, Law::min_norm_u, 5);
  print("(a) (2,2)", a22);
  CHECK(!a22.fell);
  const HybridSimResult a11_5 = run(1, 1, Law::min_norm_u, 5);
  CHECK_NEAR(a22.torque_rms, 2.0 * a11_5.torque_rms, 1e-6 * a11_5.torque_rms);
  CHECK_NEAR(a22.mean_speed, a11_5.mean_speed, 1e-9);

  // The gait's design: the published orbit's 0.361 m step over the 0.482 s of law (a)'s first step from the
  // published start; the same on the x2 model (uniform mass scaling leaves the zero dynamics as they are).
  const GaitDesign d = gait_design(default_model(1), published_gait());
  std::cout << "design: step " << d.step_length << " m in " << d.step_time << " s, " << d.speed << " m/s\n";
  CHECK_NEAR(d.step_length, 0.3609, 1e-4);
  CHECK_NEAR(d.step_time, 0.482, 2e-3);
  CHECK_NEAR(d.speed, d.step_length / d.step_time, 1e-12);
  CHECK_NEAR(d.speed, 0.75, 5e-3);
  CHECK_NEAR(gait_design(default_model(2), published_gait()).step_time, d.step_time, 1e-9);
  return minnorm_test::report();
}
