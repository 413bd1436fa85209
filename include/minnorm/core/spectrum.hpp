// Power spectra of sampled signals without a dependency: an exact N-point DFT of any length (radix-2 FFT,
// Bluestein's chirp-z for other lengths) and the share of a signal's power above a cut-off frequency,
// e.g. how much of a 1 kHz torque record is chatter above 50 Hz.
#pragma once

#include <cmath>
#include <complex>
#include <cstddef>
#include <numbers>
#include <vector>

#include "minnorm/core/require.hpp"

namespace minnorm {

namespace detail {
// In-place radix-2 FFT, a.size() a power of two; inverse: conjugate twiddles, no 1/N.
inline void fft_pow2(std::vector<std::complex<double>>& a, bool inverse) {
  const std::size_t n = a.size();
  for (std::size_t i = 1, j = 0; i < n; ++i) {
    std::size_t bit = n >> 1;
    for (; j & bit; bit >>= 1) j ^= bit;
    j ^= bit;
    if (i < j) std::swap(a[i], a[j]);
  }
  // Twiddles exp(-+2 pi i k / n) once; a stage of length len uses every (n / len)-th.
  std::vector<std::complex<double>> w(n / 2);
  const double ang = (inverse ? 2 : -2) * std::numbers::pi / static_cast<double>(n);
  for (std::size_t k = 0; k < n / 2; ++k) w[k] = std::polar(1.0, ang * static_cast<double>(k));
  for (std::size_t len = 2; len <= n; len <<= 1) {
    const std::size_t stride = n / len;
    for (std::size_t i = 0; i < n; i += len)
      for (std::size_t k = 0; k < len / 2; ++k) {
        const std::complex<double> u = a[i + k], v = a[i + k + len / 2] * w[k * stride];
        a[i + k] = u + v;
        a[i + k + len / 2] = u - v;
      }
  }
}
}  // namespace detail

// X_k = sum_n x_n exp(-2 pi i k n / N), k = 0..N-1, for any N (exact up to round-off).
inline std::vector<std::complex<double>> dft(const std::vector<double>& x) {
  const std::size_t n = x.size();
  std::vector<std::complex<double>> out(n);
  if (n == 0) return out;
  if ((n & (n - 1)) == 0) {
    for (std::size_t i = 0; i < n; ++i) out[i] = x[i];
    detail::fft_pow2(out, false);
    return out;
  }
  // Bluestein: k n = (k^2 + n^2 - (k - n)^2) / 2 turns the DFT into a convolution with the chirp
  // exp(i pi m^2 / N), done by FFTs of a power-of-two length m >= 2N - 1.
  std::size_t m = 1;
  while (m < 2 * n - 1) m <<= 1;
  std::vector<std::complex<double>> chirp(n), a(m), b(m);
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t i2 = (i * i) % (2 * n);  // exp(i pi i^2 / N) has period 2N in i^2: no loss for large i
    chirp[i] = std::polar(1.0, std::numbers::pi * static_cast<double>(i2) / static_cast<double>(n));
    a[i] = x[i] * std::conj(chirp[i]);
  }
  b[0] = chirp[0];
  for (std::size_t i = 1; i < n; ++i) b[i] = b[m - i] = chirp[i];
  detail::fft_pow2(a, false);
  detail::fft_pow2(b, false);
  for (std::size_t i = 0; i < m; ++i) a[i] *= b[i];
  detail::fft_pow2(a, true);
  for (std::size_t k = 0; k < n; ++k) out[k] = std::conj(chirp[k]) * a[k] / static_cast<double>(m);
  return out;
}

// A signal's power split at a frequency: `above` sums |X_k|^2 over the bins whose frequency
// min(k, N - k) / (N dt) is strictly above the cut, `total` over all bins (the mean removed first, so
// the constant part counts in neither). Sums of several signals add.
struct BandPower {
  double above = 0, total = 0;
  BandPower& operator+=(const BandPower& o) {
    above += o.above, total += o.total;
    return *this;
  }
  // above / total; NaN when there is no power (a constant or empty signal).
  double share() const { return total > 0 ? above / total : std::nan(""); }
};

inline BandPower band_power(const std::vector<double>& x, double dt, double f_cut) {
  MINNORM_REQUIRE(dt > 0 && f_cut >= 0, "band_power: dt ", dt, ", f_cut ", f_cut);
  BandPower p;
  const std::size_t n = x.size();
  if (n < 2) return p;
  double mean = 0;
  for (double v : x) mean += v;
  mean /= static_cast<double>(n);
  std::vector<double> c(n);
  for (std::size_t i = 0; i < n; ++i) c[i] = x[i] - mean;
  const std::vector<std::complex<double>> X = dft(c);
  const double df = 1.0 / (static_cast<double>(n) * dt);
  for (std::size_t k = 1; k < n; ++k) {
    const double pk = std::norm(X[k]);
    p.total += pk;
    if (static_cast<double>(std::min(k, n - k)) * df > f_cut) p.above += pk;
  }
  return p;
}

// The share of power above f_cut of several signals together (each with its own mean removed): the
// bins above the cut summed over the signals, over the total summed over the signals.
inline double power_share_above(const std::vector<std::vector<double>>& signals, double dt, double f_cut) {
  BandPower p;
  for (const std::vector<double>& x : signals) p += band_power(x, dt, f_cut);
  return p.share();
}

}  // namespace minnorm
