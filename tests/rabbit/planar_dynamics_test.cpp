// Planar dynamics: M symmetric positive definite with the rotor term; h and G against the Lagrangian
// (finite differences of the energy); Jacobians and Jdot qdot against finite differences; energy kept
// in flight with zero torque (drift shrinks like dt^4); the pinned toe stays pinned in stance.
#include <Eigen/Eigenvalues>

#include "check.hpp"
#include "minnorm/core/random.hpp"
#include "minnorm/core/rk4.hpp"
#include "minnorm/rabbit/planar_dynamics.hpp"

using namespace minnorm;
using namespace minnorm::rabbit;

namespace {
Q q_gait() {
  Q q;
  q << -0.161463255651884, 0.739782734886561, 0.152681626367748, 2.44507104015569, 0.658106151373543, 2.95111227794945,
      0.599243461678844;
  return q;
}
Q random_q(Rng& rng) {
  Q q = q_gait();
  for (int i = 0; i < 7; ++i) q(i) += uniform(rng, -0.5, 0.5);
  return q;
}
Q random_qdot(Rng& rng) {
  Q v;
  for (int i = 0; i < 7; ++i) v(i) = uniform(rng, -2.0, 2.0);
  return v;
}
using State = Vector<14>;
}  // namespace

int main() {
  Rng rng(7);
  const Model m = default_model();
  const double fd = std::cbrt(1e-16);

  // M: symmetric positive definite; the rotor term adds exactly 0.83 on the actuated diagonal.
  for (int trial = 0; trial < 20; ++trial) {
    const Q q = random_q(rng);
    const Mat7 M = mass_matrix(m, q);
    CHECK_MATRIX_NEAR(M, M.transpose(), 1e-12);
    const double lmin = Eigen::SelfAdjointEigenSolver<Mat7>(M).eigenvalues().minCoeff();
    CHECK_MSG(lmin > 0.0, "lambda_min(M) " << lmin);
    Model no_rotor = m;
    no_rotor.rotor_inertia = 0.0;
    const Mat7 dM = M - mass_matrix(no_rotor, q);
    CHECK_NEAR(dM.diagonal().tail<4>().minCoeff(), 0.83, 1e-12);
    CHECK_NEAR(dM.norm(), 0.83 * 2.0, 1e-12);
    CHECK_NEAR(M(0, 0), m.total_mass(), 1e-12);
  }

  // Lagrangian check: h = Mdot qdot - dT/dq + dV/dq, by central differences of M and the energies.
  for (int trial = 0; trial < 5; ++trial) {
    const Q q = random_q(rng), v = random_qdot(rng);
    Q h_fd = Q::Zero();
    Mat7 Mdot = Mat7::Zero();
    for (int i = 0; i < 7; ++i) {
      Q dq = Q::Zero();
      dq(i) = fd;
      Mdot += v(i) * (mass_matrix(m, q + dq) - mass_matrix(m, q - dq)) / (2 * fd);
      h_fd(i) = -(kinetic_energy(m, q + dq, v) - kinetic_energy(m, q - dq, v)) / (2 * fd) +
                (potential_energy(m, q + dq) - potential_energy(m, q - dq)) / (2 * fd);
    }
    h_fd += Mdot * v;
    CHECK_MATRIX_NEAR(nonlinear_effects(m, q, v), h_fd, 1e-6 * (1.0 + h_fd.norm()));
    CHECK_MATRIX_NEAR(nonlinear_effects(m, q, Q::Zero()), gravity_vector(m, q), 1e-12);
  }

  // Toe Jacobians and Jdot qdot against finite differences.
  for (Leg leg : {Leg::right, Leg::left}) {
    const Q q = random_q(rng), v = random_qdot(rng);
    Jac J_fd;
    for (int i = 0; i < 7; ++i) {
      Q dq = Q::Zero();
      dq(i) = fd;
      J_fd.col(i) = (toe_position(m, q + dq, leg) - toe_position(m, q - dq, leg)) / (2 * fd);
    }
    CHECK_MATRIX_NEAR(toe_jacobian(m, q, leg), J_fd, 1e-8);
    const Jac Jdot_fd = (toe_jacobian(m, q + fd * v, leg) - toe_jacobian(m, q - fd * v, leg)) / (2 * fd);
    CHECK_MATRIX_NEAR(toe_jdot_qdot(m, q, v, leg), Jdot_fd * v, 1e-7);
  }
  // Geometry: at the published post-impact state the stance toe is on the ground at x = 0.
  CHECK_MATRIX_NEAR(toe_position(m, q_gait(), Leg::right), Vec2::Zero(), 1e-3);
  CHECK_NEAR(knee_position(m, q_gait(), Leg::left)(1), q_gait()(kZ) + 0.4 * std::cos(q_gait()(2) + q_gait()(5)), 1e-14);

  // Energy in flight with zero torque: conserved, drift falls ~16x when dt halves.
  {
    const Q q0 = q_gait();
    Q v0 = random_qdot(rng);
    const auto f = [&](const State& s) {
      State d;
      d.head<7>() = s.tail<7>();
      d.tail<7>() = flight_acceleration(m, s.head<7>(), s.tail<7>(), U::Zero());
      return d;
    };
    const auto drift = [&](int n) {
      State s;
      s.head<7>() = q0;
      s.tail<7>() = v0;
      const double E0 = total_energy(m, q0, v0);
      for (int i = 0; i < n; ++i) s = rk4_step(f, s, 0.5 / n);
      return std::abs(total_energy(m, s.head<7>(), s.tail<7>()) - E0) / std::abs(E0);
    };
    const double d1 = drift(250), d2 = drift(500);
    CHECK_MSG(d1 < 1e-6, "energy drift " << d1);
    CHECK_MSG(d2 < d1 / 8.0, "drift " << d1 << " then " << d2);
    // With torque, power balance: dE/dt = u . qdot_actuated.
    const U u(10.0, -5.0, 3.0, 7.0);
    const Q a = flight_acceleration(m, q0, v0, u);
    const double h = 1e-6;
    const double dE = (total_energy(m, q0 + h * v0, v0 + h * a) - total_energy(m, q0 - h * v0, v0 - h * a)) / (2 * h);
    CHECK_NEAR(dE, u.dot(v0.tail<4>()), 1e-5);
  }

  // Stance: the toe's acceleration is zero, M qddot + h = B u + J^T F, and affine in u.
  for (int trial = 0; trial < 5; ++trial) {
    const Q q = random_q(rng), v = random_qdot(rng);
    U u;
    for (int i = 0; i < 4; ++i) u(i) = uniform(rng, -50, 50);
    const StanceAcceleration s = stance_dynamics(m, q, v, u);
    const Jac J = toe_jacobian(m, q, Leg::right);
    const Vec2 toe_acc = J * s.qddot + toe_jdot_qdot(m, q, v, Leg::right);
    CHECK_MATRIX_NEAR(toe_acc, Vec2::Zero(), 1e-9);
    // (Eigen expressions holding temporaries must be evaluated before CHECK_MATRIX_NEAR binds them.)
    const Q lhs = mass_matrix(m, q) * s.qddot + nonlinear_effects(m, q, v);
    const Q rhs = input_matrix() * u + J.transpose() * s.force;
    CHECK_MATRIX_NEAR(lhs, rhs, 1e-9);
  }
  // Newton on the whole robot: total mass times COM acceleration = F + m g (v = 0, so a_com = J_com qddot).
  {
    const Q q = q_gait();
    const StanceAcceleration s = stance_dynamics(m, q, Q::Zero(), U(5.0, -3.0, 2.0, 1.0));
    Eigen::Matrix<double, 2, 7> Jc;
    for (int i = 0; i < 7; ++i) {
      Q dq = Q::Zero();
      dq(i) = fd;
      Jc.col(i) = (center_of_mass(m, q + dq) - center_of_mass(m, q - dq)) / (2 * fd);
    }
    const Vec2 lhs = m.total_mass() * Jc * s.qddot;
    const Vec2 rhs = s.force - Vec2(0.0, m.total_mass() * m.gravity);
    CHECK_MATRIX_NEAR(lhs, rhs, 1e-6);
  }
  CHECK_THROWS(flight_acceleration(m, Q::Constant(std::nan("")), Q::Zero(), U::Zero()));
  return minnorm_test::report();
}
