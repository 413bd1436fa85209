// Closed-loop walking on the Bullet plant and its metrics (minnorm_bullet/walk.hpp).
#include "minnorm_bullet/walk.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "minnorm/core/require.hpp"
#include "minnorm/core/spectrum.hpp"
#include "minnorm/rabbit/planar_dynamics.hpp"

namespace minnorm::bullet {
namespace {
double max_of_last(const std::vector<double>& v, int n) {
  if (n < 1 || static_cast<int>(v.size()) < n) return std::numeric_limits<double>::infinity();
  return *std::max_element(v.end() - n, v.end());
}
FallCause condition_cause(const std::string& reason) {
  if (reason.rfind("torso", 0) == 0) return FallCause::torso_angle;
  if (reason.rfind("hip", 0) == 0) return FallCause::hip_low;
  if (reason.rfind("knee", 0) == 0) return FallCause::knee_angle;
  if (reason.rfind("stalled", 0) == 0) return FallCause::stalled;
  return FallCause::other;
}

// The first precursor within `window` before the fall at t_fall, else the condition.
FallCause classify_fall(const WalkResult& r, double t_fall, double window) {
  const auto first_in = [&](const std::vector<double>& v) {
    for (double t : v)
      if (t >= t_fall - window) return t;
    return std::numeric_limits<double>::infinity();
  };
  const double lift = first_in(r.stance_lift_times), scuff = first_in(r.scuff_times);
  if (std::isfinite(lift) || std::isfinite(scuff))
    return lift <= scuff ? FallCause::stance_toe_lifted : FallCause::swing_toe_scuffed;
  return condition_cause(r.fall_reason);
}
}  // namespace

const char* fall_cause_name(FallCause c) {
  switch (c) {
    case FallCause::none:
      return "none";
    case FallCause::stance_toe_lifted:
      return "stance toe lifted";
    case FallCause::swing_toe_scuffed:
      return "swing toe scuffed";
    case FallCause::torso_angle:
      return "torso angle";
    case FallCause::hip_low:
      return "hip low";
    case FallCause::knee_angle:
      return "knee angle";
    case FallCause::stalled:
      return "stalled";
    case FallCause::other:
      return "other";
  }
  return "other";
}

double WalkResult::final_post_impact_change(int n) const { return max_of_last(post_impact_change, n); }
double WalkResult::final_pre_impact_change(int n) const { return max_of_last(pre_impact_change, n); }

namespace {
// The lag-1 or lag-2 section changes of the crossings after the first skip + 1 (entry i of the lag-l
// sequence belongs to crossing i + l).
std::vector<double> section_changes(const WalkResult& r, int skip, int lag) {
  MINNORM_REQUIRE(skip >= 0 && (lag == 1 || lag == 2), "section changes: skip ", skip, ", lag ", lag);
  const std::vector<double>& c = lag == 1 ? r.pre_impact_change : r.pre_impact_change2;
  const int from = std::max(0, skip + 1 - lag);
  if (static_cast<int>(c.size()) <= from) return {};
  return {c.begin() + from, c.end()};
}
}  // namespace

double WalkResult::pre_impact_change_quantile(double p, int skip, int lag) const {
  MINNORM_REQUIRE(p >= 0 && p <= 1 && skip >= 0, "pre_impact_change_quantile: p ", p, ", skip ", skip);
  std::vector<double> v = section_changes(*this, skip, lag);
  if (v.empty()) return std::numeric_limits<double>::infinity();
  std::sort(v.begin(), v.end());
  return v[static_cast<size_t>(std::lround(p * static_cast<double>(v.size() - 1)))];
}

PeriodCheck WalkResult::period(int skip, double tol) const {
  return classify_period(section_changes(*this, skip, 1), section_changes(*this, skip, 2), tol);
}

WalkResult walk(RabbitPlant& plant, const rabbit::TorqueLaw& control, const rabbit::Gait& gait, const ResClf<4>& clf,
                const WalkConfig& cfg, const std::function<void(const WalkSample&)>& on_sample) {
  MINNORM_REQUIRE(cfg.max_steps >= 0 && cfg.stall_time > 0 && cfg.torque_limit >= 0 && cfg.post_impact_periods >= 1 &&
                      cfg.section_toe_height > 0 && cfg.contact_grace_periods >= 0 && cfg.lift_periods >= 1 &&
                      cfg.cause_window >= 0 && cfg.torque_cut_hz > 0,
                  "walk: max_steps ", cfg.max_steps, ", stall_time ", cfg.stall_time, ", torque_limit ",
                  cfg.torque_limit, ", post_impact_periods ", cfg.post_impact_periods, ", section_toe_height ",
                  cfg.section_toe_height, ", contact_grace_periods ", cfg.contact_grace_periods, ", lift_periods ",
                  cfg.lift_periods, ", cause_window ", cfg.cause_window, ", torque_cut_hz ", cfg.torque_cut_hz);
  const auto wall0 = std::chrono::steady_clock::now();
  WalkResult r;
  const double max_time = cfg.max_time > 0 ? cfg.max_time : 1.0 * std::max(cfg.max_steps, 1);
  const double t0 = plant.time(), x0 = plant.hip_x_world();
  double sum_u2 = 0, sum_y2 = 0, last_step_t = t0, stance_x = plant.stance_origin_x();
  std::vector<std::vector<double>> torque(4);  // applied torque per physical joint: right hip, knee, left hip, knee
  long n = 0;
  int since_step = -1;          // periods since the last touchdown (-1: none yet)
  int since_contact_reset = 0;  // periods since the start or the last touchdown (for the fall precursors)
  int off_run = 0;              // consecutive periods with the stance toe off the ground
  bool swing_touching = false;  // the swing toe touched in the previous period (a scuff starts on a rising edge)
  bool have_prev = false;
  Q q_prev = Q::Zero(), v_prev = Q::Zero();
  // Pre-impact Poincare section (WalkConfig::section_toe_height): at most one crossing per step.
  using State = Eigen::Matrix<double, 14, 1>;
  bool section_done = false;
  int sections = 0;
  State section_prev = State::Zero(), section_prev2 = State::Zero();
  const auto swing_toe_z = [&](const Q& q) { return rabbit::toe_position(plant.model(), q, rabbit::Leg::left)(1); };
  while (r.steps_walked < cfg.max_steps && plant.time() - t0 < max_time - 0.5 * RabbitPlant::dt) {
    WalkSample s;
    s.t = plant.time();
    s.x_world = plant.hip_x_world();
    s.q = plant.q();
    s.qdot = plant.qdot();
    s.step = r.steps_walked;
    U u = control(s.q, s.qdot);
    MINNORM_CHECK_FINITE(u, "walk: controller output at t = ", s.t);
    if (cfg.torque_limit > 0) u = u.cwiseMax(-cfg.torque_limit).cwiseMin(cfg.torque_limit);
    s.u = u;
    const int right = plant.stance_is_physical_right() ? 0 : 2;  // where the physical right leg's torques are
    for (int i = 0; i < 4; ++i) torque[static_cast<size_t>(i)].push_back(u((right + i) % 4));
    const rabbit::Outputs o = rabbit::outputs(gait, s.q, s.qdot);
    s.y = o.y;
    s.tau = o.tau;
    s.V = clf.value(o.eta());
    sum_u2 += u.squaredNorm();
    sum_y2 += o.y.squaredNorm();
    r.torque_peak = std::max(r.torque_peak, u.cwiseAbs().maxCoeff());
    ++n;

    const StepEvent ev = plant.step(u);
    const ContactForce f = plant.stance_force();
    s.stance_fx = f.force(0);
    s.stance_fz = f.force(1);
    // Stance-force statistics between impacts (the impulse itself is not a stance force).
    if (!ev.stepped && since_step != 0 && since_step + 1 >= cfg.post_impact_periods) {
      r.min_stance_fz = std::min(r.min_stance_fz, f.force(1));
      if (f.force(1) > 0) r.max_friction_ratio = std::max(r.max_friction_ratio, std::abs(f.force(0) / f.force(1)));
    }
    if (cfg.record) r.samples.push_back(s);
    if (on_sample) on_sample(s);

    // Fall precursors, outside the grace periods after the start and each touchdown.
    ++since_contact_reset;
    if (!ev.stepped && since_contact_reset > cfg.contact_grace_periods) {
      off_run = f.touching ? 0 : off_run + 1;
      if (off_run == cfg.lift_periods)
        r.stance_lift_times.push_back(plant.time() - t0 - cfg.lift_periods * RabbitPlant::dt);
      const bool touch = plant.swing_force().touching;
      if (touch && !swing_touching) r.scuff_times.push_back(plant.time() - t0 - RabbitPlant::dt);
      swing_touching = touch;
    } else {
      off_run = 0;
      swing_touching = false;
    }

    // The swing toe descends through the section height within this period (no touchdown in it, so
    // both ends carry the same labels): interpolate the state linearly to the crossing.
    if (!ev.stepped && !section_done && plant.tau() > 0.5) {
      const double z0 = swing_toe_z(s.q), z1 = swing_toe_z(plant.q()), h = cfg.section_toe_height;
      if (z0 > h && z1 <= h) {
        const double w = (z0 - h) / (z0 - z1);
        State x;
        x.head<7>() = (1 - w) * s.q + w * plant.q();
        x.tail<7>() = (1 - w) * s.qdot + w * plant.qdot();
        if (sections >= 1) r.pre_impact_change.push_back((x - section_prev).norm());
        if (sections >= 2) r.pre_impact_change2.push_back((x - section_prev2).norm());
        section_prev2 = section_prev;
        section_prev = x;
        ++sections;
        section_done = true;
      }
    }

    if (ev.stepped) {
      since_contact_reset = 0;
      ++r.steps_walked;
      r.step_times.push_back(plant.time());
      r.step_durations.push_back(plant.time() - last_step_t);
      r.step_lengths.push_back(plant.stance_origin_x() - stance_x);
      stance_x = plant.stance_origin_x();
      last_step_t = plant.time();
      since_step = 0;
      section_done = false;
    } else if (since_step >= 0) {
      ++since_step;
    }
    if (since_step == cfg.post_impact_periods) {
      if (have_prev)
        r.post_impact_change.push_back(
            std::sqrt((plant.q() - q_prev).squaredNorm() + (plant.qdot() - v_prev).squaredNorm()));
      q_prev = plant.q();
      v_prev = plant.qdot();
      have_prev = true;
    }
    if (ev.fell || plant.time() - last_step_t > cfg.stall_time) {
      r.fell = true;
      r.fall_time = plant.time() - t0;
      r.fall_reason = ev.fell ? plant.fall_reason() : "stalled: no step for " + std::to_string(cfg.stall_time) + " s";
      r.fall_cause = classify_fall(r, r.fall_time, cfg.cause_window);
      break;
    }
  }
  r.sim_seconds = plant.time() - t0;
  r.distance = plant.hip_x_world() - x0;
  r.mean_speed = r.sim_seconds > 0 ? r.distance / r.sim_seconds : 0;
  r.torque_rms = n > 0 ? std::sqrt(sum_u2 / (4.0 * n)) : 0;
  r.tracking_error_rms = n > 0 ? std::sqrt(sum_y2 / n) : 0;
  r.torque_cut_hz = cfg.torque_cut_hz;
  if (n >= 2) {
    double sum_du = 0;
    for (const std::vector<double>& v : torque)
      for (size_t k = 1; k < v.size(); ++k) sum_du += std::abs(v[k] - v[k - 1]);
    r.torque_change_mean = sum_du / (4.0 * static_cast<double>(n - 1));
    r.torque_power_above = power_share_above(torque, RabbitPlant::dt, cfg.torque_cut_hz);
  }
  r.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  return r;
}

}  // namespace minnorm::bullet
