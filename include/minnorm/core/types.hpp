// Eigen aliases used throughout: fixed sizes where a system fixes them, dynamic elsewhere.
#pragma once

#include <Eigen/Dense>

namespace minnorm {

template <int N>
using Vector = Eigen::Matrix<double, N, 1>;
template <int R, int C>
using Matrix = Eigen::Matrix<double, R, C>;
using VectorX = Eigen::VectorXd;
using MatrixX = Eigen::MatrixXd;

}  // namespace minnorm
