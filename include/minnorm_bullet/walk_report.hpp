// Files describing one walk (walk.hpp): summary.json, log.csv (decimated), the paper's figure 5 panels
// (||y|| and ||u|| over time) as SVG, and a stick-figure strip of the walk. Also a perturbed start
// that keeps the stance toe on the ground, for evaluating from states near the gait (FACTS 6).
#pragma once

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>

#include "minnorm/core/random.hpp"
#include "minnorm/io/csv.hpp"
#include "minnorm/io/json.hpp"
#include "minnorm/io/svg.hpp"
#include "minnorm/rabbit/planar_dynamics.hpp"
#include "minnorm_bullet/walk.hpp"

namespace minnorm::bullet {

// The gait's start with joint angles perturbed by N(0, sq^2) and velocities by N(0, sv^2); then the hip
// is moved so the stance toe is on the ground (x = 0) and the velocity is projected so it does not move.
void perturbed_start(const rabbit::Model& m, const rabbit::Gait& g, std::uint64_t seed, double sq, double sv, Q& q,
                     Q& qdot);

// summary.json fields of simulate_rabbit; callers add their own keys to the returned object.
// Periodicity (walk.hpp), all in the norm ||(q, qdot)_k - (q, qdot)_{k-1}|| over the 14 coordinates:
//   final_post_impact_change  max over the last 5 steps of the raw figure, the 1 ms sample 3 periods
//                             after touchdown. Mostly the jitter of that sample against the impact
//                             instant (it falls 3.0 to 4.0 ms after the impact), not a change of the gait.
//   final_pre_impact_change   max over the last 5 steps on the Poincare section (the state when the swing
//                             toe descends through 2 cm, interpolated between the two bracketing samples).
//   pre_impact_change_median, _p90, _max   the same section figure over all steps after the first 20.
// A figure that cannot be formed (too few steps) is null.
io::Json walk_summary(const WalkResult& r, double plant_total_mass);

// log.csv: every `every`-th period (every = 1: one row per ms).
void write_walk_log(const std::string& path, const WalkResult& r, int every);

// The paper's figure 5 panels: tracking error ||y|| and torque ||u|| over time.
void write_walk_plots(const std::string& path, const WalkResult& r, const std::string& title, int every);

// Stick figures (torso, stance leg, swing leg) every `period` seconds, drawn at their world x.
void write_stick_strip(const std::string& path, const rabbit::Model& m, const WalkResult& r, double period);

}  // namespace minnorm::bullet
