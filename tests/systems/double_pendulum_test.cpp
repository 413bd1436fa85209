// Double pendulum physics: energy conserved with zero input; M symmetric positive definite;
// f + g u equals the direct dynamics; at rest hanging down the potential is -(m1+m2) g l1 - m2 g l2.
#include "minnorm/systems/double_pendulum.hpp"
#include "check.hpp"
#include "minnorm/core/random.hpp"
#include "minnorm/core/rk4.hpp"

using namespace minnorm;

int main() {
  const DoublePendulum p = DoublePendulum::truth();
  Rng rng(5);
  for (int t = 0; t < 10; ++t) {
    const Vector<4> x = normal_vector<4>(rng);
    const Vector<2> u = normal_vector<2>(rng);
    const Matrix<2, 2> M = p.mass_matrix(x);
    CHECK_NEAR(M(0, 1), M(1, 0), 0);
    CHECK((Eigen::SelfAdjointEigenSolver<Matrix<2, 2>>(M).eigenvalues().minCoeff() > 0));
    CHECK_MATRIX_NEAR(p.f(x) + p.g(x) * u, p.dynamics(x, u), 1e-10);
    // Energy: integrate 2 s with zero input at 1 ms.
    const auto xdot = [&](const Vector<4>& s) { return p.f(s); };
    const double e0 = p.energy(x), e1 = p.energy(rk4_integrate(xdot, x, 2.0, 2000));
    CHECK_MSG(std::abs(e1 - e0) < 1e-6 * (1 + std::abs(e0)), "energy drift " << e1 - e0);
  }
  Vector<4> down(std::acos(-1.0), 0, 0, 0);
  CHECK_NEAR(p.energy(down), -(2 * 9.81 + 9.81), 1e-12);
  // Upright is an equilibrium.
  CHECK(p.f(Vector<4>::Zero()).isZero());
  CHECK_THROWS(DoublePendulum({0, 1, 1, 1, 9.81}));
  return minnorm_test::report();
}
