// Reference hybrid simulation of RABBIT in Eigen (minnorm/rabbit/hybrid_sim.hpp): RK4 on the
// pinned-stance dynamics, bisection of the swing-toe crossing, impact map and leg swap.
#include "minnorm/rabbit/hybrid_sim.hpp"

#include <algorithm>
#include <cmath>
#include <tuple>
#include <utility>

#include "minnorm/core/require.hpp"
#include "minnorm/core/rk4.hpp"
#include "minnorm/rabbit/controllers.hpp"

namespace minnorm::rabbit {

namespace {
using State14 = Eigen::Matrix<double, 14, 1>;
// Keep the stance toe exactly at `toe0` with zero velocity by shifting the hip (J's x, z columns are I).
void pin_stance_toe(const Model& m, Q& q, Q& qdot, const Vec2& toe0) {
  q.head<2>() -= toe_position(m, q, Leg::right) - toe0;
  qdot.head<2>() -= toe_jacobian(m, q, Leg::right) * qdot;
}
}  // namespace

HybridSimResult simulate_hybrid(const Model& plant, const Gait& gait, const TorqueLaw& control, const Q& q0,
                                const Q& qdot0, const HybridSimConfig& cfg, const SampleCallback& on_sample) {
  MINNORM_REQUIRE(cfg.dt > 0.0 && cfg.max_steps >= 0 && cfg.max_time > 0.0, "simulate_hybrid: dt ", cfg.dt,
                  ", max_steps ", cfg.max_steps, ", max_time ", cfg.max_time);
  HybridSimResult res;
  Q q = q0, qdot = qdot0;
  const Vec2 toe0 = toe_position(plant, q, Leg::right);
  Vec2 toe_pin = toe0;
  double x_offset = 0.0, t = 0.0, sum_u2 = 0.0, sum_y2 = 0.0;
  const double x_start = q(kX);
  long samples = 0;
  Q q_prev_plus = q, qdot_prev_plus = qdot;
  bool have_prev = false;

  while (res.steps < cfg.max_steps && t < cfg.max_time - 0.5 * cfg.dt) {
    const U u = control(q, qdot);
    MINNORM_CHECK_FINITE(u, "simulate_hybrid: controller output at t = ", t);
    const StanceAcceleration sa = stance_dynamics(plant, q, qdot, u);
    res.min_stance_fz = std::min(res.min_stance_fz, sa.force(1));
    if (sa.force(1) < 0.0 && res.steps_before_pull < 0) {
      res.first_pull_time = t;
      res.steps_before_pull = res.steps;
    }
    if (sa.force(1) > 0.0)
      res.max_stance_friction_ratio = std::max(res.max_stance_friction_ratio, std::abs(sa.force(0) / sa.force(1)));
    if (on_sample) on_sample({t, res.steps, x_offset + q(kX), q, qdot, u, sa.force});
    sum_u2 += u.squaredNorm();
    sum_y2 += outputs(gait, q, qdot).y.squaredNorm();
    res.torque_peak = std::max(res.torque_peak, u.cwiseAbs().maxCoeff());
    ++samples;

    const auto f = [&](const State14& s) {
      State14 d;
      d.head<7>() = s.tail<7>();
      d.tail<7>() = stance_dynamics(plant, s.head<7>(), s.tail<7>(), u).qddot;
      return d;
    };
    State14 s0;
    s0.head<7>() = q;  // (not a comma initializer: GCC 12 -Warray-bounds false positive with AVX-512)
    s0.tail<7>() = qdot;
    const auto advance = [&](double h) {
      const State14 s = rk4_step(f, s0, h);
      Q qn = s.head<7>(), vn = s.tail<7>();
      pin_stance_toe(plant, qn, vn, toe_pin);
      return std::pair<Q, Q>(qn, vn);
    };
    auto [qn, vn] = advance(cfg.dt);
    double h = cfg.dt;
    const double z_swing0 = toe_position(plant, q, Leg::left)(1);
    const Vec2 swing1 = toe_position(plant, qn, Leg::left);
    const bool crossing =
        swing1(1) < 0.0 && swing1(1) < z_swing0 && cfg.touchdown.accepts(phase_tau(gait, qn), swing1(0) - toe_pin(0));
    if (crossing && cfg.locate_impact && z_swing0 > 0.0) {
      double lo = 0.0, hi = cfg.dt;  // z(lo) > 0 >= z(hi)
      for (int it = 0; it < 50; ++it) {
        const double mid = 0.5 * (lo + hi);
        const auto [qm, vm] = advance(mid);
        if (toe_position(plant, qm, Leg::left)(1) > 0.0)
          lo = mid;
        else
          hi = mid;
      }
      h = hi;
      std::tie(qn, vn) = advance(h);
    }
    t += h;
    q = qn;
    qdot = vn;
    if (!q.allFinite() || !qdot.allFinite() || q(kZ) < cfg.fall_height) {
      res.fell = true;
      res.fall_time = t;
      break;
    }
    if (crossing) {
      StepRecord rec;
      rec.t = t;
      rec.impact = impact(plant, q, qdot);
      rec.step_length = rec.impact.landing_toe(0) - toe_pin(0);
      x_offset += rec.impact.landing_toe(0);
      q = rec.impact.q;
      qdot = rec.impact.qdot;
      toe_pin = Vec2(0.0, rec.impact.landing_toe(1));
      rec.q_plus = q;
      rec.qdot_plus = qdot;
      rec.state_change = have_prev ? std::sqrt((q - q_prev_plus).squaredNorm() + (qdot - qdot_prev_plus).squaredNorm())
                                   : std::numeric_limits<double>::infinity();
      q_prev_plus = q;
      qdot_prev_plus = qdot;
      have_prev = true;
      if (!rec.impact.valid) ++res.invalid_impacts;
      res.records.push_back(rec);
      ++res.steps;
    }
  }
  res.time = t;
  res.distance = x_offset + q(kX) - x_start;
  res.mean_speed = t > 0.0 ? res.distance / t : 0.0;
  res.torque_rms = samples > 0 ? std::sqrt(sum_u2 / (4.0 * samples)) : 0.0;
  res.y_rms = samples > 0 ? std::sqrt(sum_y2 / samples) : 0.0;
  return res;
}

GaitDesign gait_design(const Model& model, const Gait& gait) {
  const RabbitController law_a(model, gait);
  HybridSimConfig cfg;
  cfg.max_steps = 1;
  cfg.max_time = 5.0;
  const HybridSimResult r = simulate_hybrid(
      model, gait, [&](const Q& q, const Q& v) { return law_a.act(q, v); }, gait.q0, gait.dq0, cfg);
  GaitDesign d;
  d.step_length = gait.q_minus(0) - gait.q0(0);
  d.step_time = r.records.empty() ? std::nan("") : r.records.front().t;
  d.speed = d.step_length / d.step_time;
  return d;
}

}  // namespace minnorm::rabbit
