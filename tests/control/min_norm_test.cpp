// Min-norm solvers: closed form vs bounded with loose bounds, vs brute force on a grid, and the
// KKT conditions of the bounded solution on random problems.
#include "minnorm/control/min_norm.hpp"
#include "check.hpp"
#include "minnorm/core/random.hpp"

using namespace minnorm;

// KKT of min ||u||^2 s.t. a + b u <= 0, lo <= u <= hi, with multiplier nu.
static bool kkt_ok(double a, const Matrix<1, 3>& b, const Vector<3>& lo, const Vector<3>& hi, const MinNormResult<3>& r,
                   double tol) {
  const Vector<3>& u = r.u;
  if (((u - lo).array() < -tol).any() || ((u - hi).array() > tol).any()) return false;
  const double g = a + b.dot(u.transpose());
  if (g > tol) return false;
  if (r.multiplier < 0 || std::abs(r.multiplier * g) > tol * (1 + r.multiplier)) return false;
  // Stationarity: the gradient 2u + nu b^T may only push against active bounds.
  const Vector<3> grad = 2 * u + r.multiplier * b.transpose();
  for (int i = 0; i < 3; ++i) {
    const bool at_lo = u(i) <= lo(i) + tol, at_hi = u(i) >= hi(i) - tol;
    if (!at_lo && !at_hi && std::abs(grad(i)) > tol * (1 + r.multiplier)) return false;
    if (at_lo && !at_hi && grad(i) < -tol * (1 + r.multiplier)) return false;
    if (at_hi && !at_lo && grad(i) > tol * (1 + r.multiplier)) return false;
  }
  return true;
}

int main() {
  Rng rng(3);
  // Closed form satisfies the constraint with equality and is parallel to b.
  {
    const Matrix<1, 2> b(2.0, -1.0);
    const Vector<2> u = min_norm_closed_form<2>(5.0, b);
    CHECK_NEAR(5.0 + b.dot(u.transpose()), 0.0, 1e-12);
    CHECK_NEAR(u(0) / u(1), -2.0, 1e-12);
    CHECK(min_norm_closed_form<2>(-1.0, b).isZero());
    CHECK(min_norm_closed_form<2>(1.0, Matrix<1, 2>::Zero()).isZero());  // guarded, no division by 0
    CHECK(!min_norm_solve<2>(1.0, Matrix<1, 2>::Zero()).feasible);
  }
  int agree = 0, kkt = 0, brute = 0, infeasible_ok = 0, n_infeasible = 0;
  const int trials = 2000;
  for (int t = 0; t < trials; ++t) {
    const double a = uniform(rng, -2, 6);
    Matrix<1, 3> b;
    for (int i = 0; i < 3; ++i) b(i) = uniform(rng, -2, 2);
    // Loose box: same as the closed form.
    const Vector<3> big = Vector<3>::Constant(1e6);
    const auto r_loose = min_norm_bounded<3>(a, b, -big, big);
    if ((r_loose.u - min_norm_closed_form<3>(a, b)).norm() < 1e-9 * (1 + r_loose.u.norm())) ++agree;
    // Tight box.
    Vector<3> lo, hi;
    for (int i = 0; i < 3; ++i) lo(i) = -uniform(rng, 0.1, 2), hi(i) = uniform(rng, 0.1, 2);
    const auto r = min_norm_bounded<3>(a, b, lo, hi);
    if (r.feasible) {
      if (kkt_ok(a, b, lo, hi, r, 1e-9)) ++kkt;
      // Brute force on a grid: nothing feasible is smaller (up to the grid's resolution).
      double best = 1e300;
      const int G = 24;
      for (int i = 0; i <= G; ++i)
        for (int j = 0; j <= G; ++j)
          for (int k = 0; k <= G; ++k) {
            const Vector<3> u(lo(0) + (hi(0) - lo(0)) * i / G, lo(1) + (hi(1) - lo(1)) * j / G,
                              lo(2) + (hi(2) - lo(2)) * k / G);
            if (a + b.dot(u.transpose()) <= 0) best = std::min(best, u.squaredNorm());
          }
      if (r.u.squaredNorm() <= best + 1e-12) ++brute;
    } else {
      ++n_infeasible;
      // Infeasible: then even the most decreasing box corner violates the constraint.
      Vector<3> corner;
      for (int i = 0; i < 3; ++i) corner(i) = b(i) > 0 ? lo(i) : hi(i);
      if (a + b.dot(corner.transpose()) > 0 && (r.u - corner).norm() < 1e-12) ++infeasible_ok;
    }
  }
  CHECK_MSG(agree == trials, agree << " of " << trials);
  CHECK_MSG(kkt == trials - n_infeasible, kkt << " of " << trials - n_infeasible);
  CHECK_MSG(brute == trials - n_infeasible, brute << " of " << trials - n_infeasible);
  CHECK_MSG(infeasible_ok == n_infeasible && n_infeasible > 10, infeasible_ok << " of " << n_infeasible);
  CHECK_THROWS(min_norm_bounded<3>(1.0, Matrix<1, 3>::Ones(), Vector<3>::Ones(), Vector<3>::Zero()));
  return minnorm_test::report();
}
