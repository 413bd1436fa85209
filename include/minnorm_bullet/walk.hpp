// Closed-loop walking on the Bullet plant: a controller (any (q, qdot) -> u, evaluated every 1 ms and
// held, as in the reference simulator rabbit/hybrid_sim.hpp) in the loop, step counting, fall and stall
// detection, and the metrics of simulate_rabbit (speed, ||y|| rms, torque rms / peak, periodicity, step
// times and lengths, torque smoothness), sensor and actuator noise on a controller (noisy_controller), and a
// low-pass filter on what it sees (filtered_controller). Shared by simulate_rabbit, bench_rabbit and the
// learners' evaluation walks.
#pragma once

#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <string>
#include <type_traits>
#include <vector>

#include "minnorm/clf/res_clf.hpp"
#include "minnorm/core/low_pass.hpp"
#include "minnorm/core/periodicity.hpp"
#include "minnorm/core/random.hpp"
#include "minnorm/core/statistics.hpp"
#include "minnorm/rabbit/hzd.hpp"
#include "minnorm/rabbit/walking_controller.hpp"
#include "minnorm_bullet/rabbit_plant.hpp"

namespace minnorm::bullet {

// Any WalkingController (rabbit/walking_controller.hpp) as walk's controller (a rabbit::TorqueLaw); copies of the
// function share c. A
// controller with a Workspace (act(q, qdot, ws), e.g. the learned one) is called in a workspace of each copy, so
// copies on several threads never share one and no call allocates once it is sized.
template <rabbit::WalkingController C>
rabbit::TorqueLaw as_torque_law(std::shared_ptr<C> c) {
  using Plain = std::remove_const_t<C>;
  if constexpr (requires { typename Plain::Workspace; }) {
    return [c = std::move(c), ws = typename Plain::Workspace()](const Q& q, const Q& qdot) mutable -> U {
      return c->act(q, qdot, ws);
    };
  } else {
    return [c = std::move(c)](const Q& q, const Q& qdot) -> U { return c->act(q, qdot); };
  }
}

// Sensor and actuator noise, i.i.d. normal each 1 ms period, standard deviations: on what the controller
// sees, q + N(0, sigma_q^2) on every coordinate of q (m for x, z; rad for the angles) and qdot +
// N(0, sigma_qdot^2); on what the plant gets, u + N(0, sigma_u^2), before walk's torque box. The plant's
// state, the recorded samples and the measured y and V stay exact.
struct NoiseLevel {
  double sigma_q = 0, sigma_qdot = 0, sigma_u = 0;  // rad (m), rad/s (m/s), N m
  bool noiseless() const { return sigma_q == 0 && sigma_qdot == 0 && sigma_u == 0; }
};

// The sensor noise on (q, qdot): 7 normals for q, then 7 for qdot, drawn whatever the levels (a fixed count, so a
// level of zero does not shift the later draws).
inline void add_sensor_noise(const NoiseLevel& n, Q& q, Q& qdot, Rng& rng) {
  for (int i = 0; i < 7; ++i) q(i) += n.sigma_q * standard_normal(rng);
  for (int i = 0; i < 7; ++i) qdot(i) += n.sigma_qdot * standard_normal(rng);
}
// The actuator noise on u: 4 normals.
inline void add_actuator_noise(const NoiseLevel& n, U& u, Rng& rng) {
  for (int i = 0; i < 4; ++i) u(i) += n.sigma_u * standard_normal(rng);
}

// A controller seen through the noise: u = inner(q + n_q, qdot + n_qdot) + n_u, drawing 18 normals a period
// from its own generator seeded with `seed` (copies of the function share it); the same seed gives the same
// walk. Noiseless: inner itself, so the walk is the noise-free one bit for bit.
inline rabbit::TorqueLaw noisy_controller(rabbit::TorqueLaw inner, const NoiseLevel& n, std::uint64_t seed) {
  if (n.noiseless()) return inner;
  auto rng = std::make_shared<Rng>(seed);
  return [inner = std::move(inner), n, rng](const Q& q, const Q& qdot) {
    Q qn = q, vn = qdot;
    add_sensor_noise(n, qn, vn, *rng);
    U u = inner(qn, vn);
    add_actuator_noise(n, u, *rng);
    return u;
  };
}

// A controller behind a low-pass filter on what it sees: u = inner(LP(q), LP(qdot)), first order at cutoff_hz,
// one sample per call (walk calls it once per 1 ms period; low_pass.hpp). Put it inside noisy_controller so that it
// filters the sensor noise: noisy_controller(filtered_controller(c, 30), n, seed). Copies of the function share
// the filter's state, so it is one walk's. 0 Hz: inner itself. Why: a 1 kHz controller passes white sensor noise
// straight into the torque (under 2e-2 rad/s on qdot, 40% of the learned torque's power was above 50 Hz); the
// price is lag, and too low a cut-off falls (docs/beyond_the_paper.md has the sweep).
inline rabbit::TorqueLaw filtered_controller(rabbit::TorqueLaw inner, double cutoff_hz,
                                             double period = RabbitPlant::dt) {
  if (cutoff_hz == 0) return inner;
  struct Filters {
    LowPass<7> q, qdot;
  };
  auto f = std::make_shared<Filters>(Filters{LowPass<7>(cutoff_hz, period), LowPass<7>(cutoff_hz, period)});
  return [inner = std::move(inner), f](const Q& q, const Q& qdot) { return inner(f->q(q), f->qdot(qdot)); };
}

struct WalkConfig {
  int max_steps = 100;      // stop after this many touchdowns
  double max_time = 0;      // s; 0: 1 s per requested step
  double stall_time = 1.5;  // no touchdown for this long counts as a fall ("stalled"); the gait's step is 0.43 s
  double torque_limit = 0;  // > 0: clip u to +-limit before the plant (laws that already bound u are unchanged)
  // Periodicity is measured on the state this many control periods after each touchdown: Bullet spreads
  // an impact over the first one or two periods (a speculative contact, then the rest of the impulse),
  // so the state at the touchdown itself is mid-impact.
  int post_impact_periods = 3;
  // Poincare section for the periodicity that does not depend on the 1 ms clock: the state when the
  // swing toe descends through this height late in the step (tau > 0.5), linearly interpolated between
  // the two 1 ms samples that bracket the crossing. Both samples are in flight, before any contact, so
  // nothing of the impact is mixed in; the crossing is about 25 ms before touchdown at the gait's toe
  // speed (0.76 m/s). Linear interpolation moves the section state by under 1e-4 (checked against a
  // cubic through four samples).
  double section_toe_height = 0.02;  // m
  bool record = true;                // keep one WalkSample per period (for logs and plots)
  // Precursors of a fall (WalkResult::fall_cause). Contacts are ignored for this many periods after a
  // touchdown and after the start (the old stance toe is still leaving the ground, the new one settling).
  int contact_grace_periods = 20;
  int lift_periods = 2;       // the stance toe off the ground this many periods in a row counts as lifted
  double cause_window = 0.5;  // s before the fall in which a precursor counts (about one step)
  double torque_cut_hz = 50;  // WalkResult::torque_power_above: the share of the torque's power above this
};

// Why a walk fell, most specific first: the first precursor in the cause window (the stance toe lifted off
// the ground: Bullet's toe cannot pull, where the pinned reference model's force goes negative (first_pull_time
// of rabbit/hybrid_sim.hpp); or
// the swing toe scuffed the ground without it counting as a step), else the fall condition that ended it.
enum class FallCause { none, stance_toe_lifted, swing_toe_scuffed, torso_angle, hip_low, knee_angle, stalled, other };
const char* fall_cause_name(FallCause c);
inline constexpr int fall_cause_count = 8;

struct WalkSample {
  double t = 0, x_world = 0;  // start of the period; hip x in the world
  Q q = Q::Zero(), qdot = Q::Zero();
  rabbit::Vec4 y = rabbit::Vec4::Zero();
  U u = U::Zero();
  double V = 0, tau = 0;
  double stance_fz = 0, stance_fx = 0;  // ground force on the stance toe over the period
  int step = 0;
};

struct WalkResult {
  int steps_walked = 0;
  bool fell = false;
  double fall_time = std::numeric_limits<double>::quiet_NaN();
  std::string fall_reason;
  FallCause fall_cause = FallCause::none;
  // Starts of the precursor events (sim time from the walk's start), over the whole walk.
  std::vector<double> stance_lift_times, scuff_times;
  double sim_seconds = 0, wall_seconds = 0;
  double distance = 0, mean_speed = 0;  // hip x travelled; distance / sim time
  double tracking_error_rms = 0;        // sqrt(mean ||y||^2) over periods, rad
  double torque_rms = 0;                // sqrt(mean ||u||^2 / 4) over periods (rms over joints too), N m
  double torque_peak = 0;               // max |u_i|
  double min_stance_fz = std::numeric_limits<double>::infinity();  // between impacts, N
  double max_friction_ratio = 0;                                   // max |Fx / Fz| on the stance toe between impacts
  std::vector<double> step_times;                                  // touchdown times
  // Raw figure: ||(q, qdot)_k - (q, qdot)_{k-1}|| of the 1 ms sample post_impact_periods after touchdown.
  // The sample falls 3.0 to 4.0 ms after the impact depending on where the impact lands in the 1 ms
  // clock, and right after an impact the legs accelerate at about 170 rad/s^2 (norm), so this figure
  // is mostly that timing jitter (about 0.17 per ms of difference between consecutive steps), not a
  // change of the gait.
  std::vector<double> post_impact_change;
  // Poincare-section figure: the same norm between consecutive steps' states on the pre-impact section
  // (WalkConfig::section_toe_height), one entry per step from the second section crossing on.
  std::vector<double> pre_impact_change;
  // The same section's change to two steps back, ||x_k - x_{k-2}||, one entry per crossing from the third on:
  // beside pre_impact_change it tells period one from period two (core/periodicity.hpp).
  std::vector<double> pre_impact_change2;
  // One entry per step walked: its time (from the walk's start or the previous touchdown to its touchdown),
  // and its length (the new stance toe's world x at touchdown minus the previous stance toe's).
  std::vector<double> step_durations, step_lengths;
  // Smoothness of the applied torque (after the box), per physical joint (the labels swap at touchdown):
  // the mean over periods and the four joints of |u_k - u_{k-1}|, N m per 1 ms period; and the share of
  // the torque's power above torque_cut_hz (WalkConfig's), each joint's mean removed, summed over the
  // joints (core/spectrum.hpp). NaN with fewer than two periods.
  double torque_change_mean = std::numeric_limits<double>::quiet_NaN();
  double torque_power_above = std::numeric_limits<double>::quiet_NaN();
  double torque_cut_hz = 50;
  std::vector<WalkSample> samples;
  // Last entries of post_impact_change: the periodicity reached (inf if fewer than n steps).
  double final_post_impact_change(int n = 5) const;
  // Max of the last n entries of pre_impact_change (inf if fewer than n).
  double final_pre_impact_change(int n = 5) const;
  // Quantile p in [0, 1] of pre_impact_change after the first `skip` entries (the transient from the
  // start); inf if none are left. lag = 2: of pre_impact_change2 over the same crossings (after the first
  // skip + 1).
  double pre_impact_change_quantile(double p, int skip = 20, int lag = 1) const;
  // Period one, two or neither from the lag-1 and lag-2 changes over those crossings (unknown if fewer
  // than 4 are left), with tolerance tol on the section's change (core/periodicity.hpp).
  PeriodCheck period(int skip = 20, double tol = 0.01) const;
  Spread step_time_spread() const { return spread(step_durations); }
  Spread step_length_spread() const { return spread(step_lengths); }
};

// Walks from the plant's current state. `clf` and `gait` only measure (y, V); the controller decides.
WalkResult walk(RabbitPlant& plant, const rabbit::TorqueLaw& control, const rabbit::Gait& gait, const ResClf<4>& clf,
                const WalkConfig& cfg = {}, const std::function<void(const WalkSample&)>& on_sample = {});

}  // namespace minnorm::bullet
