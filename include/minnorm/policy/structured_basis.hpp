// Multipliers that carry the CLF's structure into a linear basis: the components of the model's
// min-norm input u_m(x) and of b_m(x)' / ||b_m(x)||^2 (b_m = grad V g_model), since the true
// u* = -a b' / ||b||^2 shares their direction and their ridges where b is small. Measured in this project
// on the double pendulum (least-squares fits of u* - u_m with 500 parameters): plain RBFs reach R_total 0.5,
// RBFs times the components of u_m 0.086.
#pragma once

#include <concepts>

#include "minnorm/core/types.hpp"

namespace minnorm {

// ModelController: the model's min-norm controller (control/min_norm_controller.hpp), whose solve(x, a, b) also
// returns the constraint a + b u <= 0 it solved.
template <class ModelController>
requires requires(const ModelController& m, const typename ModelController::State& x, double& a,
                  Matrix<1, ModelController::Input::RowsAtCompileTime>& b) {
  { m.solve(x, a, b).u } -> std::convertible_to<typename ModelController::Input>;
}
struct MinNormStructure {
  static constexpr int nu = ModelController::Input::RowsAtCompileTime;
  static constexpr int size = 2 * nu;
  using State = typename ModelController::State;

  ModelController model;
  // Keeps b' / (||b||^2 + floor) bounded near the surface where b = 0 (there a = 0 too, so
  // u* is bounded although this factor is not). Chosen small against ||b||^2 on most of W^c.
  double floor = 1e-3;

  Vector<size> operator()(const State& x) const {
    double a;
    Matrix<1, nu> b;
    Vector<size> m;
    m.template head<nu>() = model.solve(x, a, b).u;
    m.template tail<nu>() = b.transpose() / (b.squaredNorm() + floor);
    return m;
  }
};

}  // namespace minnorm
