// The btMultiBody construction of RABBIT behind minnorm_bullet/rabbit_plant.hpp (what a Bullet prototype made
// for this project measured to work, and the pitfalls it avoids: silent gear islands, the 100 N s impulse cap, the
// 100 rad/s velocity clamp, damping and sleeping on by default, torques cleared after every step).
#include "minnorm_bullet/rabbit_plant.hpp"

#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyGearConstraint.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>
#include <btBulletCollisionCommon.h>
#include <btBulletDynamicsCommon.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "minnorm/core/require.hpp"
#include "minnorm/rabbit/planar_dynamics.hpp"

namespace minnorm::bullet {
namespace {

// Bullet link indices. The first seven equal the model's coordinate indices for the physical legs.
enum Link : int { kLx = 0, kLz = 1, kLtorso = 2, kLfemR = 3, kLtibR = 4, kLfemL = 5, kLtibL = 6, kLrotor0 = 7 };
constexpr int kNumChainLinks = 7;
// The sliders only carry the chain (there is no planar joint in btMultiBody:
// https://github.com/bulletphysics/bullet3/issues/1773);
// they need a mass, and 1e-6 kg changes the 32 kg model's accelerations by about 1e-7 relative.
constexpr double kDummyMass = 1e-6;
// Rotor links: tiny mass at the pivot (no gravity torque, no coupling), the rotor inertia about y.
constexpr double kRotorMass = 1e-6;
// Rotors spin at N = 50 times the joint: Bullet's default clamp of 100 rad/s would bind.
constexpr double kMaxCoordinateVelocity = 1e5;
// Collision groups: toes collide with the ground only; the rotors' dummy colliders with nothing.
constexpr int kToeGroup = 1, kGroundGroup = 2, kRotorGroup = 64;

btVector3 along(double d) { return btVector3(0, 0, d); }  // links extend along their local +z

}  // namespace

struct RabbitPlant::Impl {
  rabbit::Model model;
  RabbitPlantConfig cfg;

  // Bullet objects in construction order; destroyed in reverse in ~Impl.
  std::unique_ptr<btDefaultCollisionConfiguration> collision_config;
  std::unique_ptr<btCollisionDispatcher> dispatcher;
  std::unique_ptr<btDbvtBroadphase> broadphase;
  std::unique_ptr<btMultiBodyConstraintSolver> solver;
  std::unique_ptr<btMultiBodyDynamicsWorld> world;
  std::unique_ptr<btMultiBody> body;
  std::unique_ptr<btStaticPlaneShape> ground_shape;
  std::unique_ptr<btCollisionObject> ground;
  std::unique_ptr<btSphereShape> toe_sphere, rotor_sphere;
  std::array<std::unique_ptr<btCompoundShape>, 2> toe_shapes;  // R, L
  std::vector<std::unique_ptr<btMultiBodyLinkCollider>> colliders;
  std::vector<std::unique_ptr<btMultiBodyGearConstraint>> gears;
  btMultiBodyLinkCollider* toe_collider[2] = {nullptr, nullptr};  // physical R, L

  // Model-coordinate state and bookkeeping.
  Q q = Q::Zero(), qdot = Q::Zero(), qddot = Q::Zero();
  double t = 0, origin_x = 0;
  int steps = 0;
  bool stance_right = true;  // physical right leg is the stance ("right") leg of the model's labels
  ContactForce force[2];     // physical R, L
  double gear_violation = 0;

  Impl(const rabbit::Model& m, const RabbitPlantConfig& c) : model(m), cfg(c) { build(); }

  ~Impl() {
    if (world) {
      for (auto& g : gears) world->removeMultiBodyConstraint(g.get());
      for (auto& col : colliders) world->removeCollisionObject(col.get());
      if (ground) world->removeCollisionObject(ground.get());
      if (body) world->removeMultiBody(body.get());
    }
  }

  int num_rotors() const { return cfg.with_rotors ? 4 : 0; }

