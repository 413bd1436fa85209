// Period one or two of a hybrid orbit (a walk) from its Poincare-section states x_k, one per step: the change
// ||x_k - x_{k-1}|| beside ||x_k - x_{k-2}||. Period one has both small; period two (alternating between two
// states) a small k-2 change while the k-1 change is not; anything else is neither (drift, chaos, longer periods).
#pragma once

#include <cmath>
#include <vector>

#include "minnorm/core/require.hpp"
#include "minnorm/core/statistics.hpp"

namespace minnorm {

enum class Period { unknown, one, two, neither };

inline const char* period_name(Period p) {
  switch (p) {
    case Period::unknown:
      return "unknown";
    case Period::one:
      return "one";
    case Period::two:
      return "two";
    case Period::neither:
      return "neither";
  }
  return "unknown";
}

struct PeriodCheck {
  double change1 = std::nan(""), change2 = std::nan("");  // medians of the k-1 and k-2 changes
  Period period = Period::unknown;
};

// change1, change2: the k-1 and k-2 changes over the same steps (the transient left out). With their
// medians c1 and c2: period one if c1 <= tol; period two if c1 > tol and c2 <= min(tol, c1 / 2) (the
// orbit returns to within tol of the state two steps back, and is at least twice as far from the state
// one step back); neither otherwise; unknown when either has fewer than min_count entries.
inline PeriodCheck classify_period(const std::vector<double>& change1, const std::vector<double>& change2,
                                   double tol = 0.01, int min_count = 4) {
  MINNORM_REQUIRE(tol > 0 && min_count >= 1, "classify_period: tol ", tol, ", min_count ", min_count);
  PeriodCheck c;
  if (!change1.empty()) c.change1 = median(change1);
  if (!change2.empty()) c.change2 = median(change2);
  const auto few = [&](const std::vector<double>& v) { return static_cast<int>(v.size()) < min_count; };
  if (few(change1) || few(change2)) return c;
  if (c.change1 <= tol)
    c.period = Period::one;
  else if (c.change2 <= std::min(tol, 0.5 * c.change1))
    c.period = Period::two;
  else
    c.period = Period::neither;
  return c;
}

}  // namespace minnorm
