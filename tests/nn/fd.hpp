// Central finite differences for the gradient checks of the nn/policy/learn tests (double only).
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <limits>

namespace minnorm_test {

// Numerical gradient of scalar f at x (f takes a const VectorXd&), step h.
template <class F>
Eigen::VectorXd fd_gradient(const F& f, Eigen::VectorXd x, double h = 1e-5) {
  Eigen::VectorXd g(x.size());
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    const double xi = x(i);
    x(i) = xi + h;
    const double fp = f(x);
    x(i) = xi - h;
    const double fm = f(x);
    x(i) = xi;
    g(i) = (fp - fm) / (2 * h);
  }
  return g;
}

// Crocoddyl-style tolerance: eps^(1/3) of double, relative to the gradient's size.
inline double fd_tolerance(const Eigen::VectorXd& g) {
  return std::cbrt(std::numeric_limits<double>::epsilon()) * std::max(1.0, g.cwiseAbs().maxCoeff());
}

}  // namespace minnorm_test
