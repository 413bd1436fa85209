// A user's program built with add_subdirectory(minnorm): a few headers, not the umbrella (find_package's consumer
// compiles that, and tests/umbrella too). The min-norm controller of the double pendulum meets its CLF constraint
// a + b u <= 0 and is the least-norm input that does; exits 0 when both hold.
#include <cmath>
#include <cstdio>

#include "minnorm/control/min_norm_controller.hpp"
#include "minnorm/systems/double_pendulum.hpp"
#include "minnorm/systems/double_pendulum_clf.hpp"

int main() {
  using namespace minnorm;
  const MinNormController u_star(DoublePendulum::truth(), double_pendulum_clf());
  const Vector<4> x(0.3, -0.2, 0.1, 0.05);
  double a = 0;
  Matrix<1, 2> b;
  const Vector<2> u = u_star.solve(x, a, b).u;
  const double slack = a + b.dot(u);
  // The least-norm input meeting a + b u <= 0 is -a b' / |b|^2 when a > 0, and 0 when a <= 0.
  const Vector<2> expected = a > 0 ? Vector<2>(-a * b.transpose() / b.squaredNorm()) : Vector<2>::Zero();
  std::printf("u = %g %g, a + b u = %g (a %g)\n", u(0), u(1), slack, a);
  return slack <= 1e-9 * (1 + std::abs(a)) && (u - expected).norm() <= 1e-9 * (1 + expected.norm()) ? 0 : 1;
}
