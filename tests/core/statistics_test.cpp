// Summary statistics: the median of odd and even counts, unsorted input, an empty sample rejected; the
// spread (mean, extremes, quartiles).
#include "minnorm/core/statistics.hpp"
#include "check.hpp"

using namespace minnorm;

int main() {
  CHECK_NEAR(median({3.0}), 3.0, 0.0);
  CHECK_NEAR(median({5.0, -1.0, 2.0}), 2.0, 0.0);
  CHECK_NEAR(median({4.0, 1.0, 3.0, 2.0}), 2.5, 0.0);
  CHECK_NEAR(median({7.0, 7.0, 1.0, 9.0, 7.0, 0.0}), 7.0, 0.0);
  CHECK_NEAR(median({10.0, -10.0}), 0.0, 0.0);
  CHECK_THROWS(median({}));
  // spread: mean, extremes and interpolated quartiles of unsorted input; NaN for none.
  const Spread sp = spread({4.0, 1.0, 3.0, 2.0, 10.0});
  CHECK_NEAR(sp.mean, 4.0, 1e-12);
  CHECK(sp.min == 1.0 && sp.max == 10.0 && sp.median == 3.0);
  CHECK_NEAR(sp.q1, 2.0, 0.0);
  CHECK_NEAR(sp.q3, 4.0, 0.0);
  const Spread two = spread({1.0, 2.0});
  CHECK_NEAR(two.q1, 1.25, 1e-12);
  CHECK_NEAR(two.q3, 1.75, 1e-12);
  CHECK(std::isnan(spread({}).mean) && std::isnan(spread({}).max));
  return minnorm_test::report();
}
