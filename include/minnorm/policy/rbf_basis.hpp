// Gaussian radial basis functions phi_k(x) = exp(-||z - c_k||^2 / (2 w^2)) over the unit-ball coordinates z of
// W^c (so one width fits the ellipsoid), centres drawn uniformly in W^c from a seed. Width is given in units of
// the mean centre spacing s = (vol(ball) / K)^(1/N). Evaluation allocates nothing: it runs every control period.
#pragma once

#include <cmath>
#include <numbers>

#include "minnorm/core/ellipsoid_sampling.hpp"

namespace minnorm {

template <int N>
class RbfBasis {
 public:
  // Centres in whitened coordinates, one per row (K x N).
  using Centres = Eigen::Matrix<double, Eigen::Dynamic, N>;

  RbfBasis(const EllipsoidSampler<N>& region, int count, double width_in_spacings, std::uint64_t seed)
      : whiten_(region.whitening()) {
    MINNORM_REQUIRE(count >= 1, "RbfBasis: count is ", count, ", expected >= 1");
    MINNORM_REQUIRE(width_in_spacings > 0 && std::isfinite(width_in_spacings), "RbfBasis: width is ", width_in_spacings,
                    ", expected finite and > 0");
    Rng rng(seed);
    Centres c(count, N);
    for (int k = 0; k < count; ++k) c.row(k) = region.whiten(region.sample(rng)).transpose();
    set(std::move(c), width_in_spacings * spacing_of(count));
  }
  // A basis given explicitly (as saved in a controller file): whitening matrix, centres, width in z units.
  RbfBasis(const Matrix<N, N>& whitening, Centres centres, double width) : whiten_(whitening) {
    MINNORM_REQUIRE(centres.rows() >= 1, "RbfBasis: no centres");
    MINNORM_REQUIRE(centres.allFinite() && whitening.allFinite(), "RbfBasis: non-finite centres or whitening");
    MINNORM_REQUIRE(width > 0 && std::isfinite(width), "RbfBasis: width is ", width, ", expected finite and > 0");
    set(std::move(centres), width);
  }

  int size() const { return static_cast<int>(centres_.rows()); }
  double width() const { return width_; }  // in whitened (unit-ball) units
  double spacing() const { return spacing_of(size()); }
  const Centres& centres() const { return centres_; }
  const Matrix<N, N>& whitening() const { return whiten_; }

  // phi(x) into out, which must have size() entries.
  template <class Out>
  void evaluate(const Vector<N>& x, Out&& out) const {
    const Vector<N> z = whiten_ * x;
    // -||z - c||^2 / (2 w^2) = (2 c'z - ||c||^2 - ||z||^2) / (2 w^2): N axpys over the centre columns.
    out.noalias() = centres_ * (2.0 * inv_two_w2_ * z);
    out = (out.array() - (centre_sq_.array() + z.squaredNorm()) * inv_two_w2_).exp();
  }
  VectorX evaluate(const Vector<N>& x) const {
    VectorX out(size());
    evaluate(x, out);
    return out;
  }

 private:
  // Mean spacing of K centres in the unit N-ball: (vol / K)^(1/N), vol = pi^(N/2) / Gamma(N/2 + 1).
  static double spacing_of(int count) {
    const double vol = std::pow(std::numbers::pi, N / 2.0) / std::tgamma(N / 2.0 + 1.0);
    return std::pow(vol / count, 1.0 / N);
  }
  void set(Centres c, double width) {
    centres_ = std::move(c);
    width_ = width;
    inv_two_w2_ = 1.0 / (2 * width_ * width_);
    centre_sq_ = centres_.rowwise().squaredNorm();
  }

  Matrix<N, N> whiten_;
  Centres centres_;
  VectorX centre_sq_;
  double width_ = 0, inv_two_w2_ = 0;
};

}  // namespace minnorm