  void build() {
    MINNORM_REQUIRE(cfg.solver_iterations >= 1, "RabbitPlant: solver_iterations is ", cfg.solver_iterations,
                    ", expected >= 1");
    MINNORM_REQUIRE(cfg.substeps >= 1 && cfg.substeps <= 100, "RabbitPlant: substeps is ", cfg.substeps,
                    ", expected 1 to 100");
    MINNORM_REQUIRE(cfg.toe_radius > 0 && cfg.friction >= 0, "RabbitPlant: toe_radius ", cfg.toe_radius, ", friction ",
                    cfg.friction, ": expected r > 0, mu >= 0");
    MINNORM_REQUIRE(cfg.gait.theta_plus != cfg.gait.theta_minus, "RabbitPlant: the gait's theta range is empty");
    for (double f : cfg.link_mass_factors)
      MINNORM_REQUIRE(std::isfinite(f) && f > 0, "RabbitPlant: link mass factor ", f, ", expected finite and > 0");
    collision_config = std::make_unique<btDefaultCollisionConfiguration>();
    dispatcher = std::make_unique<btCollisionDispatcher>(collision_config.get());
    broadphase = std::make_unique<btDbvtBroadphase>();
    // The default sequential-impulse solver: the MLCP ones (Dantzig, Lemke) gave wrong
    // accelerations here in the prototype.
    solver = std::make_unique<btMultiBodyConstraintSolver>();
    world = std::make_unique<btMultiBodyDynamicsWorld>(dispatcher.get(), broadphase.get(), solver.get(),
                                                       collision_config.get());
    world->setGravity(btVector3(0, 0, -model.gravity));
    btContactSolverInfo& info = world->getSolverInfo();
    info.m_numIterations = cfg.solver_iterations;
    info.m_erp2 = cfg.contact_erp;
    info.m_globalCfm = cfg.contact_cfm;
    info.m_timeStep = dt / cfg.substeps;

    const int n_links = kNumChainLinks + num_rotors();
    body = std::make_unique<btMultiBody>(n_links, 0.0, btVector3(0, 0, 0), /*fixedBase=*/true, /*canSleep=*/false);
    body->setBaseWorldTransform(btTransform::getIdentity());
    const btQuaternion identity = btQuaternion::getIdentity();
    const btVector3 y_axis(0, 1, 0), zero(0, 0, 0);
    const btVector3 dummy_inertia(1e-9, 1e-9, 1e-9);
    body->setupPrismatic(kLx, kDummyMass, dummy_inertia, -1, identity, btVector3(1, 0, 0), zero, zero, true);
    body->setupPrismatic(kLz, kDummyMass, dummy_inertia, kLx, identity, btVector3(0, 0, 1), zero, zero, true);
    // Planar links: the inertia about y is the model's; x and z only need to be nonzero for Bullet,
    // and with rotation about y only the gyroscopic term vanishes whatever they are.
    const auto& f = cfg.link_mass_factors;
    const auto inertia = [](const rabbit::Link& l, double k) {
      return btVector3(k * l.inertia, k * l.inertia, k * l.inertia);
    };
    const auto& T = model.torso;
    const auto& F = model.femur;
    const auto& S = model.tibia;
    body->setupRevolute(kLtorso, f[0] * T.mass, inertia(T, f[0]), kLz, identity, y_axis, zero, along(T.com), true);
    for (int side = 0; side < 2; ++side) {
      const int fem = side == 0 ? kLfemR : kLfemL;
      const double kf = f[static_cast<size_t>(1 + 2 * side)], ks = f[static_cast<size_t>(2 + 2 * side)];
      body->setupRevolute(fem, kf * F.mass, inertia(F, kf), kLtorso, identity, y_axis, along(-T.com), along(F.com),
                          true);
      body->setupRevolute(fem + 1, ks * S.mass, inertia(S, ks), fem, identity, y_axis, along(F.length - F.com),
                          along(S.com), true);
    }
    // Rotors on the fixed base: their kinetic energy is exactly 1/2 I_r (N qdot)^2, i.e. M + diag(I_r N^2).
    // Mounted on the joint's parent link they would add cross terms (1.2 % off the model in the prototype).
    for (int r = 0; r < num_rotors(); ++r)
      body->setupRevolute(kLrotor0 + r, kRotorMass, btVector3(1e-9, model.rotor_inertia, 1e-9), -1, identity, y_axis,
                          btVector3(0.1 * r, 0, 0), zero, true);
    body->finalizeMultiDof();
    // Bullet's defaults to change: damping 0.04, velocity clamp 100 rad/s, sleeping.
    body->setLinearDamping(0);
    body->setAngularDamping(0);
    body->setMaxCoordinateVelocity(kMaxCoordinateVelocity);
    body->setCanSleep(false);
    body->setHasSelfCollision(false);
    world->addMultiBody(body.get());

    // Toes: a sphere whose centre is the model's toe point, at the tibia's far end.
    toe_sphere = std::make_unique<btSphereShape>(cfg.toe_radius);
    for (int side = 0; side < 2; ++side) {
      const int tib = side == 0 ? kLtibR : kLtibL;
      toe_shapes[side] = std::make_unique<btCompoundShape>();
      toe_shapes[side]->addChildShape(btTransform(identity, along(S.length - S.com)), toe_sphere.get());
      auto col = std::make_unique<btMultiBodyLinkCollider>(body.get(), tib);
      col->setCollisionShape(toe_shapes[side].get());
      col->setFriction(1.0);  // Bullet multiplies the two bodies' coefficients: the ground's is cfg.friction
      col->setRestitution(cfg.restitution);
      world->addCollisionObject(col.get(), kToeGroup, kGroundGroup);
      body->getLink(tib).m_collider = col.get();
      toe_collider[side] = col.get();
      colliders.push_back(std::move(col));
    }
    // A gear constraint whose two links both lack a collider gets island -1 and is silently never
    // solved (found in the prototype): each rotor gets a 1 mm dummy sphere that collides with nothing.
    rotor_sphere = std::make_unique<btSphereShape>(0.001);
    for (int r = 0; r < num_rotors(); ++r) {
      auto col = std::make_unique<btMultiBodyLinkCollider>(body.get(), kLrotor0 + r);
      col->setCollisionShape(rotor_sphere.get());
      world->addCollisionObject(col.get(), kRotorGroup, 0);
      body->getLink(kLrotor0 + r).m_collider = col.get();
      colliders.push_back(std::move(col));
      // Row: qdot_rotor + ratio qdot_joint = 0 with ratio -N, so qdot_rotor = N qdot_joint.
      auto gear =
          std::make_unique<btMultiBodyGearConstraint>(body.get(), kLrotor0 + r, body.get(), kLfemR + r, zero, zero,
                                                      btMatrix3x3::getIdentity(), btMatrix3x3::getIdentity());
      gear->setGearRatio(-model.gear_ratio);
      gear->setErp(0);                  // position feedback had no effect on this row in the prototype
      gear->setMaxAppliedImpulse(1e9);  // the default 100 would cap the coupling
      world->addMultiBodyConstraint(gear.get());
      gears.push_back(std::move(gear));
    }

    ground_shape = std::make_unique<btStaticPlaneShape>(btVector3(0, 0, 1), -cfg.toe_radius);
    ground = std::make_unique<btCollisionObject>();
    ground->setCollisionShape(ground_shape.get());
    ground->setFriction(cfg.friction);
    ground->setRestitution(cfg.restitution);
    world->addCollisionObject(ground.get(), kGroundGroup, kToeGroup);
  }

