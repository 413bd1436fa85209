// The exact minimizer, over the linear parameters theta of u_i = o(x_i) + Phi(x_i) theta, of the penalty loss
//   F(theta) = Q(theta) + (lambda / n) sum_i max(0, Delta~_i(u_i)),
//   Delta~_i(u) = (V(x+_i(u)) - V(x_i)) / dt + sigma(x_i),
// with the ||u||^2 part Q given apart (quadratic_part.hpp). The one-step map is linearized at the current inputs,
// x+_i(u) ~ c_i + B_i u (exact for the fit learner's local models; nearly exact for a plant over a short period), so
// with a quadratic V each Delta~_i is a convex quadratic in u and F is convex in theta. Written with slacks,
//   min Q(theta) + w sum_i t_i  s.t.  t_i - s_i = Delta~_i,  t_i >= 0,  s_i >= 0   (w = lambda / n),
// it is solved by a primal-dual interior-point method (Mehrotra's predictor-corrector): the per-state variables are
// eliminated in closed form, so an iteration costs one Gram product of the active states' feature rows and one
// P x P Cholesky, and a few dozen iterations reach a duality gap that is a negligible share of the loss, whatever
// the number of states. For a plant the linearization is renewed at the solution, with a backtracking step on the
// exact loss, until theta settles.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "minnorm/core/concepts.hpp"
#include "minnorm/core/parallel.hpp"
#include "minnorm/learn/quadratic_part.hpp"
#include "minnorm/loss/penalty_loss.hpp"

