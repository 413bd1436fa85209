// The oracle (evaluation only: it queries the true plant freely): the exact minimizer, over a policy's
// linear parameters, of the mean data loss  (1/n) sum_i ||u_i||^2 + lambda max(0, Delta~_i(u_i))  on a
// fixed batch of states, u_i = o(x_i) + Phi(x_i) theta. Delta~ is smooth and nearly affine in u, with
// curvature at most L_i (from the one-step Jacobian B_i: Hessian ~ 2 B_i' P B_i / dt), so
//   max(0, Delta~(u)) <= max(0, Delta~(u_k) + grad Delta~ (u - u_k)) + L_i / 2 ||u - u_k||^2
// majorizes the loss. Each majorizer is a convex hinge QP, solved exactly by coordinate ascent on its
// dual (alpha in [0, 1]^n). A fraction of that curvature (curvature_margin < 1) gives longer steps;
// a backtracking line search on the exact loss keeps every step a descent step, to a stationary point
// (for this convex problem, its minimum). The solver takes any transitions (minimize_penalty_loss), so
// learn/local_model_fit.hpp runs it on transitions fitted from data.
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

#include "minnorm/learn/quadratic_part.hpp"
#include "minnorm/loss/penalty_loss.hpp"

namespace minnorm {

struct OracleConfig {
  int max_outer = 40;        // majorize-minimize iterations
  int max_sweeps = 500;      // dual coordinate-ascent sweeps per QP
  double kkt_tol = 1e-6;     // on the hinge margins, relative to lambda
  double step_tol = 1e-6;    // outer stop: ||theta_k+1 - theta_k|| <= step_tol (1 + ||theta||)
  double curvature_margin = 0.3;  // L_i = margin * largest eigenvalue of 2 B_i' P B_i / dt
  double ridge = 1e-9;       // keeps the QP's Hessian positive definite (times mean diag E[Phi'Phi])
  double fd_step = 1e-4;     // finite-difference step on u for the one-step Jacobian
  int threads = 1;           // for the per-state work and the solves (results do not depend on it)
};

struct OracleResult {
  VectorX theta;
  double loss = 0;            // exact data loss at theta (plant queried)
  int outer_iterations = 0;
  double kkt_violation = 0;   // of the last QP: max over i of the complementarity violation of margin_i
  double last_step = 0;       // ||theta_k+1 - theta_k|| at the end
  std::vector<double> alpha;  // dual variables of the last QP (share of each hinge that is active)
  std::vector<double> margin; // d_i + e_i' theta at the solution (the linearized lambda * Delta~_i)
};

// The solver behind the oracle, for any one-step transitions: minimizes
//   Q(theta) + (1/n) sum_i lambda max(0, Delta~_i(u_i)),  Delta~_i from next(i, u_i), the next state of states[i],
// with the ||u||^2 part Q given separately (quadratic_part.hpp: on the same states for the oracle; on many more
// states, exactly, for a learner that fits the transitions). theta_init: where to start (empty: 0).
template <class Policy, class C, class Next>
OracleResult minimize_penalty_loss(const Policy& policy, const QuadraticPart& q, const std::vector<typename Policy::State>& states,
                                   Next&& next, const C& clf, double dt, double lambda, const OracleConfig& cfg = {},
                                   const VectorX& theta_init = {}) {
  using State = typename Policy::State;
  constexpr int N = State::RowsAtCompileTime;
  using Input = typename Policy::Input;
  constexpr int NU = Input::RowsAtCompileTime;
  MINNORM_REQUIRE(lambda > 0, "minimize_penalty_loss: lambda is ", lambda, ", expected > 0");
  MINNORM_REQUIRE(!states.empty(), "minimize_penalty_loss: no states");
  const int n = static_cast<int>(states.size()), P = policy.num_params();
  MINNORM_REQUIRE(q.A.rows() == P, "minimize_penalty_loss: quadratic part has ", q.A.rows(), " parameters, policy ", P);
  MINNORM_REQUIRE(theta_init.size() == 0 || theta_init.size() == P, "minimize_penalty_loss: theta_init has ",
                  theta_init.size(), " entries, expected ", P);
  std::vector<MatrixX> feats(n);
  for (int i = 0; i < n; ++i) feats[i] = policy.features(states[i]);
  const auto loss = [&](const VectorX& theta) {
    const double hinge = parallel_sum(n, cfg.threads, [&](int i) {
      const Input u = policy.act(states[i], theta);
      return std::max(0.0, delta_tilde<N>(clf, states[i], next(i, u), dt));
    });
    const double L = q.value(theta) + lambda * hinge / n;
    MINNORM_CHECK_FINITE(L, "minimize_penalty_loss: the loss over ", n, " states");
    return L;
  };
  const Matrix<N, N> P2 = 2.0 * clf.P();  // Hessian of V (quadratic CLF)
  // Curvature bounds from the one-step Jacobian at the start (it barely depends on u for short dt).
  const VectorX theta0 = theta_init.size() ? theta_init : VectorX::Zero(P);
  MatrixX Hmaj = gram_matrix(n, P, cfg.threads, [&](int i, int) -> MatrixX {
    const Input u = policy.act(states[i], theta0);
    Matrix<N, NU> B;
    for (int j = 0; j < NU; ++j) {
      Input up = u, um = u;
      const double h = cfg.fd_step * (1.0 + std::abs(u(j)));
      up(j) += h, um(j) -= h;
      B.col(j) = (next(i, up) - next(i, um)) / (2 * h);
    }
    const Matrix<NU, NU> D2 = B.transpose() * P2 * B / dt;
    const double L = cfg.curvature_margin * Eigen::SelfAdjointEigenSolver<Matrix<NU, NU>>(D2).eigenvalues().maxCoeff();
    return std::sqrt(lambda * std::max(L, 0.0)) * feats[i];
  });
  // Sum form: n Q(theta) + sum_i max(0, d_i + e_i' theta) + 1/2 (theta - theta_k)' Hmaj (theta - theta_k).
  MatrixX H = 2.0 * n * q.A + Hmaj;
  H.diagonal().array() += cfg.ridge * n * q.A.diagonal().mean();
  const Eigen::LLT<MatrixX> llt(H);
  MINNORM_REQUIRE(llt.info() == Eigen::Success, "minimize_penalty_loss: Hessian not positive definite");

  OracleResult res;
  res.theta = theta0;
  res.alpha.assign(n, 0.0);
  res.margin.assign(n, 0.0);
  MatrixX E(P, n);  // columns e_i
  VectorX d(n);
  double loss_k = loss(res.theta);
  for (int outer = 0; outer < cfg.max_outer; ++outer) {
    const VectorX theta_k = res.theta;
    // Linearize lambda * Delta~_i around theta_k.
    parallel_for_blocks(n, cfg.threads, [&](int i) {
      const auto& x = states[i];
      const Input u = policy.act(x, theta_k);
      const double delta = delta_tilde<N>(clf, x, next(i, u), dt);
      Matrix<1, NU> grad;
      for (int j = 0; j < NU; ++j) {
        Input up = u, um = u;
        const double h = cfg.fd_step * (1.0 + std::abs(u(j)));
        up(j) += h, um(j) -= h;
        grad(j) = (delta_tilde<N>(clf, x, next(i, up), dt) - delta_tilde<N>(clf, x, next(i, um), dt)) / (2 * h);
      }
      E.col(i) = lambda * (feats[i].transpose() * grad.transpose());
      d(i) = lambda * delta - E.col(i).dot(theta_k);
    });
    const VectorX g0 = 2.0 * n * q.c - Hmaj * theta_k;
    MatrixX W(P, n);  // H^-1 e_i, by column blocks (each column's solve is independent)
    constexpr int cols = 256;
    parallel_for_blocks((n + cols - 1) / cols, cfg.threads, [&](int b) {
      const int c0 = b * cols, m = std::min(cols, n - c0);
      W.middleCols(c0, m) = llt.solve(E.middleCols(c0, m));
    });
    VectorX Qii(n);
    for (int i = 0; i < n; ++i) Qii(i) = std::max(E.col(i).dot(W.col(i)), 1e-300);
    VectorX alpha = Eigen::Map<VectorX>(res.alpha.data(), n);
    VectorX theta = -llt.solve(g0) - W * alpha;
    double viol = 0;
    const double tol = cfg.kkt_tol * lambda;
    for (int sweep = 0; sweep < cfg.max_sweeps; ++sweep) {
      viol = 0;
      for (int i = 0; i < n; ++i) {
        const double m = d(i) + E.col(i).dot(theta);
        // Dual gradient is m; complementarity: alpha = 0 needs m <= 0, alpha = 1 needs m >= 0.
        const double v = alpha(i) <= 0 ? std::max(m, 0.0) : alpha(i) >= 1 ? std::max(-m, 0.0) : std::abs(m);
        viol = std::max(viol, v);
        if (v == 0) continue;
        const double a_new = std::clamp(alpha(i) + m / Qii(i), 0.0, 1.0);
        const double da = a_new - alpha(i);
        if (da != 0) {
          theta.noalias() -= da * W.col(i);
          alpha(i) = a_new;
        }
      }
      if (viol <= tol) break;
    }
    MINNORM_CHECK_FINITE(theta, "minimize_penalty_loss: theta at outer iteration ", outer);
    for (int i = 0; i < n; ++i) res.alpha[i] = alpha(i), res.margin[i] = d(i) + E.col(i).dot(theta);
    res.kkt_violation = viol / lambda;
    // Backtracking on the loss itself.
    const VectorX dir = theta - theta_k;
    double t = 1.0, best = loss(theta);
    while (best > loss_k && t > 1e-3) {
      t *= 0.5;
      theta = theta_k + t * dir;
      best = loss(theta);
    }
    if (best > loss_k) theta = theta_k, best = loss_k;
    loss_k = best;
    res.last_step = (theta - theta_k).norm();
    res.theta = theta;
    res.outer_iterations = outer + 1;
    if (res.last_step <= cfg.step_tol * (1.0 + theta.norm())) break;
  }
  res.loss = loss_k;
  return res;
}

// The oracle: the exact data loss on a fixed batch of states, transitions from the true plant.
template <class Policy, TransitionPlant Plant, class C>
OracleResult oracle_minimize(const Policy& policy, const Plant& plant, const C& clf,
                             const std::vector<typename Plant::State>& states, double lambda,
                             const OracleConfig& cfg = {}) {
  MINNORM_REQUIRE(lambda > 0, "oracle_minimize: lambda is ", lambda, ", expected > 0");
  const QuadraticPart q = quadratic_part(policy, states, 0.0, false, cfg.threads);
  const auto next = [&](int i, const typename Plant::Input& u) { return plant.transition(states[i], u); };
  OracleResult res = minimize_penalty_loss(policy, q, states, next, clf, plant.dt(), lambda, cfg);
  res.loss = data_loss(policy, res.theta, plant, clf, states, lambda, cfg.threads);  // exactly the data loss
  return res;
}

}  // namespace minnorm
