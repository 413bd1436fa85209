// Summary statistics: the median of odd and even counts, unsorted input, an empty sample rejected.
#include "check.hpp"
#include "minnorm/core/statistics.hpp"

using namespace minnorm;

int main() {
  CHECK_NEAR(median({3.0}), 3.0, 0.0);
  CHECK_NEAR(median({5.0, -1.0, 2.0}), 2.0, 0.0);
  CHECK_NEAR(median({4.0, 1.0, 3.0, 2.0}), 2.5, 0.0);
  CHECK_NEAR(median({7.0, 7.0, 1.0, 9.0, 7.0, 0.0}), 7.0, 0.0);
  CHECK_NEAR(median({10.0, -10.0}), 0.0, 0.0);
  CHECK_THROWS(median({}));
  return minnorm_test::report();
}
