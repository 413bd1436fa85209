// Fully actuated double pendulum with point masses at the ends of massless rods, upright at x = 0
// (Westenbroek et al., CDC 2020, sec. IV-A; the dynamics as in the authors' earlier public code
// HJReachability/learning_feedback_linearization): M(q) qdd + C(q, qd) qd + G(q) = u,
// state x = (q1, q2, q1d, q2d), q1 from the upward vertical, q2 relative to link 1.
#pragma once

#include <cmath>

#include "minnorm/core/concepts.hpp"
#include "minnorm/core/require.hpp"
#include "minnorm/core/types.hpp"

namespace minnorm {

struct DoublePendulumParams {
  double m1 = 1, m2 = 1, l1 = 1, l2 = 1, g = 9.81;
};

class DoublePendulum {
 public:
  static constexpr int nx = 4, nu = 2;
  using State = Vector<4>;
  using Input = Vector<2>;

  explicit DoublePendulum(DoublePendulumParams p = {}) : p_(p) {
    MINNORM_REQUIRE(p.m1 > 0 && p.m2 > 0 && p.l1 > 0 && p.l2 > 0,
                    "DoublePendulum: masses and lengths must be > 0, got m1 ", p.m1, " m2 ", p.m2, " l1 ", p.l1, " l2 ",
                    p.l2);
  }
  // The paper's pair: true plant (all 1) and the half-size model (all 0.5).
  static DoublePendulum truth() { return DoublePendulum({1, 1, 1, 1, 9.81}); }
  static DoublePendulum half_model() { return DoublePendulum({0.5, 0.5, 0.5, 0.5, 9.81}); }

  Matrix<2, 2> mass_matrix(const State& x) const {
    const double c2 = std::cos(x(1)), m2l1l2 = p_.m2 * p_.l1 * p_.l2, m2l2l2 = p_.m2 * p_.l2 * p_.l2;
    Matrix<2, 2> M;
    M(0, 0) = (p_.m1 + p_.m2) * p_.l1 * p_.l1 + m2l2l2 + 2 * m2l1l2 * c2;
    M(0, 1) = M(1, 0) = m2l2l2 + m2l1l2 * c2;
    M(1, 1) = m2l2l2;
    return M;
  }
  // C(q, qd) qd + G(q): everything but M qdd and u.
  Vector<2> bias(const State& x) const {
    const double s2 = std::sin(x(1)), m2l1l2 = p_.m2 * p_.l1 * p_.l2, q1d = x(2), q2d = x(3);
    const double s12 = std::sin(x(0) + x(1));
    Vector<2> h;
    h(0) = -m2l1l2 * s2 * (2 * q1d * q2d + q2d * q2d) - (p_.m1 + p_.m2) * p_.g * p_.l1 * std::sin(x(0)) -
           p_.m2 * p_.g * p_.l2 * s12;
    h(1) = m2l1l2 * s2 * q1d * q1d - p_.m2 * p_.g * p_.l2 * s12;
    return h;
  }
  State f(const State& x) const {
    State xd;
    xd.head<2>() = x.tail<2>();
    xd.tail<2>() = mass_matrix(x).ldlt().solve(-bias(x));
    return xd;
  }
  Matrix<4, 2> g(const State& x) const {
    Matrix<4, 2> G = Matrix<4, 2>::Zero();
    G.bottomRows<2>() = mass_matrix(x).inverse();
    return G;
  }
  State dynamics(const State& x, const Input& u) const {
    State xd;
    xd.head<2>() = x.tail<2>();
    xd.tail<2>() = mass_matrix(x).ldlt().solve(u - bias(x));
    return xd;
  }
  // Total mechanical energy (kinetic + potential, zero potential at the pivot); conserved for u = 0.
  double energy(const State& x) const {
    const Vector<2> qd = x.tail<2>();
    const double kin = 0.5 * qd.dot(mass_matrix(x) * qd);
    const double pot = (p_.m1 + p_.m2) * p_.g * p_.l1 * std::cos(x(0)) + p_.m2 * p_.g * p_.l2 * std::cos(x(0) + x(1));
    return kin + pot;
  }
  const DoublePendulumParams& params() const { return p_; }

 private:
  DoublePendulumParams p_;
};
static_assert(ControlAffineSystem<DoublePendulum>);

}  // namespace minnorm
