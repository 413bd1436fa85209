// Closed-loop metrics: a stabilizing controller's V ratios fall; a controller that throws the state away (growing
// to huge values) counts as not stabilized, with NaN ratios, instead of being asked for inputs at overflowing states.
#include <cmath>

#include "check.hpp"
#include "minnorm/eval/controller_metrics.hpp"

using namespace minnorm;

using Integrator = detail::Integrator1;  // xdot = u

int main() {
  const detail::Bowl1 clf;  // V = sigma = x^2
  const std::vector<Vector<1>> starts{Vector<1>(0.5), Vector<1>(-0.3)};
  const auto good = [](const Vector<1>& x) -> Vector<1> { return -x; };
  // Grows x 1e3-fold per call; refuses (throws) once asked at a state past 1e13, as an overflowing law would.
  const auto wild = [](const Vector<1>& x) -> Vector<1> {
    MINNORM_REQUIRE(std::abs(x(0)) < 1e13, "asked at x = ", x(0));
    return x * 1e6;
  };
  const auto r = closed_loop_ratios(Integrator{}, good, clf, starts, {1.0, 2.0}, 1e-3);
  // Input held for 1 ms: x_{k+1} = (1 - dt) x_k exactly, so V(t) / V0 = (1 - dt)^(2 t / dt).
  CHECK_NEAR(r[0][0], std::pow(1 - 1e-3, 2000), 1e-9);
  CHECK_NEAR(r[1][1], std::pow(1 - 1e-3, 4000), 1e-9);
  CHECK(share_below(r, 0, 0.2) == 1.0);
  const auto w = closed_loop_ratios(Integrator{}, wild, clf, starts, {1.0, 2.0}, 1e-3);
  CHECK(std::isnan(w[0][0]) && std::isnan(w[1][1]) && share_below(w, 1, 0.1) == 0.0);
  const auto tr = simulate_closed_loop(Integrator{}, wild, starts[0], 1.0, 1e-3, 1);
  CHECK(tr.size() < 10u && diverged(tr.back().second));
  CHECK(!diverged(Vector<1>(3.0)) && diverged(Vector<1>(std::nan(""))) && diverged(Vector<1>(2e12)));
  return minnorm_test::report();
}
