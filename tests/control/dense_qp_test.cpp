// Dense QP (Goldfarb-Idnani): against the exact bounded min-norm solver of control/min_norm.hpp (hard
// constraint, and the online CLF-QP with a slack whose penalty is huge), the KKT conditions on random
// problems (fixed and dynamic sizes agree), infeasible and degenerate inputs, and no allocation in solve().
#undef NDEBUG  // Eigen reports a forbidden allocation through assert: keep it in Release builds
#define EIGEN_RUNTIME_NO_MALLOC
#include "minnorm/control/dense_qp.hpp"
#include "check.hpp"
#include "minnorm/control/min_norm.hpp"
#include "minnorm/core/random.hpp"

using namespace minnorm;

// KKT of min 1/2 z'Hz + g'z s.t. Az <= b at (z, lambda), relative tolerance tol.
template <class MH, class VG, class MA, class VB, class VZ, class VL>
static bool kkt_ok(const MH& H, const VG& g, const MA& A, const VB& b, const VZ& z, const VL& lambda, double tol,
                   std::string* why = nullptr) {
  const double scale = 1 + H.norm() * z.norm() + g.norm() + A.norm() * lambda.norm();
  auto fail = [&](const std::string& what) {
    if (why) *why = what;
    return false;
  };
  const auto slack = (b - A * z).eval();
  for (int i = 0; i < A.rows(); ++i) {
    const double si = std::isfinite(b(i)) ? slack(i) : 1.0;
    if (si < -tol * (1 + std::abs(b(i)))) return fail("primal " + std::to_string(i));
    if (lambda(i) < -tol * scale) return fail("dual " + std::to_string(i));
    if (std::abs(lambda(i) * si) > tol * scale * (1 + std::abs(b(i))))
      return fail("complementarity " + std::to_string(i));
  }
  const double stat = (H * z + g + A.transpose() * lambda).norm();
  if (stat > tol * scale) return fail("stationarity " + std::to_string(stat));
  return true;
}

// The bounded min-norm problem min ||u||^2 s.t. a + b u <= 0, lo <= u <= hi as a hard QP (z = u).
static void min_norm_as_qp(double a, const Matrix<1, 4>& bv, const Vector<4>& lo, const Vector<4>& hi, Matrix<9, 4>& A,
                           Vector<9>& b) {
  A.row(0) = bv;
  A.middleRows<4>(1).setIdentity();
  A.middleRows<4>(5) = -Matrix<4, 4>::Identity();
  b(0) = -a;
  b.segment<4>(1) = hi;
  b.segment<4>(5) = -lo;
}

