// RABBIT five-link planar biped: the physical parameters (Westervelt, Grizzle et al.,
// "Feedback Control of Dynamic Bipedal Robot Locomotion", 2007, as in FROST five_link_walker.urdf).
// Coordinates q = [x_hip, z_hip, theta_T, q1R, q2R, q1L, q2L], right leg in stance, x forward, z up,
// rotations about +y; a point at distance d along a link at absolute angle phi is at
// d (sin phi, cos phi) from the link's proximal joint; q1 = pi is a leg straight down.
#pragma once

#include <Eigen/Core>

#include "minnorm/core/require.hpp"

namespace minnorm::rabbit {

// com: distance of the COM from the proximal joint along the link; inertia about the COM (kg m^2).
struct Link {
  double mass, length, com, inertia;
};

struct Model {
  Link torso{12.0, 0.625, 0.24, 1.33}, femur{6.8, 0.4, 0.11, 0.47}, tibia{3.2, 0.4, 0.24, 0.20};
  double gear_ratio = 50.0, rotor_inertia = 3.32e-4, gravity = 9.81, mass_scale = 1.0;
  // The actuators' per-joint effort limit (a URDF's <limit effort>), N m. Not published in a primary source:
  // public RABBIT controller code bounds each joint torque by 100 or 150 N m.
  double torque_limit = 150.0;

  // The torque box applied per joint for a requested bound `limit` (<= 0: none requested): never beyond the
  // actuators' effort limit, so a model file's effort is honoured by every controller and plant it drives.
  double torque_box(double limit) const { return limit > 0.0 && limit < torque_limit ? limit : torque_limit; }

  // Rotor inertia reflected through the gear onto each actuated joint: I_r N^2 (0.83 at scale 1).
  double reflected_inertia() const { return rotor_inertia * gear_ratio * gear_ratio; }

  // Masses, link inertias and rotor inertia all times s (s = 2: the paper's true plant).
  Model scaled(double s) const;

  // Torso + 2 femurs + 2 tibias (32 kg at scale 1).
  double total_mass() const { return torso.mass + 2.0 * (femur.mass + tibia.mass); }
};

Model default_model(double mass_scale = 1.0);

constexpr int nq = 7;  // q = [x_hip, z_hip, theta_T, q1R, q2R, q1L, q2L], right leg in stance
constexpr int nu = 4;  // torques on q1R, q2R, q1L, q2L (hips and knees)
using Q = Eigen::Matrix<double, 7, 1>;
using U = Eigen::Matrix<double, 4, 1>;

// Index of each coordinate in q.
enum Coord : int { kX = 0, kZ = 1, kTorso = 2, kQ1R = 3, kQ2R = 4, kQ1L = 5, kQ2L = 6 };

}  // namespace minnorm::rabbit
