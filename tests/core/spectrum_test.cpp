// Spectra: the DFT of any length against the plain O(N^2) sum; the power share above 50 Hz of signals
// whose answer is known (a 10 Hz sine: 0, a 200 Hz sine: 1, mixes: their power ratio), the mean removed,
// signals summed, and the edge cases (a bin exactly at the cut, a constant or too short signal).
#include "minnorm/core/spectrum.hpp"

#include <cstdio>

#include "check.hpp"
#include "minnorm/core/random.hpp"

using namespace minnorm;

namespace {
constexpr double kDt = 1e-3;  // 1 kHz, the walks' control rate
const double kPi = std::numbers::pi;

std::vector<double> sine(int n, double hz, double amplitude = 1, double offset = 0, double phase = 0) {
  std::vector<double> x(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i) x[static_cast<size_t>(i)] = offset + amplitude * std::sin(2 * kPi * hz * i * kDt + phase);
  return x;
}
std::vector<double> sum(std::vector<double> a, const std::vector<double>& b) {
  for (size_t i = 0; i < a.size(); ++i) a[i] += b[i];
  return a;
}

void dft_matches_the_sum() {
  Rng rng(7);
  for (int n : {1, 2, 3, 7, 8, 12, 64, 100, 257}) {
    std::vector<double> x(static_cast<size_t>(n));
    for (double& v : x) v = standard_normal(rng);
    const auto X = dft(x);
    double err = 0, scale = 0;
    for (int k = 0; k < n; ++k) {
      std::complex<double> s = 0;
      for (int i = 0; i < n; ++i) s += x[static_cast<size_t>(i)] * std::polar(1.0, -2 * kPi * k * i / n);
      err = std::max(err, std::abs(s - X[static_cast<size_t>(k)]));
      scale = std::max(scale, std::abs(s));
    }
    CHECK_MSG(err <= 1e-12 * std::max(1.0, scale), "N = " << n << ": max error " << err);
  }
}

void known_shares() {
  // Whole periods in the record: no leakage, the answers are exact up to round-off.
  const int n = 1000;  // 1 s
  const double s10 = power_share_above({sine(n, 10)}, kDt, 50), s200 = power_share_above({sine(n, 200)}, kDt, 50);
  std::printf("1 s at 1 kHz: share above 50 Hz of a 10 Hz sine %.3g, of a 200 Hz sine %.15g\n", s10, s200);
  CHECK_NEAR(s10, 0.0, 1e-12);
  CHECK_NEAR(s200, 1.0, 1e-12);
  // Power a^2 / 2 per sine: amplitudes 1 and 0.5 give 0.125 / (0.5 + 0.125) = 0.2 above the cut.
  CHECK_NEAR(power_share_above({sum(sine(n, 10), sine(n, 200, 0.5, 0, 1.0))}, kDt, 50), 0.2, 1e-12);
  // The mean does not count: a large offset changes nothing.
  CHECK_NEAR(power_share_above({sum(sine(n, 10, 1, 40.0), sine(n, 200, 0.5))}, kDt, 50), 0.2, 1e-12);
  // Several signals: the bins are summed over them (one 10 Hz and one 200 Hz joint of equal power: 1/2;
  // amplitudes 1 and 3: 9/10).
  CHECK_NEAR(power_share_above({sine(n, 10), sine(n, 200)}, kDt, 50), 0.5, 1e-12);
  CHECK_NEAR(power_share_above({sine(n, 10, 1, -3.0), sine(n, 200, 3, 7.0)}, kDt, 50), 0.9, 1e-12);
  // The split of each signal adds: band_power of both equals the sum of the parts.
  BandPower p = band_power(sine(n, 10), kDt, 50);
  p += band_power(sine(n, 200), kDt, 50);
  CHECK_NEAR(p.above, band_power(sine(n, 200), kDt, 50).above, 1e-9);
  CHECK_NEAR(p.share(), 0.5, 1e-12);
  // Parseval: the total of a unit sine over N samples is N^2 / 2 (sum |X_k|^2 = N sum x^2).
  CHECK_NEAR(band_power(sine(n, 10), kDt, 50).total, 0.5 * n * n, 1e-6 * n * n);
  // A bin exactly at the cut is not above it; just above, it is.
  CHECK_NEAR(power_share_above({sine(n, 50)}, kDt, 50), 0.0, 1e-12);
  CHECK_NEAR(power_share_above({sine(n, 51)}, kDt, 50), 1.0, 1e-12);
}

void not_whole_periods() {
  // 4,321 samples (not a power of two, no whole number of periods): the rectangular window leaks a little
  // power across the cut, far less than the signal's.
  const int n = 4321;
  const double s10 = power_share_above({sine(n, 10, 1, 0, 0.3)}, kDt, 50);
  const double s200 = power_share_above({sine(n, 200, 1, 0, 0.3)}, kDt, 50);
  const double mix = power_share_above({sum(sine(n, 10.3), sine(n, 200.7, 0.5))}, kDt, 50);
  std::printf("4321 samples: 10 Hz %.3g, 200 Hz 1 - %.3g, mix %.6f (0.2 without leakage)\n", s10, 1 - s200, mix);
  CHECK(s10 >= 0 && s10 < 1e-3);
  CHECK(s200 <= 1 && s200 > 1 - 1e-3);
  CHECK_NEAR(mix, 0.2, 2e-3);
}

void edge_cases() {
  CHECK(std::isnan(power_share_above({std::vector<double>(100, 3.0)}, kDt, 50)));  // constant: no power
  CHECK(std::isnan(power_share_above({{1.0}}, kDt, 50)));
  CHECK(std::isnan(power_share_above({}, kDt, 50)));
  CHECK(dft({}).empty());
  CHECK_THROWS(band_power({1.0, 2.0}, 0.0, 50));
  CHECK_THROWS(band_power({1.0, 2.0}, kDt, -1));
}
}  // namespace

int main() {
  dft_matches_the_sum();
  known_shares();
  not_whole_periods();
  edge_cases();
  return minnorm_test::report();
}
