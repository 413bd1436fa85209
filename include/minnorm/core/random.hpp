// Seeded randomness: every stochastic function takes a generator; no global random state.
// Gaussian draws use our own Box-Muller so numbers do not depend on the standard library's
// distribution implementation (the same seed gives the same numbers with any toolchain).
#pragma once

#include <cmath>
#include <cstdint>
#include <numbers>
#include <random>

#include "minnorm/core/types.hpp"

namespace minnorm {

using Rng = std::mt19937_64;

// Uniform in [0, 1), 53 random bits.
inline double uniform01(Rng& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

inline double uniform(Rng& rng, double lo, double hi) { return lo + (hi - lo) * uniform01(rng); }

// Standard normal by Box-Muller (one value per call; simple and reproducible).
inline double standard_normal(Rng& rng) {
  double u1 = uniform01(rng);
  while (u1 <= 0.0) u1 = uniform01(rng);
  const double u2 = uniform01(rng);
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
}

template <class Derived>
void fill_normal(Eigen::MatrixBase<Derived>& out, Rng& rng, double stddev = 1.0) {
  for (Eigen::Index j = 0; j < out.cols(); ++j)
    for (Eigen::Index i = 0; i < out.rows(); ++i) out(i, j) = stddev * standard_normal(rng);
}

template <int N>
Vector<N> normal_vector(Rng& rng, int n = N, double stddev = 1.0) {
  Vector<N> v(n);
  fill_normal(v, rng, stddev);
  return v;
}

// A child seed derived from a parent seed and a stream index (splitmix64), so parallel or
// separate uses of randomness stay independent of each other and of thread count.
inline std::uint64_t derive_seed(std::uint64_t seed, std::uint64_t stream) {
  std::uint64_t z = seed + 0x9E3779B97F4A7C15ull * (stream + 1);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

}  // namespace minnorm
