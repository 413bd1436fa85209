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
io::Json walk_summary(const WalkResult& r, double plant_total_mass);

// log.csv: every `every`-th period (every = 1: one row per ms).
void write_walk_log(const std::string& path, const WalkResult& r, int every);

// The paper's figure 5 panels: tracking error ||y|| and torque ||u|| over time.
void write_walk_plots(const std::string& path, const WalkResult& r, const std::string& title, int every);

// Stick figures (torso, stance leg, swing leg) every `period` seconds, drawn at their world x.
void write_stick_strip(const std::string& path, const rabbit::Model& m, const WalkResult& r, double period);

}  // namespace minnorm::bullet
