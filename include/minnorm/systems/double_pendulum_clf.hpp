// The paper's CLF for the upright double pendulum: V = x' P x with P = [[1.5 I, 0.5 I], [0.5 I, 0.5 I]],
// sigma(x) = x' x, level c = 2 (Westenbroek et al. IV-A). With s = q + qdot, L_g V = s' M^-1.
#pragma once

#include "minnorm/clf/quadratic_clf.hpp"

namespace minnorm {

inline QuadraticClf<4> double_pendulum_clf(double c = 2.0) {
  Matrix<4, 4> P = Matrix<4, 4>::Zero();
  const Matrix<2, 2> I = Matrix<2, 2>::Identity();
  P.topLeftCorner<2, 2>() = 1.5 * I;
  P.topRightCorner<2, 2>() = 0.5 * I;
  P.bottomLeftCorner<2, 2>() = 0.5 * I;
  P.bottomRightCorner<2, 2>() = 0.5 * I;
  return QuadraticClf<4>(P, Matrix<4, 4>::Identity(), c);
}

}  // namespace minnorm