int main() {
  Rng rng(11);
  // 1. Against min_norm_bounded (random half-spaces and boxes, the RABBIT shape: 4 inputs).
  {
    DenseQp<4, 9> hard;
    DenseQp<5, 9> slack;
    const double p = 1e10;  // slack penalty: huge, so the slack QP equals the hard one where feasible
    Matrix<5, 5> Hs = 2 * Matrix<5, 5>::Identity();
    Hs(4, 4) = 2 * p;
    CHECK(hard.set_hessian(2 * Matrix<4, 4>::Identity()));
    CHECK(slack.set_hessian(Hs));
    int n_feasible = 0, agree_u = 0, agree_mult = 0, agree_slack = 0, n_infeasible = 0, infeasible_ok = 0, n_active = 0;
    const int trials = 3000;
    for (int t = 0; t < trials; ++t) {
      const double a = uniform(rng, -2, 8);
      Matrix<1, 4> bv;
      Vector<4> lo, hi;
      for (int i = 0; i < 4; ++i)
        bv(i) = uniform(rng, -2, 2), lo(i) = -uniform(rng, 0.1, 2), hi(i) = uniform(rng, 0.1, 2);
      if (t % 10 == 0) bv(t / 10 % 4) = 0;  // an input without influence
      const MinNormResult<4> ref = min_norm_bounded<4>(a, bv, lo, hi);
      Matrix<9, 4> A;
      Vector<9> b;
      min_norm_as_qp(a, bv, lo, hi, A, b);
      const auto& r = hard.solve(Vector<4>::Zero(), A, b);
      if (ref.feasible) {
        ++n_feasible;
        n_active += ref.multiplier > 0;
        if (r.ok() && (r.z - ref.u).norm() <= 1e-9 * (1 + ref.u.norm())) ++agree_u;
        if (r.ok() && std::abs(r.lambda(0) - ref.multiplier) <= 1e-8 * (1 + ref.multiplier)) ++agree_mult;
      } else {
        ++n_infeasible;
        if (r.status == QpStatus::infeasible) ++infeasible_ok;
      }
      // The online CLF-QP: z = (u, delta), min ||u||^2 + p delta^2 s.t. a + b u <= delta, box. Always feasible.
      Matrix<9, 5> As = Matrix<9, 5>::Zero();
      As.leftCols<4>() = A;
      As(0, 4) = -1;
      const auto& rs = slack.solve(Vector<5>::Zero(), As, b);
      CHECK(rs.ok());
      if (ref.feasible && rs.ok() && (rs.z.head<4>() - ref.u).norm() <= 1e-6 * (1 + ref.u.norm()) &&
          std::abs(rs.z(4)) <= 1e-6)
        ++agree_slack;
    }
    CHECK_MSG(agree_u == n_feasible, agree_u << " of " << n_feasible);
    CHECK_MSG(agree_mult == n_feasible, agree_mult << " of " << n_feasible);
    CHECK_MSG(agree_slack == n_feasible, agree_slack << " of " << n_feasible);
    CHECK_MSG(infeasible_ok == n_infeasible, infeasible_ok << " of " << n_infeasible);
    CHECK(n_infeasible > 20 && n_active > 1000);  // both cases exercised
    std::printf("vs min_norm_bounded: %d feasible (%d with the CLF constraint active), %d infeasible\n", n_feasible,
                n_active, n_infeasible);
  }

  // 2. KKT on random problems; the factor-each-call overload and dynamic sizes give the same answer.
  {
    constexpr int N = 6, M = 14;
    DenseQp<N, M> qp;
    DenseQp<Eigen::Dynamic, Eigen::Dynamic> dyn(N, M);
    int kkt = 0, same = 0, below_start = 0, n_ok = 0, max_active = 0;
    const int trials = 2000;
    for (int t = 0; t < trials; ++t) {
      Matrix<N, N> B;
      fill_normal(B, rng);
      const Matrix<N, N> H = B * B.transpose() + 0.05 * Matrix<N, N>::Identity();
      Vector<N> g, z0;
      fill_normal(g, rng, 3.0);
      fill_normal(z0, rng);
      Matrix<M, N> A;
      fill_normal(A, rng);
      Vector<M> b;
      for (int i = 0; i < M; ++i) b(i) = A.row(i).dot(z0.transpose()) + uniform(rng, 0, 1.0);  // z0 feasible
      const auto& r = qp.solve(H, g, A, b);
      if (!r.ok()) continue;
      ++n_ok;
      max_active = std::max(max_active, r.active);
      std::string why;
      if (kkt_ok(H, g, A, b, r.z, r.lambda, 1e-9, &why))
        ++kkt;
      else if (kkt == n_ok - 1)
        std::printf("KKT fails on trial %d: %s\n", t, why.c_str());
      if (r.objective <= 0.5 * z0.dot(H * z0) + g.dot(z0) + 1e-9) ++below_start;
      const MatrixX Hd = H, Ad = A;
      const VectorX gd = g, bd = b;
      const auto& rd = dyn.solve(Hd, gd, Ad, bd);
      if (rd.ok() && (rd.z - r.z).norm() <= 1e-12 * (1 + r.z.norm())) ++same;
    }
    CHECK_MSG(n_ok == trials, n_ok << " of " << trials << " solved");
    CHECK_MSG(kkt == n_ok, kkt << " of " << n_ok);
    CHECK_MSG(below_start == n_ok, below_start << " of " << n_ok);
    CHECK_MSG(same == n_ok, same << " of " << n_ok);
    CHECK(max_active >= 4);  // many constraints active at once in some trials
  }

  // 3. Infeasible and degenerate inputs give a clear status.
  {
    using Qp2 = DenseQp<2, Eigen::Dynamic>;
    const Matrix<2, 2> I2 = Matrix<2, 2>::Identity();
    const Vector<2> g(1.0, -2.0);  // unconstrained minimum (-1, 2)
    auto solve = [&](const MatrixX& A, const VectorX& b, const Matrix<2, 2>& H = Matrix<2, 2>::Identity(),
                     DenseQpSettings s = {}) {
      Qp2 qp(2, static_cast<int>(A.rows()), s);
      return qp.solve(H, g, A, b);  // a copy of the result
    };
    MatrixX A(2, 2);
    VectorX b(2);
    // z1 <= -1 and z1 >= 1.
    A << 1, 0, -1, 0;
    b << -1, -1;
    CHECK(solve(A, b).status == QpStatus::infeasible);
    // A zero row: 0 <= -1 is infeasible, 0 <= 1 is no constraint.
    A << 0, 0, 1, 1;
    b << -1, 10;
    CHECK(solve(A, b).status == QpStatus::infeasible);
    b << 1, 10;
    {
      const auto r = solve(A, b);
      CHECK(r.ok() && (r.z - Vector<2>(-1, 2)).norm() < 1e-14 && r.active == 0);
    }
    // No constraints at all.
    {
      const auto r = solve(MatrixX(0, 2), VectorX(0));
      CHECK(r.ok() && (r.z - Vector<2>(-1, 2)).norm() < 1e-14);
    }
    // The same constraint twice: active once, the multipliers sum to the single one's.
    A << 0, 1, 0, 1;
    b << 1, 1;
    {
      const auto r = solve(A, b);
      CHECK(r.ok() && (r.z - Vector<2>(-1, 1)).norm() < 1e-12 && r.active == 1);
      CHECK_NEAR(r.lambda.sum(), 1.0, 1e-12);
      CHECK(kkt_ok(I2, g, A, b, r.z, r.lambda, 1e-12));
    }
    // A degenerate vertex: three constraints through (0, 0) in 2-D (only two can be in the active set).
    {
      MatrixX A3(3, 2);
      VectorX b3 = VectorX::Zero(3);
      A3 << -1, 0, 0, 1, -1, 1;  // z1 >= 0, z2 <= 0, z2 - z1 <= 0
      const auto r = solve(A3, b3);
      CHECK(r.ok() && r.z.norm() < 1e-12 && r.active == 2);
      CHECK(kkt_ok(I2, g, A3, b3, r.z, r.lambda, 1e-12));
    }
    // Parallel constraints, one redundant (z2 <= 1 and 2 z2 <= 4), and an infeasible triangle.
    {
      MatrixX A3(3, 2);
      VectorX b3(3);
      A3 << 0, 1, 0, 2, 1, 0;
      b3 << 1, 4, -3;
      const auto r = solve(A3, b3);
      CHECK(r.ok() && (r.z - Vector<2>(-3, 1)).norm() < 1e-12);
      A3 << 1, 1, -1, 0, 0, -1;  // z1 + z2 <= -1, z1 >= 0, z2 >= 0
      b3 << -1, 0, 0;
      CHECK(solve(A3, b3).status == QpStatus::infeasible);
    }
    // b = +inf: no constraint; b = -inf: infeasible; NaN anywhere: non_finite_input.
    A << 1, 0, 0, 1;
    b << std::numeric_limits<double>::infinity(), 0;
    {
      const auto r = solve(A, b);
      CHECK(r.ok() && (r.z - Vector<2>(-1, 0)).norm() < 1e-14);
    }
    b << -std::numeric_limits<double>::infinity(), 0;
    CHECK(solve(A, b).status == QpStatus::infeasible);
    b << std::nan(""), 0;
    CHECK(solve(A, b).status == QpStatus::non_finite_input);
    b << 0, 0;
    A(0, 1) = std::nan("");
    CHECK(solve(A, b).status == QpStatus::non_finite_input);
    A << 1, 0, 0, 1;
    // H not positive definite (indefinite, singular, NaN).
    Matrix<2, 2> Hbad;
    Hbad << 1, 0, 0, -1;
    CHECK(solve(A, b, Hbad).status == QpStatus::not_positive_definite);
    Hbad << 1, 1, 1, 1;
    CHECK(solve(A, b, Hbad).status == QpStatus::not_positive_definite);
    Hbad(0, 0) = std::nan("");
    CHECK(solve(A, b, Hbad).status == QpStatus::non_finite_input);
    // solve() before any Hessian.
    {
      Qp2 qp(2, 2);
      CHECK(qp.solve(g, A, b).status == QpStatus::not_positive_definite);
    }
    // The iteration limit: two constraints to add, one iteration allowed.
    b << -2, 0;
    {
      DenseQpSettings s;
      s.max_iterations = 1;
      const auto r = solve(A, b, I2, s);
      CHECK(r.status == QpStatus::max_iterations && r.active == 1);
      CHECK(solve(A, b).ok());
    }
    // Wrong sizes are a precondition error.
    CHECK_THROWS(Qp2(3, 2));
    {
      Qp2 qp(2, 2);
      CHECK_THROWS(qp.solve(I2, g, MatrixX(3, 2), VectorX(3)));
    }
  }

  // 4. No allocation in solve(), dynamic sizes included (Eigen aborts on a heap allocation here).
  {
    constexpr int N = 5, M = 9;
    DenseQp<Eigen::Dynamic, Eigen::Dynamic> dyn(N, M);
    DenseQp<N, M> fixed;
    MatrixX H = MatrixX::Identity(N, N) * 2, A = MatrixX::Random(M, N);
    VectorX g = VectorX::Random(N), b = VectorX::Random(M);
    const Matrix<N, N> Hf = H;
    const Matrix<M, N> Af = A;
    const Vector<N> gf = g;
    const Vector<M> bf = b;
    Eigen::internal::set_is_malloc_allowed(false);
    const QpStatus s1 = dyn.solve(H, g, A, b).status;
    const QpStatus s2 = fixed.solve(Hf, gf, Af, bf).status;
    Eigen::internal::set_is_malloc_allowed(true);
    CHECK(s1 == s2);
    CHECK((dyn.result().z - fixed.result().z).norm() < 1e-12);
  }
  return minnorm_test::report();
}
