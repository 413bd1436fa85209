// Planar rigid-body dynamics of RABBIT (minnorm/rabbit/planar_dynamics.hpp): every quantity from the
// kinematics of points on the links, p = hip + sum_k d_k e(phi_k) with phi_k linear in q.
#include "minnorm/rabbit/planar_dynamics.hpp"

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <cmath>

#include "minnorm/core/require.hpp"

namespace minnorm::rabbit {

namespace {
Vec2 e(double phi) { return {std::sin(phi), std::cos(phi)}; }    // direction of a link
Vec2 de(double phi) { return {std::cos(phi), -std::sin(phi)}; }  // d e / d phi

// A point on the torso (d above the hip), on a femur (d from the hip) or on a tibia (d from the knee):
// position, Jacobian and Jdot qdot, all from p = hip + sum_k d_k e(phi_k) with phi_k linear in q.
enum class Body { torso, femur, tibia };
struct PointKinematics {
  Vec2 p;
  Jac J;
  Vec2 jdot_qdot;
};
PointKinematics point(const Model& m, const Q& q, const Q& qdot, Body body, Leg leg, double d) {
  PointKinematics k{Vec2(q(kX), q(kZ)), Jac::Zero(), Vec2::Zero()};
  k.J(0, kX) = 1.0;
  k.J(1, kZ) = 1.0;
  const auto add = [&](double phi, double phidot, double dist, int depth) {
    // depth 0: torso angle only; 1: + hip joint; 2: + knee joint.
    const int h = hip_index(leg);
    k.p += dist * e(phi);
    const Vec2 col = dist * de(phi);
    k.J.col(kTorso) += col;
    if (depth >= 1) k.J.col(h) += col;
    if (depth >= 2) k.J.col(h + 1) += col;
    k.jdot_qdot -= dist * e(phi) * phidot * phidot;
  };
  const int h = hip_index(leg);
  if (body == Body::torso) {
    add(q(kTorso), qdot(kTorso), d, 0);
    return k;
  }
  const double phi_f = q(kTorso) + q(h), phid_f = qdot(kTorso) + qdot(h);
  if (body == Body::femur) {
    add(phi_f, phid_f, d, 1);
    return k;
  }
  add(phi_f, phid_f, m.femur.length, 1);
  add(phi_f + q(h + 1), phid_f + qdot(h + 1), d, 2);
  return k;
}

// Rows of the angular-velocity Jacobian of a link (a 1x7 selector of the angles it sums).
Eigen::Matrix<double, 1, 7> angular_jacobian(Body body, Leg leg) {
  Eigen::Matrix<double, 1, 7> w = Eigen::Matrix<double, 1, 7>::Zero();
  w(kTorso) = 1.0;
  if (body != Body::torso) w(hip_index(leg)) = 1.0;
  if (body == Body::tibia) w(hip_index(leg) + 1) = 1.0;
  return w;
}

// Calls f(link, body, leg) for the five links.
template <class F>
void for_each_link(const Model& m, F&& f) {
  f(m.torso, Body::torso, Leg::right);
  for (Leg leg : {Leg::right, Leg::left}) {
    f(m.femur, Body::femur, leg);
    f(m.tibia, Body::tibia, leg);
  }
}
}  // namespace

Mat74 input_matrix() {
  Mat74 B = Mat74::Zero();
  B.bottomRows<4>().setIdentity();
  return B;
}

Mat7 mass_matrix(const Model& m, const Q& q) {
  Mat7 M = Mat7::Zero();
  const Q zero = Q::Zero();
  for_each_link(m, [&](const Link& l, Body b, Leg leg) {
    const auto k = point(m, q, zero, b, leg, l.com);
    const auto w = angular_jacobian(b, leg);
    M.noalias() += l.mass * k.J.transpose() * k.J + l.inertia * w.transpose() * w;
  });
  M.diagonal().tail<4>().array() += m.reflected_inertia();
  return M;
}

Q gravity_vector(const Model& m, const Q& q) {
  Q G = Q::Zero();
  const Q zero = Q::Zero();
  for_each_link(m, [&](const Link& l, Body b, Leg leg) {
    G += l.mass * m.gravity * point(m, q, zero, b, leg, l.com).J.row(1).transpose();
  });
  return G;
}

Q nonlinear_effects(const Model& m, const Q& q, const Q& qdot) {
  Q h = Q::Zero();
  for_each_link(m, [&](const Link& l, Body b, Leg leg) {
    const auto k = point(m, q, qdot, b, leg, l.com);
    h.noalias() += l.mass * k.J.transpose() * (k.jdot_qdot + Vec2(0.0, m.gravity));
  });
  return h;
}

double kinetic_energy(const Model& m, const Q& q, const Q& qdot) { return 0.5 * qdot.dot(mass_matrix(m, q) * qdot); }
double potential_energy(const Model& m, const Q& q) {
  double V = 0.0;
  const Q zero = Q::Zero();
  for_each_link(
      m, [&](const Link& l, Body b, Leg leg) { V += l.mass * m.gravity * point(m, q, zero, b, leg, l.com).p(1); });
  return V;
}
double total_energy(const Model& m, const Q& q, const Q& qdot) {
  return kinetic_energy(m, q, qdot) + potential_energy(m, q);
}

Vec2 toe_position(const Model& m, const Q& q, Leg leg) {
  return point(m, q, Q::Zero(), Body::tibia, leg, m.tibia.length).p;
}
Jac toe_jacobian(const Model& m, const Q& q, Leg leg) {
  return point(m, q, Q::Zero(), Body::tibia, leg, m.tibia.length).J;
}
Vec2 toe_jdot_qdot(const Model& m, const Q& q, const Q& qdot, Leg leg) {
  return point(m, q, qdot, Body::tibia, leg, m.tibia.length).jdot_qdot;
}
Vec2 knee_position(const Model& m, const Q& q, Leg leg) {
  return point(m, q, Q::Zero(), Body::femur, leg, m.femur.length).p;
}
Vec2 torso_top(const Model& m, const Q& q) { return point(m, q, Q::Zero(), Body::torso, Leg::right, m.torso.length).p; }
Vec2 center_of_mass(const Model& m, const Q& q) {
  Vec2 c = Vec2::Zero();
  for_each_link(m, [&](const Link& l, Body b, Leg leg) { c += l.mass * point(m, q, Q::Zero(), b, leg, l.com).p; });
  return c / m.total_mass();
}

Q flight_acceleration(const Model& m, const Q& q, const Q& qdot, const U& u) {
  MINNORM_CHECK_FINITE(q, "flight_acceleration: q");
  MINNORM_CHECK_FINITE(qdot, "flight_acceleration: qdot");
  MINNORM_CHECK_FINITE(u, "flight_acceleration: u");
  return mass_matrix(m, q).llt().solve(input_matrix() * u - nonlinear_effects(m, q, qdot));
}

StanceAffine stance_affine(const Model& m, const Q& q, const Q& qdot) {
  const auto toe = point(m, q, qdot, Body::tibia, Leg::right, m.tibia.length);
  const Eigen::LLT<Mat7> llt(mass_matrix(m, q));
  const Eigen::Matrix<double, 7, 2> MinvJt = llt.solve(toe.J.transpose());
  const Eigen::Matrix2d W = toe.J * MinvJt;  // J M^-1 J^T, positive definite
  const Eigen::Matrix2d Winv = W.inverse();
  StanceAffine s;
  const Q free0 = llt.solve(-nonlinear_effects(m, q, qdot));
  const Mat74 free_u = llt.solve(input_matrix());
  s.force0 = -Winv * (toe.J * free0 + toe.jdot_qdot);
  s.force_u = -Winv * (toe.J * free_u);
  s.qddot0 = free0 + MinvJt * s.force0;
  s.qddot_u = free_u + MinvJt * s.force_u;
  return s;
}

StanceAcceleration stance_dynamics(const Model& m, const Q& q, const Q& qdot, const U& u) {
  MINNORM_CHECK_FINITE(u, "stance_dynamics: u");
  const StanceAffine s = stance_affine(m, q, qdot);
  return {s.qddot0 + s.qddot_u * u, s.force0 + s.force_u * u};
}

}  // namespace minnorm::rabbit
