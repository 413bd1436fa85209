// Files describing one walk (walk.hpp): summary.json, log.csv (decimated), the paper's figure 5 panels
// (||y|| and ||u|| over time) as SVG, and a stick-figure strip of the walk. (Perturbed starts near the gait
// are in minnorm_bullet/perturbed_start.hpp.)
#pragma once

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>

#include "minnorm/core/random.hpp"
#include "minnorm/io/csv.hpp"
#include "minnorm/io/json.hpp"
#include "minnorm/io/svg.hpp"
#include "minnorm/rabbit/hybrid_sim.hpp"
#include "minnorm/rabbit/planar_dynamics.hpp"
#include "minnorm_bullet/walk.hpp"

namespace minnorm::experiments {

// summary.json fields of simulate_rabbit; callers add their own keys to the returned object.
// Periodicity (walk.hpp), all in the norm ||(q, qdot)_k - (q, qdot)_{k-1}|| over the 14 coordinates:
//   final_post_impact_change  max over the last 5 steps of the raw figure, the 1 ms sample 3 periods
//                             after touchdown. Mostly the jitter of that sample against the impact
//                             instant (it falls 3.0 to 4.0 ms after the impact), not a change of the gait.
//   final_pre_impact_change   max over the last 5 steps on the Poincare section (the state when the swing
//                             toe descends through 2 cm, interpolated between the two bracketing samples).
//   pre_impact_change_median, _p90, _max   the same section figure over all steps after the first 20.
// A figure that cannot be formed (too few steps) is null.
// What a walk came to: steps, the fall (time, reason, cause), speed, tracking and torque, simulated time,
// and the gait metrics (gait_metrics_json).
io::Json walk_outcome(const bullet::WalkResult& r, const rabbit::GaitDesign& design);
io::Json walk_summary(const bullet::WalkResult& r, double plant_total_mass, const rabbit::GaitDesign& design);

// The gait metrics of a walk, set on j:
//   design_speed, design_step_length, design_step_time   the gait's (rabbit::gait_design)
//   speed_ratio                       mean_speed / design_speed
//   step_time_*, step_length_*        mean, min, q1, median, q3, max over the steps walked (s, m)
//   pre_impact_change_median          median change of the Poincare-section state to the step before, and
//   pre_impact_change2_median         to two steps before, over the steps after the first 20
//   period                            "one", "two", "neither" or "unknown" from those (tolerance 0.01;
//                                     unknown with fewer than 4 steps after the first 20)
//   torque_change_mean                mean |u_k - u_{k-1}| over 1 ms periods and joints, N m
//   torque_power_above_<cut>hz        share of the torque's power above the cut (50 Hz: _above_50hz)
void gait_metrics_json(io::Json& j, const bullet::WalkResult& r, const rabbit::GaitDesign& design);
// One line for the console: speed against the design, steps, periodicity, torque smoothness.
std::string gait_metrics_line(const bullet::WalkResult& r, const rabbit::GaitDesign& design);

// log.csv: every `every`-th period (every = 1: one row per ms).
void write_walk_log(const std::string& path, const bullet::WalkResult& r, int every);

// The paper's figure 5 panels: tracking error ||y|| and torque ||u|| over time.
void write_walk_plots(const std::string& path, const bullet::WalkResult& r, const std::string& title, int every);

// Stick figures (torso, stance leg, swing leg) every `period` seconds, drawn at their world x.
void write_stick_strip(const std::string& path, const rabbit::Model& m, const bullet::WalkResult& r, double period);

// An animated stick figure of the walk as one self-contained SVG (SMIL: each frame a group shown for 1/fps s,
// looping; plays in any browser, no script). The view follows the hip; the ground carries a tick every 0.25 m
// so the forward motion shows; the physical legs keep their colours across steps. Frames at `fps` from sim
// time t0 for `seconds` (clipped to the walk). still_frame >= 0 writes that frame alone, not animated (what
// rsvg-convert, which does not play SMIL, can render for a look).
struct WalkAnimation {
  double fps = 25, t0 = 0, seconds = 4;
  int still_frame = -1;
  std::string title;
};
void write_walk_animation(const std::string& path, const rabbit::Model& m, const bullet::WalkResult& r,
                          const WalkAnimation& a = {});

}  // namespace minnorm::experiments
