// Period one or two from synthetic Poincare-section sequences: a fixed point with small noise is period
// one; an orbit alternating between two states is period two (small k-2 change, large k-1 change); a drift
// or large noise is neither; too few steps is unknown.
#include "minnorm/core/periodicity.hpp"

#include <Eigen/Core>

#include "check.hpp"
#include "minnorm/core/random.hpp"

using namespace minnorm;
using State = Eigen::Matrix<double, 14, 1>;

namespace {
// The k-lag changes of a sequence of section states, over the same steps (from the third state on).
std::vector<double> changes(const std::vector<State>& x, int lag) {
  std::vector<double> c;
  for (size_t k = 2; k < x.size(); ++k) c.push_back((x[k] - x[k - static_cast<size_t>(lag)]).norm());
  return c;
}
PeriodCheck check(const std::vector<State>& x, double tol = 0.01) {
  return classify_period(changes(x, 1), changes(x, 2), tol);
}
// n states: base + alternating offset (+d, -d, ...) + drift k v + white noise of std s per coordinate.
std::vector<State> orbit(int n, double d, double drift, double s, std::uint64_t seed) {
  Rng rng(seed);
  State base, dir, v;
  fill_normal(base, rng);
  fill_normal(dir, rng);
  fill_normal(v, rng);
  dir.normalize();
  v.normalize();
  std::vector<State> x;
  for (int k = 0; k < n; ++k) {
    State e;
    fill_normal(e, rng, s);
    x.push_back(base + (k % 2 ? d : -d) * dir + k * drift * v + e);
  }
  return x;
}
}  // namespace

int main() {
  // Period one: a fixed point seen through noise of 1e-4 per coordinate (changes about 5e-4).
  const PeriodCheck one = check(orbit(40, 0, 0, 1e-4, 1));
  CHECK(one.period == Period::one);
  CHECK(one.change1 < 1e-3 && one.change2 < 1e-3);
  // Period two: alternating 0.05 either side (k-1 change 0.1), the same noise: the k-2 change stays small.
  const PeriodCheck two = check(orbit(40, 0.05, 0, 1e-4, 2));
  CHECK(two.period == Period::two);
  CHECK_NEAR(two.change1, 0.1, 2e-3);
  CHECK(two.change2 < 1e-3);
  // An exact two-cycle with no noise at all.
  CHECK(check(orbit(10, 0.3, 0, 0, 3)).period == Period::two);
  // A small alternation (inside the tolerance) is period one: the walk returns within tol every step.
  CHECK(check(orbit(40, 0.002, 0, 1e-4, 4)).period == Period::one);
  // Neither: a steady drift of 0.05 per step (the k-2 change twice the k-1 change), or noise of 0.02 per
  // coordinate (both changes about 0.1).
  const PeriodCheck drift = check(orbit(40, 0, 0.05, 0, 5));
  CHECK(drift.period == Period::neither);
  CHECK_NEAR(drift.change2, 2 * drift.change1, 1e-9);
  CHECK(check(orbit(40, 0, 0, 0.02, 6)).period == Period::neither);
  // Period two under drift that keeps the k-2 change above the tolerance is neither.
  CHECK(check(orbit(40, 0.05, 0.006, 0, 7)).period == Period::neither);
  // The k-2 change must be small against the k-1 change too: c1 = 0.012 just above tol, c2 = 0.008.
  CHECK(classify_period({0.012, 0.012, 0.012, 0.012}, {0.008, 0.008, 0.008, 0.008}).period == Period::neither);
  CHECK(classify_period({0.03, 0.03, 0.03, 0.03}, {0.008, 0.008, 0.008, 0.008}).period == Period::two);
  // Medians, so one outlier step does not change the class.
  CHECK(classify_period({0.002, 0.003, 0.5, 0.002, 0.002}, {0.003, 0.004, 0.5, 0.003}).period == Period::one);
  // Too few steps: unknown, with the medians of what there is.
  const PeriodCheck few = check(orbit(5, 0, 0, 1e-4, 8));
  CHECK(few.period == Period::unknown);
  CHECK(std::isfinite(few.change1) && std::isfinite(few.change2));
  const PeriodCheck none = classify_period({}, {});
  CHECK(none.period == Period::unknown && std::isnan(none.change1) && std::isnan(none.change2));
  CHECK(std::string(period_name(Period::two)) == "two");
  CHECK_THROWS(classify_period({1.0}, {1.0}, 0.0));
  return minnorm_test::report();
}
