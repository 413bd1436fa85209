// label: slow
// The reference table (an independent numpy simulation of the same hybrid model made for this project),
// 50 steps per row, from our Eigen hybrid simulator: (a) walks at
// (1,1) and (2,2) and falls at (1,2); (b) and (c) walk at (1,1) and fall at (1,2), (c) later than (b)
// and (b) later than (a) (reference: 2, 5, 10-11 steps; our counts of steps before the pinned toe
// first pulls are checked against them within a step or so).
#include "check.hpp"
#include "minnorm/rabbit/controllers.hpp"
#include "minnorm/rabbit/hybrid_sim.hpp"

using namespace minnorm::rabbit;

namespace {
HybridSimResult run(double c, double p, Law law, double limit = std::numeric_limits<double>::infinity()) {
  const Gait g = published_gait();
  ControllerConfig cc;
  cc.law = law;
  cc.torque_limit = limit;
  const RabbitController ctl(default_model(c), g, cc);
  HybridSimConfig sc;
  sc.max_steps = 50;
  return simulate_hybrid(
      default_model(p), g, [&](const Q& q, const Q& v) { return ctl.act(q, v); }, g.q0, g.dq0, sc);
}
void print(const char* law, double c, double p, const HybridSimResult& r) {
  std::cout << law << " (" << c << "," << p << "): steps " << r.steps;
  if (r.fell) std::cout << ", fell at " << r.fall_time << " s";
  std::cout << ", steps before the toe pulls " << r.steps_before_pull << ", speed " << r.mean_speed << ", torque rms "
            << r.torque_rms << " peak " << r.torque_peak << ", ||y|| rms " << r.y_rms << ", min Fz " << r.min_stance_fz
            << ", max |Fx/Fz| " << r.max_stance_friction_ratio << ", last change "
            << (r.records.empty() ? 0.0 : r.records.back().state_change) << "\n";
}
}  // namespace

int main() {
  struct Row {
    Law law;
    double speed, rms, peak, y_rms;
    int fall_steps_lo, fall_steps_hi;  // reference steps before the fall at (1, 2), within one
  };
  const Row rows[] = {{Law::min_norm_u, 0.798, 21.5, 57.6, 0.031, 1, 3},
                      {Law::min_norm_yddot, 0.764, 17.1, 36.1, 0.012, 4, 6},
                      {Law::pd, 0.772, 17.5, 38.7, 0.011, 9, 13}};
  for (const Row& row : rows) {
    const char* name = law_name(row.law);
    for (double s : {1.0, 2.0}) {
      const HybridSimResult r = run(s, s, row.law);
      print(name, s, s, r);
      CHECK(!r.fell && r.steps == 50);
      CHECK(r.records.back().state_change < 1e-6);
      CHECK_NEAR(r.mean_speed, row.speed, 0.005);
      CHECK_NEAR(r.torque_rms, s * row.rms, 0.05 * s * row.rms);
      CHECK_NEAR(r.torque_peak, s * row.peak, 0.05 * s * row.peak);
      CHECK_NEAR(r.y_rms, row.y_rms, 0.003);
      CHECK(r.min_stance_fz > 0.0 && r.max_stance_friction_ratio < 0.4);
    }
    const HybridSimResult r12 = run(1.0, 2.0, row.law);
    print(name, 1, 2, r12);
    CHECK(r12.fell);
    CHECK_MSG(r12.steps_before_pull >= row.fall_steps_lo && r12.steps_before_pull <= row.fall_steps_hi,
              name << ": " << r12.steps_before_pull << " steps before the toe pulls");
    // With the public code's 150 N m bound: the same at (1, 1).
    const HybridSimResult b = run(1.0, 1.0, row.law, 150.0);
    CHECK(!b.fell && b.steps == 50);
    CHECK(b.torque_peak <= 150.0);
  }
  return minnorm_test::report();
}
