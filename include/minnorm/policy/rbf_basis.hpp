// Gaussian radial basis functions phi_k(x) = exp(-||z - c_k||^2 / (2 w^2)) over the unit-ball
// coordinates z of W^c (so one width fits the ellipsoid), centres drawn uniformly in W^c from a seed.
// Width is given in units of the mean centre spacing s = (vol(ball) / K)^(1/N).
#pragma once

#include <cmath>
#include <numbers>

#include "minnorm/core/ellipsoid_sampling.hpp"

namespace minnorm {

template <int N>
class RbfBasis {
 public:
  RbfBasis(const EllipsoidSampler<N>& region, int count, double width_in_spacings, std::uint64_t seed)
      : whiten_(region.whitening()) {
    MINNORM_REQUIRE(count >= 1, "RbfBasis: count is ", count, ", expected >= 1");
    MINNORM_REQUIRE(width_in_spacings > 0, "RbfBasis: width is ", width_in_spacings, ", expected > 0");
    Rng rng(seed);
    centres_.resize(N, count);
    for (int k = 0; k < count; ++k) centres_.col(k) = region.whiten(region.sample(rng));
    // Volume of the unit N-ball: pi^(N/2) / Gamma(N/2 + 1).
    const double vol = std::pow(std::numbers::pi, N / 2.0) / std::tgamma(N / 2.0 + 1.0);
    spacing_ = std::pow(vol / count, 1.0 / N);
    width_ = width_in_spacings * spacing_;
    inv_two_w2_ = 1.0 / (2 * width_ * width_);
    centre_sq_ = centres_.colwise().squaredNorm().transpose();
  }

  int size() const { return static_cast<int>(centres_.cols()); }
  double width() const { return width_; }
  double spacing() const { return spacing_; }

  // phi(x) into out (resized to K if needed).
  void evaluate(const Vector<N>& x, VectorX& out) const {
    const Vector<N> z = whiten_ * x;
    // ||z - c||^2 = ||z||^2 - 2 c'z + ||c||^2, as one matrix-vector product.
    out.noalias() = centres_.transpose() * z;
    out = ((2.0 * out.array() - centre_sq_.array() - z.squaredNorm()) * inv_two_w2_).exp();
  }
  VectorX evaluate(const Vector<N>& x) const {
    VectorX out(size());
    evaluate(x, out);
    return out;
  }

 private:
  Matrix<N, N> whiten_;
  Eigen::Matrix<double, N, Eigen::Dynamic> centres_;
  VectorX centre_sq_;
  double spacing_ = 0, width_ = 0, inv_two_w2_ = 0;
};

}  // namespace minnorm