  // Physical joint indices of the model's stance ("right") and swing ("left") hips.
  int stance_hip() const { return stance_right ? kLfemR : kLfemL; }
  int swing_hip() const { return stance_right ? kLfemL : kLfemR; }

  // Writes model-coordinate q, qdot into Bullet (rotors at N times their joints).
  void write_state(const Q& qm, const Q& vm) {
    const std::array<int, 7> map = {kLx, kLz, kLtorso, stance_hip(), stance_hip() + 1, swing_hip(), swing_hip() + 1};
    for (int i = 0; i < 7; ++i) {
      const double pos = i == 0 ? qm(0) + origin_x : qm(i);
      body->setJointPos(map[i], pos);
      body->setJointVel(map[i], vm(i));
    }
    for (int r = 0; r < num_rotors(); ++r) {
      body->setJointPos(kLrotor0 + r, model.gear_ratio * body->getJointPos(kLfemR + r));
      body->setJointVel(kLrotor0 + r, model.gear_ratio * body->getJointVel(kLfemR + r));
    }
    btAlignedObjectArray<btQuaternion> w2l;
    btAlignedObjectArray<btVector3> origins;
    body->forwardKinematics(w2l, origins);
    body->updateCollisionObjectWorldTransforms(w2l, origins);
  }

  // Reads Bullet's joints into model coordinates with the current labels.
  void read_state(Q& qm, Q& vm) const {
    const std::array<int, 7> map = {kLx, kLz, kLtorso, stance_hip(), stance_hip() + 1, swing_hip(), swing_hip() + 1};
    for (int i = 0; i < 7; ++i) {
      qm(i) = body->getJointPos(map[i]);
      vm(i) = body->getJointVel(map[i]);
    }
    qm(0) -= origin_x;
  }

