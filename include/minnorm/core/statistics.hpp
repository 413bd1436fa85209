// Summary statistics of a sample, shared by the experiment summaries and the benchmark apps
// (medians are what we quote: the machines are shared and noisy).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

#include "minnorm/core/require.hpp"

namespace minnorm {

// The median; for an even count, the mean of the two middle values.
inline double median(std::vector<double> v) {
  MINNORM_REQUIRE(!v.empty(), "median of an empty sample");
  const size_t m = v.size() / 2;
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(m), v.end());
  if (v.size() % 2) return v[m];
  return 0.5 * (*std::max_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(m)) + v[m]);
}

// Quantile p in [0, 1] of an ascending sample, with linear interpolation between order statistics.
inline double sorted_quantile(const std::vector<double>& v, double p) {
  MINNORM_REQUIRE(!v.empty() && p >= 0 && p <= 1, "quantile: ", v.size(), " values, p ", p);
  const double x = p * static_cast<double>(v.size() - 1);
  const size_t i = static_cast<size_t>(x);
  const double w = x - static_cast<double>(i);
  return i + 1 < v.size() ? (1 - w) * v[i] + w * v[i + 1] : v[i];
}
// The same of any sample.
inline double quantile(std::vector<double> v, double p) {
  std::sort(v.begin(), v.end());
  return sorted_quantile(v, p);
}

struct Quartiles {
  double q1 = 0, median = 0, q3 = 0;
};
inline Quartiles quartiles(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return {sorted_quantile(v, 0.25), sorted_quantile(v, 0.5), sorted_quantile(v, 0.75)};
}

// Mean, extremes and quartiles of a sample (all NaN for an empty one).
struct Spread {
  double mean = std::nan(""), min = std::nan(""), q1 = std::nan(""), median = std::nan(""), q3 = std::nan(""),
         max = std::nan("");
};
inline Spread spread(std::vector<double> v) {
  Spread s;
  if (v.empty()) return s;
  std::sort(v.begin(), v.end());
  double sum = 0;
  for (double x : v) sum += x;
  s.mean = sum / static_cast<double>(v.size());
  s.min = v.front(), s.max = v.back();
  s.q1 = sorted_quantile(v, 0.25), s.median = sorted_quantile(v, 0.5), s.q3 = sorted_quantile(v, 0.75);
  return s;
}

}  // namespace minnorm
