// Summary statistics of a sample, shared by the experiment summaries and the benchmark apps
// (medians are what we quote: the machines are shared and noisy).
#pragma once

#include <algorithm>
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

}  // namespace minnorm