  double phase(const Q& qm) const { return rabbit::phase_tau(cfg.gait, qm); }

  // Forces from the solver's impulses on the toe manifolds over the last Bullet step of length h.
  void read_contacts(double h) {
    force[0] = force[1] = ContactForce{};
    const int n = dispatcher->getNumManifolds();
    for (int i = 0; i < n; ++i) {
      const btPersistentManifold* man = dispatcher->getManifoldByIndexInternal(i);
      for (int side = 0; side < 2; ++side) {
        const bool is_a = man->getBody0() == toe_collider[side];
        const bool is_b = man->getBody1() == toe_collider[side];
        if (!is_a && !is_b) continue;
        // Impulses act on body A along +normal (normal on B points from B to A) and on B opposite.
        const double sign = is_a ? 1.0 : -1.0;
        for (int p = 0; p < man->getNumContacts(); ++p) {
          const btManifoldPoint& pt = man->getContactPoint(p);
          const btVector3 imp = pt.m_normalWorldOnB * pt.m_appliedImpulse +
                                pt.m_lateralFrictionDir1 * pt.m_appliedImpulseLateral1 +
                                pt.m_lateralFrictionDir2 * pt.m_appliedImpulseLateral2;
          if (pt.m_appliedImpulse > 0) force[side].touching = true;
          force[side].force += sign * Eigen::Vector2d(imp.x(), imp.z()) / h;
        }
      }
    }
  }

