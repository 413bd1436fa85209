// The first-order low-pass filter: the first sample passes, the step response is 1 - (1 - a)^k, the
// gain at the cut-off is 1 / sqrt(2) (for f_c well below the sample rate), white noise comes out with the
// variance a / (2 - a) of its input's, and bad cut-offs are refused.
#include "minnorm/core/low_pass.hpp"

#include <cmath>
#include <cstdio>
#include <numbers>

#include "check.hpp"
#include "minnorm/core/random.hpp"

using namespace minnorm;

namespace {
constexpr double kDt = 1e-3;  // 1 kHz, the walks' control rate

void first_sample_and_step() {
  LowPass<2> f(30, kDt);
  CHECK_NEAR(f.weight(), 1 - std::exp(-2 * std::numbers::pi * 30 * kDt), 1e-15);
  const Eigen::Vector2d x0(3, -1);
  CHECK_MATRIX_NEAR(f(x0), x0, 0.0);  // no transient from zero
  const Eigen::Vector2d x1(4, 1);
  Eigen::Vector2d y = x0;
  for (int k = 1; k <= 50; ++k) {
    y = f(x1);
    const double left = std::pow(1 - f.weight(), k);  // share of the old value still in the output
    CHECK_MATRIX_NEAR(y, x1 + left * (x0 - x1), 1e-12);
  }
}

void gain_at_the_cut_off() {
  const double fc = 10;
  LowPass<1> f(fc, kDt);
  double peak = 0;
  for (int k = 0; k < 4000; ++k) {
    const double y = f(Eigen::Matrix<double, 1, 1>(std::sin(2 * std::numbers::pi * fc * k * kDt)))(0);
    if (k >= 2000) peak = std::max(peak, std::abs(y));  // after the transient
  }
  std::printf("gain at %g Hz: %.4f (1/sqrt 2 = %.4f)\n", fc, peak, 1 / std::sqrt(2.0));
  CHECK_NEAR(peak, 1 / std::sqrt(2.0), 0.01);
}

void white_noise_variance() {
  LowPass<1> f(30, kDt);
  Rng rng(3);
  double s = 0;
  const int n = 200'000;
  for (int k = 0; k < n; ++k) {
    const double y = f(Eigen::Matrix<double, 1, 1>(standard_normal(rng)))(0);
    s += y * y;
  }
  std::printf("output variance of unit white noise: %.4f (a / (2 - a) = %.4f)\n", s / n, f.noise_variance_ratio());
  CHECK_NEAR(s / n, f.noise_variance_ratio(), 0.03 * f.noise_variance_ratio());
}

void bad_cut_offs_refused() {
  CHECK_THROWS(LowPass<1>(0, kDt));
  CHECK_THROWS(LowPass<1>(-5, kDt));
  CHECK_THROWS(LowPass<1>(std::nan(""), kDt));
  CHECK_THROWS(LowPass<1>(30, 0));
}
}  // namespace

int main() {
  first_sample_and_step();
  gain_at_the_cut_off();
  white_noise_variance();
  bad_cut_offs_refused();
  return minnorm_test::report();
}
