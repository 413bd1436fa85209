// RABBIT as a Bullet btMultiBody: the "true plant" that the controllers and learners act on.
// Planar chain fixed base -> prismatic x -> prismatic z -> torso -> two legs, plus one geared rotor link
// per actuated joint (on the fixed base, btMultiBodyGearConstraint ratio -50) so that Bullet reproduces
// M(q) + diag(I_r N^2). Fixed 1 ms steps, toe spheres on a friction plane. State in and out in the
// model's coordinates (minnorm/rabbit/model.hpp), the stance leg always labelled "right"; legs are
// relabelled when the swing toe touches down late in the step (tau > 0.9). No Bullet type appears here.
#pragma once

#include <Eigen/Core>
#include <array>
#include <memory>
#include <string>

#include "minnorm/rabbit/gait.hpp"
#include "minnorm/rabbit/model.hpp"
#include "minnorm/rabbit/touchdown.hpp"

namespace minnorm::bullet {

using rabbit::Q;
using rabbit::U;

struct RabbitPlantConfig {
  // Sequential-impulse iterations of btMultiBodyConstraintSolver. The gear rows need 30 to 50 to
  // match the reflected inertia (measured in this project: flight accelerations off a hand-written Lagrangian
  // model by 3e-7 at 20 iterations, 1e-11 at 50; the gear's violation at a landing 1.5e-4 rad/s at 30).
  int solver_iterations = 30;
  // Bullet steps per 1 ms control period (torques held). Bullet integrates with semi-implicit Euler,
  // first order: at one 1 ms step the O(dt) error biases the walking orbit of law (a) until it falls
  // after about 20 steps, and the Eigen reference simulator does the same with that integrator at 1 ms;
  // at 0.5 ms (2 substeps) both walk.
  int substeps = 2;
  double friction = 1.0;      // ground-toe Coulomb coefficient (not published; public RABBIT code uses 0.6 to 1)
  double restitution = 0.0;   // plastic impacts, as the model's impact map
  double toe_radius = 0.015;  // the sphere centre is the model's toe point; the ground sits at z = -r
  // Contact error reduction (Bullet's m_erp2, used for multibody contacts) and constraint mixing.
  double contact_erp = 0.2;
  double contact_cfm = 0.0;
  bool with_rotors = true;  // false only to show what the rotor links are for (tests)
  // Each body's mass and inertia times this, on top of the model's (a robot whose links are not all scaled
  // alike; the model has one femur and one tibia for both legs): torso, then the femur and tibia of the
  // physical leg that is "right" (stance) at set_state's first call, then the other leg's. Rotors unchanged.
  std::array<double, 5> link_mass_factors{1, 1, 1, 1, 1};
  // The gait gives the phase variable tau (rabbit/gait.hpp) that step detection uses.
  rabbit::Gait gait = rabbit::published_gait();
  // Which swing-toe touches are steps (rabbit/touchdown.hpp, the rule of the hybrid simulation too).
  rabbit::TouchdownRule touchdown{};
  // Fall: hip below this height, or the torso / a knee outside these ranges (rad).
  double fall_hip_height = 0.4;
  double torso_min = -0.8, torso_max = 1.0;
  double knee_min = -0.6, knee_max = 2.6;
};

struct StepEvent {
  bool stepped = false;  // a swing-toe touch the touchdown rule accepts: legs were relabelled
  bool fell = false;     // a fall condition holds (the plant keeps stepping if asked to)
};

struct ContactForce {
  bool touching = false;
  Eigen::Vector2d force = Eigen::Vector2d::Zero();  // ground on toe, world (Fx, Fz), over the last step
};

class RabbitPlant {
 public:
  static constexpr double dt = 0.001;  // fixed: the controllers and the learner assume 1 ms

  explicit RabbitPlant(const rabbit::Model& model, const RabbitPlantConfig& config = {});
  ~RabbitPlant();
  RabbitPlant(RabbitPlant&&) noexcept;
  RabbitPlant& operator=(RabbitPlant&&) noexcept;
  RabbitPlant(const RabbitPlant&) = delete;
  RabbitPlant& operator=(const RabbitPlant&) = delete;

  // Places the robot at q, qdot (model coordinates, "right" = stance). x is measured from the stance
  // toe (as the model's impact map re-references it); the toe is put at world x = stance_origin_x().
  // Clears contact caches (warm starts), the step count and the time.
  void set_state(const Q& q, const Q& qdot);

  // One 1 ms control period with torques u on [q1R, q2R, q1L, q2L] (model labels at the start of the
  // period, held on the same physical joints for the whole period, as a zero-order hold).
  StepEvent step(const U& u);

  const Q& q() const;
  const Q& qdot() const;
  double time() const;
  int steps_taken() const;          // touchdowns since set_state
  double tau() const;               // phase of the current stance
  bool fallen() const;              // fall condition at the current state
  std::string fall_reason() const;  // empty when not fallen
  double stance_origin_x() const;   // world x from which q(0) is measured (the stance toe at touchdown)
  double hip_x_world() const { return stance_origin_x() + q()(0); }
  bool stance_is_physical_right() const;  // which physical leg is labelled "right" now

  // Ground forces on the stance and swing toes over the last step (from the solver's impulses / dt).
  ContactForce stance_force() const;
  ContactForce swing_force() const;

  // Joint accelerations in model coordinates over the last step, (qdot_after - qdot_before) / dt.
  // With substeps = 1 and no contact this is Bullet's forward dynamics a(q, v) exactly
  // (semi-implicit Euler: v += dt a(q, v)); with more substeps, an average over the period.
  const Q& last_acceleration() const;
  double max_gear_violation() const;  // max |qdot_rotor - N qdot_joint| after the last step (rad/s)

  const rabbit::Model& model() const;
  const RabbitPlantConfig& config() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace minnorm::bullet
