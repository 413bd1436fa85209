// RK4: fourth order (error falls ~16x when dt halves) and exact for linear drift.
#include "minnorm/core/rk4.hpp"
#include "check.hpp"
#include "minnorm/core/types.hpp"

using minnorm::Vector;

int main() {
  const auto osc = [](const Vector<2>& s) { return Vector<2>(s(1), -s(0)); };
  const Vector<2> x0(1.0, 0.0);
  const double T = 2.0;
  const Vector<2> exact(std::cos(T), -std::sin(T));
  const double e1 = (minnorm::rk4_integrate(osc, x0, T, 20) - exact).norm();
  const double e2 = (minnorm::rk4_integrate(osc, x0, T, 40) - exact).norm();
  CHECK_MSG(e1 / e2 > 14.0 && e1 / e2 < 18.0, "error ratio " << e1 / e2);
  const auto drift = [](const Vector<1>&) { return Vector<1>(3.0); };
  CHECK_NEAR(minnorm::rk4_step(drift, Vector<1>(1.0), 0.5)(0), 2.5, 1e-14);
  CHECK_THROWS(minnorm::rk4_integrate(osc, x0, T, 0));
  return minnorm_test::report();
}