namespace minnorm {

struct PenaltySolverConfig {
  double relative_gap = 1e-9;      // stop once the duality gap is below relative_gap (1 + F) ...
  double stationarity_tol = 1e-6;  // ... the gradient in theta below this (relative to that of Q) ...
  double feasibility_tol = 1e-10;  // ... and every |t_i - s_i - Delta~_i| below this (1 + t_i)
  int max_iterations = 200;        // interior-point iterations per linearization
  int max_linearizations = 4;      // renewals of the one-step linearization (1 is exact for an affine map)
  double step_tol = 1e-7;          // ... stopped once ||theta_k+1 - theta_k|| <= step_tol (1 + ||theta||)
  double ridge = 1e-12;            // added to the Newton matrix, relative to its mean diagonal
  double fd_step = 1e-4;           // central differences on u for the input matrix B_i of a plant
  int threads = 1;                 // per-state work and the Gram products (results do not depend on it)
};

struct PenaltySolution {
  VectorX theta;
  double loss = 0;            // exact loss F(theta) with the transitions given
  int outer_iterations = 0;   // linearizations
  int newton_iterations = 0;  // interior-point iterations over all linearizations
  // Optimality of the last linearized problem: kkt_violation is its duality gap relative to 1 + F (the loss is at
  // most that far above that problem's minimum), stationarity the relative norm of its gradient in theta.
  double kkt_violation = 0, stationarity = 0;
  double last_step = 0;        // ||theta_k+1 - theta_k|| of the last linearization
  std::vector<double> alpha;   // the hinge multipliers in [0, 1], one per state (1: violated, 0: satisfied)
  std::vector<double> margin;  // lambda Delta~_i at the solution (linearized)
};

namespace detail {

using RowMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

// Delta~ of one state as a quadratic in u from the linearized map x+ = c + B u and V = x' P x:
// Delta~(u) = alpha + beta' u + u' G u, G = B' P B / dt (positive semidefinite).
template <int NU>
struct QuadraticDelta {
  double alpha = 0;
  Vector<NU> beta;
  Matrix<NU, NU> G;
  double value(const Vector<NU>& u) const { return alpha + beta.dot(u) + u.dot(G * u); }
  Vector<NU> gradient(const Vector<NU>& u) const { return beta + 2.0 * G * u; }
};

// The linearized problem: NU feature rows per state (F), offsets and the quadratics Delta~_i.
template <int NU>
struct LinearizedPenalty {
  const QuadraticPart& q;
  const RowMatrix& F;
  const std::vector<Vector<NU>>& offset;
  const std::vector<QuadraticDelta<NU>>& delta;
  double w;  // lambda / n
};

struct InteriorPointReport {
  int iterations = 0;
  double gap = 0, stationarity = 0;
};

// The per-state interior-point variables (slacks t, s; multipliers y of t >= 0 and v of s >= 0), kept to warm-start
// the next solve of a nearby problem (a renewed linearization, or more states for the fit learner).
struct HingeIterate {
  std::vector<double> t, s, y, v;
};

// Solves the linearized problem from theta (updated in place); alpha receives the hinge multipliers v_i / w.
// warm: the previous solve's variables for the first warm.t.size() states (the others start cold); updated on return.
template <int NU>
InteriorPointReport solve_linearized(const LinearizedPenalty<NU>& pb, VectorX& theta, const PenaltySolverConfig& cfg,
                                     double gap_target, HingeIterate& warm) {
  using Input = Vector<NU>;
  const int n = static_cast<int>(pb.offset.size()), P = static_cast<int>(theta.size());
  const double w = pb.w;
  const auto row = [](int i) { return static_cast<Eigen::Index>(i) * NU; };
  constexpr int block = 64;
  const auto per_state = [&](auto&& f) {
    parallel_for_blocks((n + block - 1) / block, cfg.threads, [&](int b) {
      for (int i = b * block, end = std::min(n, (b + 1) * block); i < end; ++i) f(i);
    });
  };
  std::vector<Input> u(n), gD(n), Fd(n);
  const int n_warm = std::min(n, static_cast<int>(warm.t.size()));
  std::vector<double>& t = warm.t;
  std::vector<double>& s = warm.s;
  std::vector<double>& y = warm.y;
  std::vector<double>& v = warm.v;
  t.resize(n), s.resize(n), y.resize(n), v.resize(n);
  std::vector<double> D(n), c(n), e(n), ry(n), rv(n), rp(n), rw(n);
  std::vector<double> dt(n), ds(n), dy(n), dv(n);
  const auto evaluate = [&](int i) {
    D[i] = pb.delta[i].value(u[i]);
    gD[i] = pb.delta[i].gradient(u[i]);
  };
  VectorX vec(row(n)), Fdv(row(n)), d(P), gq(P), r_theta(P);
  Fdv.noalias() = pb.F * theta;
  // A warm state keeps its multipliers, pulled a little inside [0, w], and slacks with t - s = Delta~ at least
  // `floor` from 0 (a cold one starts at t, s >= 1 and multipliers w / 2): close to the old central path
  // without sitting on the boundary, where an interior-point method cannot move.
  double floor = 0;
  for (int i = 0; i < n_warm; ++i) floor += y[i] * t[i] + v[i] * s[i];
  floor = n_warm > 0 ? std::clamp(std::sqrt(floor / (2.0 * n_warm * w)), 1e-6, 1.0) : 1.0;
  per_state([&](int i) {
    u[i] = pb.offset[i] + Fdv.template segment<NU>(row(i));
    evaluate(i);
    if (i < n_warm) {
      const double a = std::clamp(v[i] / w, 1e-3, 1 - 1e-3);
      v[i] = a * w, y[i] = (1 - a) * w;
      t[i] = std::max(D[i], 0.0) + floor;
      s[i] = t[i] - D[i];
    } else {
      t[i] = std::max(D[i], 0.0) + 1.0;
      s[i] = t[i] - D[i];
      y[i] = v[i] = 0.5 * w;
    }
  });
  InteriorPointReport rep;
  // The Gram product in a fixed number of chunks (so results do not depend on the thread count), each with its own
  // partial sum, allocated once: fresh P x P matrices every iteration cost more in page faults than in arithmetic.
  constexpr int chunks = 4;
  std::vector<MatrixX> part(chunks, MatrixX(P, P));
  std::vector<RowMatrix> rows(chunks);
  MatrixX H(P, P);
  Eigen::LLT<MatrixX> llt(P);
  for (; rep.iterations < cfg.max_iterations; ++rep.iterations) {
    // Residuals: stationarity in theta (grad Q + sum_i v_i grad Delta~_i), in t_i (w - y_i - v_i), primal
    // (t_i - s_i - Delta~_i); complementarity y_i t_i = v_i s_i = mu.
    for (int i = 0; i < n; ++i) vec.template segment<NU>(row(i)) = v[i] * gD[i];
    gq.noalias() = 2.0 * (pb.q.A * theta);
    gq += 2.0 * pb.q.c;
    r_theta = gq;
    r_theta.noalias() += pb.F.transpose() * vec;
    double gap = 0;
    bool feasible = true;
    for (int i = 0; i < n; ++i) {
      gap += y[i] * t[i] + v[i] * s[i];
      rw[i] = w - y[i] - v[i];
      rp[i] = t[i] - s[i] - D[i];
      feasible = feasible && std::abs(rp[i]) <= cfg.feasibility_tol * (1.0 + t[i]) &&
                 std::abs(rw[i]) <= cfg.feasibility_tol * w;
    }
    rep.gap = gap;
    rep.stationarity = r_theta.norm() / std::max(1.0, gq.norm());
    if (gap <= gap_target && rep.stationarity <= cfg.stationarity_tol && feasible) break;
    // Eliminating dt, ds, dy, dv leaves (2A + sum_i Phi_i' W_i Phi_i) dtheta = rhs with
    // W_i = gD gD' / c_i + 2 v_i G_i, c_i = t_i / y_i + s_i / v_i. The matrix does not depend on mu.
    per_state([&](int i) { c[i] = t[i] / y[i] + s[i] / v[i]; });
    std::vector<int> act;  // states whose weight is not negligible (v_i -> 0 where the constraint holds with room)
    for (int i = 0; i < n; ++i)
      if (v[i] > 1e-12 * w) act.push_back(i);
    const int na = static_cast<int>(act.size());
    H = 2.0 * pb.q.A;
    if (na > 0) {
      const int per = (na + chunks - 1) / chunks;
      parallel_for_blocks(chunks, cfg.threads, [&](int ch) {
        // One rank update per chunk over all its rows, in a workspace kept across iterations: Eigen allocates
        // (and the kernel maps and faults in) fresh packing buffers at every product, which made many small
        // updates slower than the arithmetic itself.
        const int a0 = ch * per, m = std::max(0, std::min(na, a0 + per) - a0);
        part[ch].setZero();
        if (m == 0) return;
        RowMatrix& R = rows[ch];
        if (R.rows() < row(m)) R.resize(row(m), P);
        for (int k = 0; k < m; ++k) {
          const int i = act[a0 + k];
          const Matrix<NU, NU> W = gD[i] * gD[i].transpose() / c[i] + (2.0 * v[i]) * pb.delta[i].G;
          const Eigen::SelfAdjointEigenSolver<Matrix<NU, NU>> es(W);  // W is PSD: its symmetric square root
          const Matrix<NU, NU> L = es.eigenvectors() * es.eigenvalues().cwiseMax(0.0).cwiseSqrt().asDiagonal() *
                                   es.eigenvectors().transpose();
          R.middleRows(row(k), NU).noalias() = L * pb.F.middleRows(row(i), NU);
        }
        part[ch].selfadjointView<Eigen::Lower>().rankUpdate(R.topRows(row(m)).transpose());
      });
      for (int ch = 1; ch < chunks; ++ch) part[0] += part[ch];
      H.triangularView<Eigen::Lower>() += part[0];
    }
    const double mean_diag = std::max(H.diagonal().mean(), 1e-300);
    for (double r = cfg.ridge;; r *= 100) {
      H.diagonal().array() += r * mean_diag;  // (the first r is tiny; later ones only after a failure)
      llt.compute(H);                         // reads the lower triangle
      if (llt.info() == Eigen::Success) break;
      MINNORM_CHECK_FINITE(H, "minimize_penalty_loss: Newton matrix at iteration ", rep.iterations);
      MINNORM_REQUIRE(r < 1.0, "minimize_penalty_loss: Newton matrix not positive definite even with ridge ", r, " (",
                      na, " active states)");
    }
    // A Newton direction towards complementarity mu, with Mehrotra's second-order terms when corrected, and the
    // longest steps that keep t, s (primal) and y, v (dual) positive, at 0.995 of the way to the boundary.
    double a_p = 1, a_d = 1;
    const auto direction = [&](double mu, bool corrected) {
      per_state([&](int i) {
        ry[i] = y[i] * t[i] - mu + (corrected ? dy[i] * dt[i] : 0.0);
        rv[i] = v[i] * s[i] - mu + (corrected ? dv[i] * ds[i] : 0.0);
        e[i] = -rp[i] + (ry[i] + t[i] * rw[i]) / y[i] - rv[i] / v[i];
      });
      for (int i = 0; i < n; ++i) vec.template segment<NU>(row(i)) = (e[i] / c[i]) * gD[i];
      d = -r_theta;
      d.noalias() -= pb.F.transpose() * vec;
      llt.solveInPlace(d);
      MINNORM_CHECK_FINITE(d, "minimize_penalty_loss: Newton direction at iteration ", rep.iterations);
      Fdv.noalias() = pb.F * d;
      a_p = 1, a_d = 1;
      for (int i = 0; i < n; ++i) {
        Fd[i] = Fdv.template segment<NU>(row(i));
        dv[i] = (gD[i].dot(Fd[i]) + e[i]) / c[i];
        dy[i] = rw[i] - dv[i];
        dt[i] = (-ry[i] - t[i] * dy[i]) / y[i];
        ds[i] = (-rv[i] - s[i] * dv[i]) / v[i];
        if (dt[i] < 0) a_p = std::min(a_p, -0.995 * t[i] / dt[i]);
        if (ds[i] < 0) a_p = std::min(a_p, -0.995 * s[i] / ds[i]);
        if (dy[i] < 0) a_d = std::min(a_d, -0.995 * y[i] / dy[i]);
        if (dv[i] < 0) a_d = std::min(a_d, -0.995 * v[i] / dv[i]);
      }
    };
    direction(0.0, false);  // predictor: how far can complementarity fall?
    double gap_aff = 0;
    for (int i = 0; i < n; ++i)
      gap_aff += (y[i] + a_d * dy[i]) * (t[i] + a_p * dt[i]) + (v[i] + a_d * dv[i]) * (s[i] + a_p * ds[i]);
    const double sigma = std::clamp(std::pow(std::max(gap_aff, 0.0) / gap, 3.0), 0.0, 1.0);
    direction(sigma * gap / (2.0 * n), true);
    theta += a_p * d;
    per_state([&](int i) {
      u[i] += a_p * Fd[i];
      evaluate(i);
      t[i] += a_p * dt[i];
      s[i] += a_p * ds[i];
      y[i] += a_d * dy[i];
      v[i] += a_d * dv[i];
    });
  }
  return rep;
}

}  // namespace detail

// Minimizes F over theta for any one-step transitions next(i, u) (the next state of states[i] under u), with a
// quadratic CLF (clf.P()). theta_init: where to start (empty: 0). warm (optional): the interior-point variables of
// an earlier solve whose first states were the same, to start from; updated on return.
template <class Policy, class C, class Next>
requires LinearInParameters<Policy, typename Policy::State> && QuadraticClfLike<C, Policy::State::RowsAtCompileTime>
    PenaltySolution minimize_penalty_loss(const Policy& policy, const QuadraticPart& q,
                                          const std::vector<typename Policy::State>& states, Next&& next, const C& clf,
                                          double dt, double lambda, const PenaltySolverConfig& cfg = {},
                                          const VectorX& theta_init = {}, detail::HingeIterate* warm = nullptr) {
  using State = typename Policy::State;
  using Input = typename Policy::Input;
  constexpr int N = State::RowsAtCompileTime;
  constexpr int NU = Input::RowsAtCompileTime;
  MINNORM_REQUIRE(lambda > 0 && std::isfinite(lambda), "minimize_penalty_loss: lambda is ", lambda,
                  ", expected finite and > 0");
  MINNORM_REQUIRE(dt > 0, "minimize_penalty_loss: dt is ", dt, ", expected > 0");
  MINNORM_REQUIRE(!states.empty(), "minimize_penalty_loss: no states");
  MINNORM_REQUIRE(cfg.relative_gap > 0 && cfg.stationarity_tol > 0 && cfg.max_iterations >= 1,
                  "minimize_penalty_loss: relative_gap ", cfg.relative_gap, ", stationarity_tol ", cfg.stationarity_tol,
                  ", max_iterations ", cfg.max_iterations);
  const int n = static_cast<int>(states.size()), P = policy.num_params();
  MINNORM_REQUIRE(q.A.rows() == P, "minimize_penalty_loss: quadratic part has ", q.A.rows(), " parameters, policy ", P);
  MINNORM_REQUIRE(theta_init.size() == 0 || theta_init.size() == P, "minimize_penalty_loss: theta_init has ",
                  theta_init.size(), " entries, expected ", P);
  const double w = lambda / n;
  const auto row = [](int i) { return static_cast<Eigen::Index>(i) * NU; };
  constexpr int block = 64;
  const auto per_state = [&](auto&& f) {
    parallel_for_blocks((n + block - 1) / block, cfg.threads, [&](int b) {
      for (int i = b * block, end = std::min(n, (b + 1) * block); i < end; ++i) f(i);
    });
  };

  detail::RowMatrix F(row(n), P);
  std::vector<Input> offset(n), u(n);
  per_state([&](int i) {
    F.middleRows(row(i), NU) = policy.features(states[i]);
    offset[i] = policy.offset(states[i]);
  });
  const auto inputs = [&](const VectorX& theta) {
    const VectorX Ft = F * theta;
    for (int i = 0; i < n; ++i) u[i] = offset[i] + Ft.template segment<NU>(row(i));
  };
  const auto exact_loss = [&](const VectorX& theta) {
    inputs(theta);
    const double hinge = parallel_sum(
        n, cfg.threads, [&](int i) { return std::max(0.0, delta_tilde<N>(clf, states[i], next(i, u[i]), dt)); });
    const double L = q.value(theta) + w * hinge;
    MINNORM_CHECK_FINITE(L, "minimize_penalty_loss: the loss over ", n, " states");
    return L;
  };

  PenaltySolution res;
  res.theta = theta_init.size() ? theta_init : VectorX::Zero(P);
  res.margin.assign(n, 0.0);
  double loss_k = exact_loss(res.theta);
  const double gap_target = cfg.relative_gap * (1.0 + loss_k);
  const Matrix<N, N> Pv = clf.P();
  std::vector<detail::QuadraticDelta<NU>> delta(n);
  detail::HingeIterate local;
  detail::HingeIterate& iterate = warm ? *warm : local;
  for (int outer = 0; outer < std::max(1, cfg.max_linearizations); ++outer) {
    const VectorX theta_k = res.theta;
    inputs(theta_k);
    // Linearize the one-step map at the current inputs: B_i by central differences, c_i = x+(u_i) - B_i u_i.
    per_state([&](int i) {
      const State x0 = next(i, u[i]);
      Matrix<N, NU> B;
      for (int j = 0; j < NU; ++j) {
        Input up = u[i], um = u[i];
        const double h = cfg.fd_step * (1.0 + std::abs(u[i](j)));
        up(j) += h, um(j) -= h;
        B.col(j) = (next(i, up) - next(i, um)) / (2 * h);
      }
      const State c = x0 - B * u[i];
      auto& m = delta[i];
      m.alpha = (c.dot(Pv * c) - clf.value(states[i])) / dt + clf.sigma(states[i]);
      m.beta = 2.0 * B.transpose() * (Pv * c) / dt;
      m.G = B.transpose() * Pv * B / dt;
    });
    VectorX theta = theta_k;
    const detail::InteriorPointReport ip =
        detail::solve_linearized<NU>({q, F, offset, delta, w}, theta, cfg, gap_target, iterate);
    res.newton_iterations += ip.iterations;
    res.kkt_violation = ip.gap / (1.0 + loss_k);
    res.stationarity = ip.stationarity;
    MINNORM_CHECK_FINITE(theta, "minimize_penalty_loss: theta at linearization ", outer);
    inputs(theta);
    res.alpha.resize(n);
    for (int i = 0; i < n; ++i) res.margin[i] = lambda * delta[i].value(u[i]), res.alpha[i] = iterate.v[i] / w;
    // The linearization is exact for an affine map; for a plant, keep the step only where the exact loss falls.
    const VectorX dir = theta - theta_k;
    double t = 1.0, best = exact_loss(theta);
    while (best > loss_k && t > 1e-3) {
      t *= 0.5;
      theta = theta_k + t * dir;
      best = exact_loss(theta);
    }
    if (best > loss_k) theta = theta_k, best = loss_k;
    loss_k = best;
    res.theta = theta;
    res.last_step = (theta - theta_k).norm();
    res.outer_iterations = outer + 1;
    if (res.last_step <= cfg.step_tol * (1.0 + theta.norm())) break;
  }
  res.loss = loss_k;
  return res;
}

}  // namespace minnorm
