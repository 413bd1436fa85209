// Closed-loop walking on the Bullet plant: a controller (any (q, qdot) -> u, evaluated every 1 ms and
// held, as in the reference simulator rabbit/hybrid_sim.hpp) in the loop, step counting, fall and stall
// detection, and the metrics of simulate_rabbit (speed, ||y|| rms, torque rms / peak, periodicity).
// Shared by simulate_rabbit, bench_rabbit and the learners' evaluation walks.
#pragma once

#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "minnorm/clf/res_clf.hpp"
#include "minnorm/rabbit/hzd.hpp"
#include "minnorm_bullet/rabbit_plant.hpp"

namespace minnorm::bullet {

using WalkController = std::function<U(const Q& q, const Q& qdot)>;

struct WalkConfig {
  int max_steps = 100;       // stop after this many touchdowns
  double max_time = 0;       // s; 0: 1 s per requested step
  double stall_time = 1.5;   // no touchdown for this long counts as a fall ("stalled"); the gait's step is 0.43 s
  double torque_limit = 0;   // > 0: clip u to +-limit before the plant (laws that already bound u are unchanged)
  // Periodicity is measured on the state this many control periods after each touchdown: Bullet spreads
  // an impact over the first one or two periods (a speculative contact, then the rest of the impulse),
  // so the state at the touchdown itself is mid-impact.
  int post_impact_periods = 3;
  bool record = true;        // keep one WalkSample per period (for logs and plots)
};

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
  double sim_seconds = 0, wall_seconds = 0;
  double distance = 0, mean_speed = 0;  // hip x travelled; distance / sim time
  double tracking_error_rms = 0;        // sqrt(mean ||y||^2) over periods, rad
  double torque_rms = 0;                // sqrt(mean ||u||^2 / 4) over periods (FACTS 2), N m
  double torque_peak = 0;               // max |u_i|
  double min_stance_fz = std::numeric_limits<double>::infinity();  // between impacts, N
  double max_friction_ratio = 0;        // max |Fx / Fz| on the stance toe between impacts
  std::vector<double> step_times;       // touchdown times
  std::vector<double> post_impact_change;  // ||(q, qdot)_k - (q, qdot)_{k-1}|| at post_impact_periods after touchdown
  std::vector<WalkSample> samples;
  // Last entries of post_impact_change: the periodicity reached (inf if fewer than n steps).
  double final_post_impact_change(int n = 5) const;
};

// Walks from the plant's current state. `clf` and `gait` only measure (y, V); the controller decides.
WalkResult walk(RabbitPlant& plant, const WalkController& control, const rabbit::Gait& gait, const ResClf<4>& clf,
                const WalkConfig& cfg = {}, const std::function<void(const WalkSample&)>& on_sample = {});

}  // namespace minnorm::bullet
