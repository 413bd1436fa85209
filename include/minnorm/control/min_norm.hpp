// The min-norm problem: u* = argmin ||u||^2  s.t.  a + b u <= 0  (and optionally lo <= u <= hi),
// with a = L_f V + sigma and b = L_g V (Westenbroek et al. 2020, eq. for u*). Closed form without
// bounds; with a box, an exact solver over the multiplier's breakpoints (no iterative QP).
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <vector>

#include "minnorm/core/require.hpp"
#include "minnorm/core/types.hpp"

namespace minnorm {

template <int NU>
struct MinNormResult {
  Vector<NU> u;
  bool feasible = true;   // false: no u in the box satisfies a + b u <= 0; u then minimizes a + b u
  double multiplier = 0;  // KKT multiplier nu of the half-space (2u + nu b^T + box terms = 0)
};

// Below this ||b||^2 the half-space has no usable direction (b = 0 where a = 0 too on the
// pendulum's s = 0 surface); we then return u = 0 instead of dividing by a rounding error.
inline constexpr double kMinNormTinyB2 = 1e-20;

// Closed form: u = -a b^T / (b b^T) if a > 0, else 0.
template <int NU>
MinNormResult<NU> min_norm_solve(double a, const Matrix<1, NU>& b) {
  MINNORM_CHECK_FINITE(a, "min_norm_solve: a");
  MINNORM_CHECK_FINITE(b, "min_norm_solve: b");
  MinNormResult<NU> r{Vector<NU>::Zero(b.cols()), true, 0.0};
  if (a <= 0) return r;
  const double bb = b.squaredNorm();
  if (bb <= kMinNormTinyB2) {
    r.feasible = false;
    return r;
  }
  r.u = -(a / bb) * b.transpose();
  r.multiplier = 2 * a / bb;
  return r;
}

template <int NU>
Vector<NU> min_norm_closed_form(double a, const Matrix<1, NU>& b) {
  return min_norm_solve<NU>(a, b).u;
}

// Exact solution with a box. For a multiplier nu >= 0 the minimizer of ||u||^2 + nu (a + b u) over
// the box is u(nu) = clip(-nu b / 2, lo, hi); g(nu) = a + b u(nu) is piecewise linear and
// non-increasing, so we walk its sorted breakpoints and solve g(nu) = 0 on the right piece.
template <int NU>
MinNormResult<NU> min_norm_bounded(double a, const Matrix<1, NU>& b, const Vector<NU>& lo, const Vector<NU>& hi) {
  const int n = static_cast<int>(b.cols());
  MINNORM_REQUIRE(lo.size() == n && hi.size() == n, "min_norm_bounded: b has ", n, " entries, lo ", lo.size(), ", hi ",
                  hi.size());
  MINNORM_REQUIRE((lo.array() <= hi.array()).all(), "min_norm_bounded: lo > hi in some entry: lo = ", lo.transpose(),
                  ", hi = ", hi.transpose());
  MINNORM_CHECK_FINITE(a, "min_norm_bounded: a");
  MINNORM_CHECK_FINITE(b, "min_norm_bounded: b");
  auto u_of = [&](double nu) {
    Vector<NU> u(n);
    for (int i = 0; i < n; ++i) u(i) = std::clamp(-0.5 * nu * b(i), lo(i), hi(i));
    return u;
  };
  MinNormResult<NU> r{u_of(0.0), true, 0.0};
  double g = a + b.dot(r.u.transpose());
  if (g <= 0) return r;
  // Breakpoints where a coordinate enters or leaves its bound, sorted.
  std::array<double, 2 * (NU > 0 ? NU : 64)> bp_fixed{};
  std::vector<double> bp_dyn;
  double* bp = bp_fixed.data();
  if (NU <= 0 && 2 * n > static_cast<int>(bp_fixed.size())) {
    bp_dyn.resize(2 * n);
    bp = bp_dyn.data();
  }
  int nb = 0;
  for (int i = 0; i < n; ++i) {
    if (b(i) == 0) continue;
    for (double bound : {lo(i), hi(i)}) {
      const double nu = -2.0 * bound / b(i);
      if (nu > 0 && std::isfinite(nu)) bp[nb++] = nu;
    }
  }
  // Insertion sort: at most 2 NU entries, and std::sort trips a false -Warray-bounds in GCC 12.
  for (int i = 1; i < nb; ++i)
    for (int j = i; j > 0 && bp[j - 1] > bp[j]; --j) std::swap(bp[j - 1], bp[j]);
  double nu_prev = 0.0;
  for (int k = 0; k <= nb; ++k) {
    // On (nu_prev, nu_next) the free coordinates move linearly: g(nu) = g(nu_prev) - slope (nu - nu_prev).
    const double nu_next = k < nb ? bp[k] : std::numeric_limits<double>::infinity();
    const double mid = k < nb ? 0.5 * (nu_prev + nu_next) : nu_prev + 1.0;
    double slope = 0;
    for (int i = 0; i < n; ++i) {
      const double v = -0.5 * mid * b(i);
      if (v > lo(i) && v < hi(i)) slope += 0.5 * b(i) * b(i);
    }
    const double g_next = k < nb ? a + b.dot(u_of(nu_next).transpose()) : -std::numeric_limits<double>::infinity();
    if (slope > 0 && g_next <= 0) {
      const double nu = nu_prev + g / slope;
      r.u = u_of(nu);
      r.multiplier = nu;
      return r;
    }
    if (k < nb) g = g_next, nu_prev = nu_next;
  }
  // g stays positive: the box cannot reach the half-space. Return the point of least violation.
  r.feasible = false;
  r.multiplier = std::numeric_limits<double>::infinity();
  for (int i = 0; i < n; ++i) r.u(i) = b(i) > 0 ? lo(i) : b(i) < 0 ? hi(i) : std::clamp(0.0, lo(i), hi(i));
  return r;
}

}  // namespace minnorm
