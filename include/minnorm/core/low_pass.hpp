// A first-order low-pass filter of a sampled vector signal, y_k = y_{k-1} + a (x_k - y_{k-1}) with
// a = 1 - exp(-2 pi f_c T): the discrete form of 1 / (1 + s / (2 pi f_c)) at sample period T. The first sample
// passes through (no start-up transient from zero). Used on what a controller sees from noisy sensors.
#pragma once

#include <cmath>
#include <numbers>

#include <Eigen/Core>

#include "minnorm/core/require.hpp"

namespace minnorm {

// The weight a of the newest sample, in (0, 1]: 1 passes the signal unchanged.
inline double low_pass_weight(double cutoff_hz, double period) {
  MINNORM_REQUIRE(cutoff_hz > 0 && std::isfinite(cutoff_hz) && period > 0 && std::isfinite(period),
                  "low-pass filter: cut-off ", cutoff_hz, " Hz and period ", period, " s must be positive");
  return 1 - std::exp(-2 * std::numbers::pi * cutoff_hz * period);
}

template <int N>
class LowPass {
 public:
  using Vector = Eigen::Matrix<double, N, 1>;
  LowPass(double cutoff_hz, double period) : a_(low_pass_weight(cutoff_hz, period)) {}

  // Filters the next sample and returns the filtered value.
  const Vector& operator()(const Vector& x) {
    if (started_) {
      y_ += a_ * (x - y_);
    } else {
      y_ = x, started_ = true;
    }
    return y_;
  }
  double weight() const { return a_; }
  // Steady-state variance of the output over that of white noise at the input: a / (2 - a).
  double noise_variance_ratio() const { return a_ / (2 - a_); }

 private:
  double a_;
  Vector y_ = Vector::Zero();
  bool started_ = false;
};

}  // namespace minnorm
