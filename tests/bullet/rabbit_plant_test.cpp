// The Bullet plant against the Eigen model: flight forward dynamics with the rotor inertia (random
// states and torques), energy in flight, the state round trip, and that the rotor links matter.
#include "minnorm_bullet/rabbit_plant.hpp"

#include <cmath>
#include <random>

#include "check.hpp"
#include "minnorm/core/random.hpp"
#include "minnorm/rabbit/model.hpp"
#include "minnorm/rabbit/planar_dynamics.hpp"

using minnorm::bullet::RabbitPlant;
using minnorm::bullet::RabbitPlantConfig;
using minnorm::rabbit::Q;
using minnorm::rabbit::U;

namespace {
// The published post-impact state (rabbit::published_gait()), lifted far above the ground for flight tests.
Q gait_q0() {
  Q q;
  q << -0.161463255651884, 0.739782734886561, 0.152681626367748, 2.44507104015569, 0.658106151373543, 2.95111227794945,
      0.599243461678844;
  return q;
}
Q gait_dq0() {
  Q v;
  v << 0.781190436522269, 0.243063912942872, 0.247793330530586, 1.10287289727466, -0.548512132037030, 0.203061891957879,
      1.50818729243256;
  return v;
}

double uniform(std::mt19937_64& rng, double lo, double hi) {
  return std::uniform_real_distribution<double>(lo, hi)(rng);
}

// Random flight state: angles around the gait's, velocities and torques of walking size.
void random_state(std::mt19937_64& rng, Q& q, Q& v, U& u) {
  q = gait_q0();
  q(1) = 3.0;  // 3 m up: no contact
  for (int i = 2; i < 7; ++i) q(i) += uniform(rng, -0.5, 0.5);
  for (int i = 0; i < 7; ++i) v(i) = uniform(rng, -2, 2);
  for (int i = 0; i < 4; ++i) u(i) = uniform(rng, -60, 60);
}

double max_relative_error(const Q& a, const Q& ref) { return (a - ref).norm() / std::max(ref.norm(), 1e-12); }

void flight_dynamics_match(double scale, int iterations) {
  const auto model = minnorm::rabbit::default_model(scale);
  RabbitPlantConfig cfg;
  cfg.substeps = 1;  // one Bullet step: (v1 - v0) / dt is then exactly Bullet's a(q0, v0)
  cfg.solver_iterations = iterations;
  RabbitPlant plant(model, cfg);
  std::mt19937_64 rng(42);
  double worst = 0;
  for (int trial = 0; trial < 50; ++trial) {
    Q q, v;
    U u;
    random_state(rng, q, v, u);
    plant.set_state(q, v);
    plant.step(u);
    const Q ref = minnorm::rabbit::flight_acceleration(model, q, v, u);
    worst = std::max(worst, max_relative_error(plant.last_acceleration(), ref));
    CHECK(!plant.stance_force().touching && !plant.swing_force().touching);
    CHECK_MSG(plant.max_gear_violation() < 1e-6, "gear violation " << plant.max_gear_violation());
  }
  CHECK_MSG(worst < 1e-6, "scale " << scale << ", " << iterations
                                   << " iterations: worst relative error of Bullet's flight acceleration " << worst);
  std::printf("flight dynamics, mass scale %g, %d iterations: worst relative error %.3g over 50 random states\n", scale,
              iterations, worst);
}

// Without the rotor links Bullet is far from the model with M + diag(I_r N^2) (450 % off in this project's Bullet
// prototype): the test above would fail without them, so it does test the rotors.
void rotors_matter() {
  const auto model = minnorm::rabbit::default_model(1.0);
  RabbitPlantConfig cfg;
  cfg.with_rotors = false;
  cfg.substeps = 1;
  RabbitPlant plant(model, cfg);
  std::mt19937_64 rng(7);
  Q q, v;
  U u;
  random_state(rng, q, v, u);
  plant.set_state(q, v);
  plant.step(u);
  const double err =
      max_relative_error(plant.last_acceleration(), minnorm::rabbit::flight_acceleration(model, q, v, u));
  CHECK_MSG(err > 0.1, "without rotors the error is only " << err);
  std::printf("without rotor links: relative error %.3g\n", err);
}

// The round trip set_state -> state is exact, and q(0) is measured from the stance toe.
void state_round_trip() {
  const auto model = minnorm::rabbit::default_model(1.0);
  RabbitPlant plant(model);
  plant.set_state(gait_q0(), gait_dq0());
  CHECK_MATRIX_NEAR(plant.q(), gait_q0(), 1e-14);
  CHECK_MATRIX_NEAR(plant.qdot(), gait_dq0(), 1e-14);
  CHECK_NEAR(plant.tau(),
             (0.152681626367748 + 2.44507104015569 + 0.5 * 0.658106151373543 - 2.903323878938605) /
                 (3.384545423940834 - 2.903323878938605),
             1e-12);
  CHECK(!plant.fallen());
  CHECK(plant.steps_taken() == 0);
  CHECK(plant.stance_is_physical_right());
  // The published start has the stance toe on the ground at x = 0.
  const auto toe = minnorm::rabbit::toe_position(model, gait_q0(), minnorm::rabbit::Leg::right);
  CHECK_NEAR(toe(0), 0.0, 1e-3);
  CHECK_NEAR(toe(1), 0.0, 1e-3);
}

// COM position and velocity (central difference of the model's COM along qdot).
Eigen::Vector2d com_velocity(const minnorm::rabbit::Model& m, const Q& q, const Q& v) {
  const double h = 1e-6;
  return (minnorm::rabbit::center_of_mass(m, q + h * v) - minnorm::rabbit::center_of_mass(m, q - h * v)) / (2 * h);
}

// Flight with zero torque: the COM falls ballistically (vertical velocity changes by -g dt per step,
// horizontal stays), and the energy of the motion about the COM is conserved up to the integrator's
// O(dt) error. (The total energy drifts by 1/2 m g^2 dt t in free fall under semi-implicit Euler, a
// property of the integrator, not of the model.)
void energy_in_flight() {
  const auto model = minnorm::rabbit::default_model(1.0);
  RabbitPlant plant(model);
  Q q = gait_q0(), v = gait_dq0();
  q(1) = 20.0;  // 0.5 s of free fall from 20 m stays above the ground
  plant.set_state(q, v);
  const double mass = model.total_mass();
  const auto internal_energy = [&](const Q& qq, const Q& vv) {
    const Eigen::Vector2d c = minnorm::rabbit::center_of_mass(model, qq), cv = com_velocity(model, qq, vv);
    return minnorm::rabbit::total_energy(model, qq, vv) - 0.5 * mass * cv.squaredNorm() - mass * model.gravity * c(1);
  };
  const double e0 = internal_energy(plant.q(), plant.qdot());
  Eigen::Vector2d cv_prev = com_velocity(model, plant.q(), plant.qdot());
  double worst = 0, worst_com = 0;
  for (int k = 0; k < 500; ++k) {
    plant.step(U::Zero());
    worst = std::max(worst, std::abs(internal_energy(plant.q(), plant.qdot()) - e0));
    const Eigen::Vector2d cv = com_velocity(model, plant.q(), plant.qdot());
    worst_com = std::max(worst_com, (cv - cv_prev - Eigen::Vector2d(0, -model.gravity * RabbitPlant::dt)).norm());
    cv_prev = cv;
  }
  CHECK_MSG(e0 > 1.0, "internal energy " << e0 << " J is too small to test");
  CHECK_MSG(worst < 1e-3 * e0, "internal energy drift " << worst << " J of " << e0 << " J");
  // 1e-4 of g dt: the solver's residual on the gear rows and the 2e-6 kg of slider links.
  CHECK_MSG(worst_com < 1e-4 * model.gravity * RabbitPlant::dt,
            "COM velocity is not ballistic: max step error " << worst_com << " m/s");
  std::printf("flight, 0.5 s, zero torque: energy about the COM %.4g J, max drift %.3g J; COM ballistic to %.2g m/s\n",
              e0, worst, worst_com);
}

void preconditions() {
  const auto model = minnorm::rabbit::default_model(1.0);
  RabbitPlantConfig bad;
  bad.solver_iterations = 0;
  CHECK_THROWS(RabbitPlant(model, bad));
  RabbitPlant plant(model);
  Q q = gait_q0();
  q(3) = std::nan("");
  CHECK_THROWS(plant.set_state(q, gait_dq0()));
}
}  // namespace

int main() {
  flight_dynamics_match(1.0, RabbitPlantConfig{}.solver_iterations);
  flight_dynamics_match(2.0, RabbitPlantConfig{}.solver_iterations);
  flight_dynamics_match(1.0, 50);
  rotors_matter();
  state_round_trip();
  energy_in_flight();
  preconditions();
  return minnorm_test::report();
}
