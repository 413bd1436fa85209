// Uniform samples in the ellipsoid W^c = {x : x' P x <= c}, the set on which the paper's loss is an
// expectation. With P = L L' (Cholesky): x = sqrt(c) L^-T z for z uniform in the unit ball.
#pragma once

#include <cmath>
#include <vector>

#include "minnorm/core/random.hpp"
#include "minnorm/core/require.hpp"

namespace minnorm {

template <int N>
class EllipsoidSampler {
 public:
  EllipsoidSampler(const Matrix<N, N>& P, double c) : c_(c) {
    MINNORM_REQUIRE(c > 0, "EllipsoidSampler: level c is ", c, ", expected > 0");
    Eigen::LLT<Matrix<N, N>> llt(P);
    MINNORM_REQUIRE(llt.info() == Eigen::Success, "EllipsoidSampler: P is not positive definite:\n", P);
    // x = sqrt(c) L^-T z  <=>  z = L' x / sqrt(c).
    to_x_ = std::sqrt(c) * llt.matrixU().solve(Matrix<N, N>::Identity());
    to_z_ = Matrix<N, N>(llt.matrixU()) / std::sqrt(c);
  }

  // z: a uniform point in the unit ball (Gaussian direction, radius U^(1/N)).
  Vector<N> sample(Rng& rng) const {
    Vector<N> z = normal_vector<N>(rng);
    const double r = std::pow(uniform01(rng), 1.0 / N);
    return to_x_ * (r / z.norm() * z);
  }
  std::vector<Vector<N>> sample(Rng& rng, int count) const {
    MINNORM_REQUIRE(count >= 0, "EllipsoidSampler: count is ", count);
    std::vector<Vector<N>> xs;
    xs.reserve(count);
    for (int i = 0; i < count; ++i) xs.push_back(sample(rng));
    return xs;
  }
  // Maps x to the unit-ball coordinates z (||z|| <= 1 inside W^c).
  Vector<N> whiten(const Vector<N>& x) const { return to_z_ * x; }
  const Matrix<N, N>& whitening() const { return to_z_; }
  double level() const { return c_; }

 private:
  double c_;
  Matrix<N, N> to_x_, to_z_;
};

}  // namespace minnorm