  void clear_contact_caches() {
    for (auto* col : toe_collider)
      if (col->getBroadphaseHandle())
        world->getBroadphase()->getOverlappingPairCache()->cleanProxyFromPairs(col->getBroadphaseHandle(),
                                                                               dispatcher.get());
    force[0] = force[1] = ContactForce{};
  }
};

RabbitPlant::RabbitPlant(const rabbit::Model& model, const RabbitPlantConfig& config)
    : impl_(std::make_unique<Impl>(model, config)) {}
RabbitPlant::~RabbitPlant() = default;
RabbitPlant::RabbitPlant(RabbitPlant&&) noexcept = default;
RabbitPlant& RabbitPlant::operator=(RabbitPlant&&) noexcept = default;

void RabbitPlant::set_state(const Q& q, const Q& qdot) {
  MINNORM_CHECK_FINITE(q, "RabbitPlant::set_state: q");
  MINNORM_CHECK_FINITE(qdot, "RabbitPlant::set_state: qdot");
  Impl& m = *impl_;
  m.stance_right = true;
  m.origin_x = 0;
  m.t = 0;
  m.steps = 0;
  m.qddot.setZero();
  m.clear_contact_caches();
  m.write_state(q, qdot);
  m.read_state(m.q, m.qdot);
  m.gear_violation = 0;
}

StepEvent RabbitPlant::step(const U& u) {
  MINNORM_CHECK_FINITE(u, "RabbitPlant::step: u");
  Impl& m = *impl_;
  const Q qdot_before = m.qdot;
  // The labels at the start of the period decide which physical joint gets which torque; a touchdown
  // inside the period does not move the held torques to the other leg.
  const int hip_a = m.stance_hip(), hip_b = m.swing_hip();
  const double h = dt / m.cfg.substeps;
  StepEvent ev;
  ContactForce sum[2];
  double gear = 0;
  for (int s = 0; s < m.cfg.substeps; ++s) {
    // Torques are cleared after every stepSimulation: apply them for each substep.
    m.body->addJointTorque(hip_a, u(0));
    m.body->addJointTorque(hip_a + 1, u(1));
    m.body->addJointTorque(hip_b, u(2));
    m.body->addJointTorque(hip_b + 1, u(3));
    // maxSubSteps = 0: exactly one step of h, no interpolation.
    m.world->stepSimulation(h, 0, h);
    m.read_state(m.q, m.qdot);
    m.read_contacts(h);
    for (int side = 0; side < 2; ++side) {
      sum[side].touching = sum[side].touching || m.force[side].touching;
      sum[side].force += m.force[side].force / m.cfg.substeps;
    }
    for (int r = 0; r < m.num_rotors(); ++r)
      gear = std::max(
          gear, std::abs(m.body->getJointVel(kLrotor0 + r) - m.model.gear_ratio * m.body->getJointVel(kLfemR + r)));
    const int swing_side = m.stance_right ? 1 : 0;
    const Eigen::Vector2d swing_toe = rabbit::toe_position(m.model, m.q, rabbit::Leg::left);
    const bool swing_touch = m.force[swing_side].touching || swing_toe(1) < 0.0;
    const auto step_length = [&] { return swing_toe(0) - rabbit::toe_position(m.model, m.q, rabbit::Leg::right)(0); };
    if (!ev.stepped && swing_touch && m.cfg.touchdown.accepts(m.phase(m.q), step_length())) {
      // Touchdown: the swing leg becomes the stance leg; x is re-referenced to its toe, as the
      // model's impact map does. Bullet's contact solver applies the impact impulse itself.
      m.origin_x += swing_toe(0);
      m.stance_right = !m.stance_right;
      m.read_state(m.q, m.qdot);
      ++m.steps;
      ev.stepped = true;
    }
  }
  m.t += dt;
  m.force[0] = sum[0];
  m.force[1] = sum[1];
  m.gear_violation = gear;
  // Across a relabelling a difference of coordinates means nothing.
  if (ev.stepped)
    m.qddot.setZero();
  else
    m.qddot = (m.qdot - qdot_before) / dt;
  ev.fell = fallen();
  return ev;
}

const Q& RabbitPlant::q() const { return impl_->q; }
const Q& RabbitPlant::qdot() const { return impl_->qdot; }
double RabbitPlant::time() const { return impl_->t; }
int RabbitPlant::steps_taken() const { return impl_->steps; }
double RabbitPlant::tau() const { return impl_->phase(impl_->q); }
double RabbitPlant::stance_origin_x() const { return impl_->origin_x; }
bool RabbitPlant::stance_is_physical_right() const { return impl_->stance_right; }
bool RabbitPlant::fallen() const { return !fall_reason().empty(); }

std::string RabbitPlant::fall_reason() const {
  const Q& q = impl_->q;
  const RabbitPlantConfig& c = impl_->cfg;
  if (!q.allFinite() || !impl_->qdot.allFinite()) return "non-finite state";
  if (q(1) < c.fall_hip_height) return "hip below " + std::to_string(c.fall_hip_height) + " m";
  if (q(2) < c.torso_min || q(2) > c.torso_max) return "torso angle " + std::to_string(q(2)) + " out of range";
  for (int k : {4, 6})
    if (q(k) < c.knee_min || q(k) > c.knee_max) return "knee angle " + std::to_string(q(k)) + " out of range";
  return "";
}

ContactForce RabbitPlant::stance_force() const { return impl_->force[impl_->stance_right ? 0 : 1]; }
ContactForce RabbitPlant::swing_force() const { return impl_->force[impl_->stance_right ? 1 : 0]; }
const Q& RabbitPlant::last_acceleration() const { return impl_->qddot; }
double RabbitPlant::max_gear_violation() const { return impl_->gear_violation; }
const rabbit::Model& RabbitPlant::model() const { return impl_->model; }
const RabbitPlantConfig& RabbitPlant::config() const { return impl_->cfg; }

}  // namespace minnorm::bullet
