// Perturbed starts near the gait's post-impact state, for training and for evaluating walks from more than the one
// published state (in a feasibility experiment made for this project, SAC policies trained from that state alone walked
// only 3 to 5 steps from 3 of 4 starts perturbed by about 0.025 rad and 0.1 rad/s). Joint angles (torso and the four
// leg joints) get N(0, sq^2), velocities N(0, sv^2); the hip is then placed so the stance toe is on the ground (x = 0,
// z = 0) and the hip velocity is projected so the stance toe does not move, J_stance qdot = 0.
//
// The swing toe. On the gait's post-impact state it is at the ground (z = +1.5 mm: it was the stance toe a moment ago),
// so a perturbation of the swing-leg angles puts it below the ground about a third of the time (6 of seeds 1..20 at
// 0.025 rad, by up to 1.5 cm). That is not a physical state: Bullet resolves the interpenetration in the first 1 ms
// period with a ground force of about 2.4e5 N at 1.5 cm, which throws the whole robot upward (hip 4 m/s), and any input
// within the 150 N m box changes the velocity after that period by 0.1 rad/s against a jump of 12 rad/s: every
// controller falls from there (measured in this project; tests/bullet/perturbed_start_test.cpp checks it). So by
// default the swing toe is lifted onto the ground when the draw puts it below: the smallest change of the swing hip and
// knee angles (Gauss-Newton on z_swing_toe(q1L, q2L) = 0) that does it. The stance toe, the hip and every velocity stay
// as drawn; draws with the swing toe above the ground are unchanged, bit for bit.
#pragma once

#include <cstdint>

#include "minnorm/rabbit/gait.hpp"
#include "minnorm/rabbit/model.hpp"

namespace minnorm::bullet {

using rabbit::Q;

struct StartPerturbation {
  double sq = 0.025;           // rad, std of each of the 5 joint angles (torso, q1R, q2R, q1L, q2L)
  double sv = 0.1;             // rad/s, std of each of their velocities
  bool lift_swing_toe = true;  // false: the raw draw (for showing what an interpenetrating start does)
};

struct PerturbedStart {
  Q q = Q::Zero(), qdot = Q::Zero();
  double raw_swing_toe_z = 0;   // swing toe height of the raw draw (m; < 0 below the ground)
  double swing_toe_z = 0;       // of the returned state
  double swing_lift_angle = 0;  // norm of the change of (q1L, q2L) that lifted the toe (rad; 0 if none)
  double swing_toe_vz = 0;      // vertical velocity of the swing toe (m/s; > 0 lifting off)
};

PerturbedStart make_perturbed_start(const rabbit::Model& m, const rabbit::Gait& g, std::uint64_t seed,
                                    const StartPerturbation& p = {});

// The same, q and qdot only (sq rad, sv rad/s, swing toe lifted).
void perturbed_start(const rabbit::Model& m, const rabbit::Gait& g, std::uint64_t seed, double sq, double sv, Q& q,
                     Q& qdot);

}  // namespace minnorm::bullet
