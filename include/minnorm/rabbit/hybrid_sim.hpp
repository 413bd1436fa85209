// Reference hybrid simulation of RABBIT in Eigen (ours; it reproduces the table of an independent numpy
// simulation of the same hybrid model made in this project, tests/rabbit/hybrid_sim_table_test.cpp):
// RK4 at dt = 1 ms with the controller's torque held over each step, the stance toe pinned
// (pinned-stance dynamics, plus a projection that removes the round-off drift of the toe),
// impact when the swing toe crosses z = 0 downward with tau > 0.9 (crossing located by bisection),
// then the impact map and leg swap; a fall when hip z < 0.4 m. The ground truth for the controllers.
#pragma once

#include <functional>
#include <limits>
#include <vector>

#include "minnorm/rabbit/hzd.hpp"
#include "minnorm/rabbit/impact.hpp"
#include "minnorm/rabbit/touchdown.hpp"
#include "minnorm/rabbit/walking_controller.hpp"

namespace minnorm::rabbit {

struct HybridSimConfig {
  double dt = 1e-3;           // control period and RK4 step, s
  int max_steps = 50;         // stop after this many impacts
  double max_time = 120.0;    // s
  double fall_height = 0.4;   // m, hip z below this is a fall
  bool locate_impact = true;  // bisect the crossing inside the step (else impact at the step's end)
  // Which ground crossings of the swing toe are impacts (touchdown.hpp); the others pass through the ground
  // and a fall is caught by the hip height, as in the reference table.
  TouchdownRule touchdown{};
};

// One sample per control period, for logs and plots.
struct HybridSample {
  double t;
  int step;        // impacts so far
  double x_world;  // hip x in the world frame
  Q q, qdot;       // plant state (stance-relative x) at the start of the period
  U u;             // torque held over the period
  Vec2 stance_force;
};

struct StepRecord {
  double t = 0.0;             // time of the impact
  Q q_plus, qdot_plus;        // post-impact state (swapped, x from the new stance toe)
  double step_length = 0.0;   // landing toe x relative to the old stance toe
  double state_change = 0.0;  // || (q+, qdot+) - previous (q+, qdot+) || (inf for the first)
  ImpactResult impact;
};

struct HybridSimResult {
  int steps = 0;
  bool fell = false;
  double fall_time = std::numeric_limits<double>::quiet_NaN();
  double time = 0.0;         // simulated seconds
  double distance = 0.0;     // hip x travelled, m
  double mean_speed = 0.0;   // distance / time
  double torque_rms = 0.0;   // sqrt(mean over samples of ||u||^2 / 4)
  double torque_peak = 0.0;  // max |u_i|
  double y_rms = 0.0;        // sqrt(mean ||y||^2), rad
  double min_stance_fz = std::numeric_limits<double>::infinity();
  double max_stance_friction_ratio = 0.0;  // max |Fx / Fz| while Fz > 0
  int invalid_impacts = 0;
  // First time the pinned stance toe would pull on the ground (Fz < 0): a contact simulator (Bullet)
  // lifts the toe there, so near a fall it differs from this pinned model (measured in this project: in every
  // falling run the pinned toe starts pulling 0.1 to 0.3 s before the fall).
  double first_pull_time = std::numeric_limits<double>::quiet_NaN();
  int steps_before_pull = -1;  // impacts before first_pull_time (-1: never pulled)
  std::vector<StepRecord> records;
};

using SampleCallback = std::function<void(const HybridSample&)>;

// Runs the closed loop from (q0, qdot0) (right leg in stance, stance toe on the ground).
HybridSimResult simulate_hybrid(const Model& plant, const Gait& gait, const TorqueLaw& control, const Q& q0,
                                const Q& qdot0, const HybridSimConfig& cfg = {}, const SampleCallback& on_sample = {});

// What the gait was designed to walk at. The step length is the published orbit's: the landing toe's x from
// the old stance toe, gait.q_minus(0) - gait.q0(0) (0.361 m for models/rabbit_gait.txt). The gait file has
// no time, so the step time is that of the first step of law (a) (no torque bound) on `model` from the
// published start (gait.q0, gait.dq0), on the orbit the virtual constraints define (0.482 s; any uniform
// mass scale gives the same; NaN if it falls first). speed = step_length / step_time (0.748 m/s).
struct GaitDesign {
  double step_length = 0, step_time = 0, speed = 0;
};
GaitDesign gait_design(const Model& model, const Gait& gait);

}  // namespace minnorm::rabbit
