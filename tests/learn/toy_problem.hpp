// A one-dimensional toy for the learners' tests: x' = x + dt (a x + b u), "CLF" V(x) = x (linear, so
// Delta~ is affine in u and the noise-smoothed hinge has a closed form), sigma(x) = k x^2,
// policy u = theta_0 x + theta_1 with W = [-1, 1] (P = 1, c = 1).
#pragma once

#include <algorithm>
#include <cmath>
#include <numbers>

#include "minnorm/core/types.hpp"

namespace toy {
using minnorm::Matrix;
using minnorm::MatrixX;
using minnorm::Vector;
using minnorm::VectorX;

inline constexpr double a = 0.5, b = 2.0, k = 1.0, dt = 0.1;

struct Plant {
  using State = Vector<1>;
  using Input = Vector<1>;
  double dt() const { return toy::dt; }
  State transition(const State& x, const Input& u) const { return State(x(0) + toy::dt * (a * x(0) + b * u(0))); }
};

struct LinearV {
  double value(const Vector<1>& x) const { return x(0); }
  Matrix<1, 1> gradient(const Vector<1>&) const { return Matrix<1, 1>::Ones(); }
  double sigma(const Vector<1>& x) const { return k * x(0) * x(0); }
};

struct Policy {
  using State = Vector<1>;
  using Input = Vector<1>;
  VectorX theta_ = VectorX::Zero(2);
  int num_params() const { return 2; }
  MatrixX features(const State& x) const {
    MatrixX F(1, 2);
    F << x(0), 1.0;
    return F;
  }
  Input offset(const State&) const { return Input::Zero(); }
  Input act(const State& x, const VectorX& th) const { return Input(th(0) * x(0) + th(1)); }
  Input act(const State& x) const { return act(x, theta_); }
  const VectorX& theta() const { return theta_; }
};

// d/dtheta of E_{x ~ U[-1,1]} E_w [ (u + w)^2 + lambda max(0, m(x) + b w) ], m = a x + b u + k x^2,
// by quadrature: E_w max(0, m + c w) = m Phi(m / sd) + sd phi(m / sd), sd = |b| s.
inline VectorX smoothed_gradient(const VectorX& th, double lambda, double s) {
  VectorX g = VectorX::Zero(2);
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    const double x = -1 + 2 * (i + 0.5) / n, u = th(0) * x + th(1);
    const double m = a * x + b * u + k * x * x, sd = std::abs(b) * s;
    const double Phi = 0.5 * std::erfc(-m / (sd * std::sqrt(2.0)));
    const double du = 2 * u + lambda * b * Phi;  // d/du of the smoothed pointwise loss
    g(0) += du * x, g(1) += du;
  }
  return g / n;
}

// The same with two-point smoothing, w = +-s: d/du = 2u + lambda (max(0, m + b s) - max(0, m - b s)) / (2 s).
inline VectorX two_point_gradient(const VectorX& th, double lambda, double s) {
  VectorX g = VectorX::Zero(2);
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    const double x = -1 + 2 * (i + 0.5) / n, u = th(0) * x + th(1);
    const double m = a * x + b * u + k * x * x;
    const double du = 2 * u + lambda * (std::max(0.0, m + b * s) - std::max(0.0, m - b * s)) / (2 * s);
    g(0) += du * x, g(1) += du;
  }
  return g / n;
}
}  // namespace toy
