// A small dense convex QP solver of the kind run online in a control loop (CLF-QP, CBF-QP):
//   min_z 1/2 z' H z + g' z   s.t.   A z <= b,      H symmetric positive definite,
// by the dual active-set method of Goldfarb and Idnani ("A numerically stable dual method for solving
// strictly convex quadratic programs", Math. Programming 27, 1983), the method of quadprog and eiquadprog.
// It starts from the unconstrained minimum -H^-1 g and adds the most violated constraint at a time,
// dropping constraints whose multiplier would go negative; the dual objective rises at every step, so it
// terminates. J = L^-T Q (H = L L') and the upper-triangular R of the active normals, J' N_active = [R; 0],
// are updated by Givens rotations, never refactored.
// Sizes: N variables and M constraints as template arguments (Eigen::Dynamic allowed, then given to the
// constructor); all workspace lives in the solver, so solve() never allocates. As in Crocoddyl's model/data
// split, a DenseQp is one problem's workspace (data, not model): use one per thread.
#pragma once

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <limits>

#include "minnorm/core/require.hpp"
#include "minnorm/core/types.hpp"

namespace minnorm {

enum class QpStatus {
  optimal,                // z satisfies the KKT conditions to the tolerances
  infeasible,             // no z satisfies A z <= b (a constraint could not be added, nor a blocking one dropped)
  not_positive_definite,  // H has no Cholesky factor (not positive definite to working precision)
  max_iterations,         // stopped at the iteration limit; z is the last (dual-feasible) iterate
  non_finite_input,       // NaN or inf in H, g or A, or NaN in b (b_i = +inf is allowed: no constraint)
};

inline const char* qp_status_name(QpStatus s) {
  switch (s) {
    case QpStatus::optimal:
      return "optimal";
    case QpStatus::infeasible:
      return "infeasible";
    case QpStatus::not_positive_definite:
      return "not_positive_definite";
    case QpStatus::max_iterations:
      return "max_iterations";
    case QpStatus::non_finite_input:
      return "non_finite_input";
  }
  return "unknown";
}

struct DenseQpSettings {
  // A constraint counts as violated when b_i - A_i z < -tol * max(1, |b_i|, |A_i| |z|) (relative).
  double feasibility_tolerance = 1e-10;
  // A new normal whose part outside the active normals' span is below this (relative to its size) is
  // treated as dependent on them.
  double dependence_tolerance = 1e-12;
  int max_iterations = 0;  // 0: 5 (N + M) + 10
};

template <int N, int M>
struct DenseQpResult {
  Vector<N> z;
  Vector<M> lambda;  // KKT multipliers: H z + g + A' lambda = 0, lambda >= 0, lambda_i (b - A z)_i = 0
  QpStatus status = QpStatus::optimal;
  int iterations = 0;  // constraints added plus dropped
  int active = 0;      // constraints in the final active set
  double objective = 0;
  bool ok() const { return status == QpStatus::optimal; }
};

template <int N, int M>
class DenseQp {
 public:
  using VecN = Vector<N>;
  using VecM = Vector<M>;
  using MatN = Matrix<N, N>;
  using MatMN = Matrix<M, N>;
  using Result = DenseQpResult<N, M>;

  // llt_ is sized where it is constructed (move-assigning a fresh LLT would copy its unset status), with a
  // valid size even for bad arguments, which MINNORM_REQUIRE then reports.
  explicit DenseQp(int n = N, int m = M, DenseQpSettings settings = {})
      : settings_(settings), n_(n), m_(m), llt_(N == Eigen::Dynamic ? std::max(n, 0) : N) {
    MINNORM_REQUIRE(n >= 1 && m >= 0 && (N == Eigen::Dynamic || n == N) && (M == Eigen::Dynamic || m == M),
                    "DenseQp: sizes n = ", n, ", m = ", m, " for template sizes N = ", N, ", M = ", M);
    // Size every workspace once; solve() only writes into them.
    H_.setZero(n, n), J0_.setZero(n, n), J_.setZero(n, n), R_.setZero(n, n);
    d_.setZero(n), zdir_.setZero(n), r_.setZero(n), u_.setZero(n), np_.setZero(n), tmp_.setZero(n);
    active_.setZero(n);
    s_.setZero(m);
    res_.z.setZero(n), res_.lambda.setZero(m);
  }

  int n() const { return n_; }
  int m() const { return m_; }
  const DenseQpSettings& settings() const { return settings_; }

  // Factor H once (it is often constant in a control loop); false if it is not positive definite.
  bool set_hessian(const Eigen::Ref<const MatN>& H) {
    MINNORM_REQUIRE(H.rows() == n_ && H.cols() == n_, "DenseQp: H is ", H.rows(), "x", H.cols(), ", expected ", n_, "x",
                    n_);
    have_h_ = false;
    if (!H.allFinite()) return false;
    llt_.compute(H);
    if (llt_.info() != Eigen::Success) return false;
    // J0 = L^-T, upper triangular: solve L' J0 = I column by column (back substitution, in place).
    const auto& LL = llt_.matrixLLT();  // lower triangle holds L
    J_.setZero();
    for (int c = 0; c < n_; ++c) {
      for (int i = c; i >= 0; --i) {
        double v = i == c ? 1.0 : 0.0;
        for (int k = i + 1; k <= c; ++k) v -= LL(k, i) * J_(k, c);
        J_(i, c) = v / LL(i, i);
      }
    }
    J0_ = J_;
    H_ = H;
    have_h_ = true;
    return true;
  }

  // Solves with H from set_hessian().
  const Result& solve(const Eigen::Ref<const VecN>& g, const Eigen::Ref<const MatMN>& A,
                      const Eigen::Ref<const VecM>& b) {
    MINNORM_REQUIRE(g.size() == n_ && A.rows() == m_ && A.cols() == n_ && b.size() == m_, "DenseQp: g has ", g.size(),
                    " entries, A is ", A.rows(), "x", A.cols(), ", b has ", b.size(), "; expected ", n_, ", ", m_, "x",
                    n_, ", ", m_);
    res_.z.setZero(), res_.lambda.setZero();
    res_.iterations = 0, res_.active = 0;
    res_.objective = std::numeric_limits<double>::quiet_NaN();
    if (!have_h_) return finish(QpStatus::not_positive_definite);
    if (!g.allFinite() || !A.allFinite() || b.array().isNaN().any()) return finish(QpStatus::non_finite_input);
    if (m_ > 0 && (b.array() == -std::numeric_limits<double>::infinity()).any()) return finish(QpStatus::infeasible);
    run(g, A, b);
    return res_;
  }

  // Factors H, then solves.
  const Result& solve(const Eigen::Ref<const MatN>& H, const Eigen::Ref<const VecN>& g,
                      const Eigen::Ref<const MatMN>& A, const Eigen::Ref<const VecM>& b) {
    MINNORM_REQUIRE(H.rows() == n_ && H.cols() == n_, "DenseQp: H is ", H.rows(), "x", H.cols(), ", expected ", n_, "x",
                    n_);
    if (!H.allFinite()) {
      res_.z.setZero(), res_.lambda.setZero(), res_.iterations = 0, res_.active = 0;
      return finish(QpStatus::non_finite_input);
    }
    set_hessian(H);
    return solve(g, A, b);
  }

  const Result& result() const { return res_; }

 private:
  const Result& finish(QpStatus s) {
    res_.status = s;
    return res_;
  }

  // Slack of constraint i at z, b_i - A_i z, and its violation threshold.
  double slack(const Eigen::Ref<const MatMN>& A, const Eigen::Ref<const VecM>& b, int i) const {
    return b(i) - A.row(i).dot(res_.z.transpose());
  }
  double threshold(const Eigen::Ref<const MatMN>& A, const Eigen::Ref<const VecM>& b, int i) const {
    const double scale = std::max({1.0, std::isfinite(b(i)) ? std::abs(b(i)) : 0.0,
                                   A.row(i).template lpNorm<1>() * res_.z.template lpNorm<Eigen::Infinity>()});
    return settings_.feasibility_tolerance * scale;
  }

  void run(const Eigen::Ref<const VecN>& g, const Eigen::Ref<const MatMN>& A, const Eigen::Ref<const VecM>& b) {
    const int max_iter = settings_.max_iterations > 0 ? settings_.max_iterations : 5 * (n_ + m_) + 10;
    J_ = J0_;
    R_.setZero();
    int q = 0;  // active constraints: indices active_(0..q-1), multipliers u_(0..q-1)
    // Unconstrained minimum z = -H^-1 g = -J0 J0' g.
    tmp_.noalias() = J_.transpose() * g;
    res_.z.noalias() = -J_ * tmp_;
    int iter = 0;
    while (true) {
      // Step 1: the most violated constraint not in the active set.
      int p = -1;
      double worst = 0;
      for (int i = 0; i < m_; ++i) {
        s_(i) = slack(A, b, i);
        if (is_active(i, q)) continue;
        if (s_(i) < -threshold(A, b, i) && s_(i) < worst) worst = s_(i), p = i;
      }
      if (p < 0) break;             // primal feasible, dual feasible: optimal
      np_ = -A.row(p).transpose();  // the GI form n' z >= b0 with n = -A_p', b0 = -b_p
      double u_plus = 0;            // multiplier of the constraint being added
      // Step 2: move towards satisfying constraint p, dropping blocking constraints.
      while (true) {
        if (++iter > max_iter) {
          fill_lambda(q);
          res_.iterations = iter - 1, res_.active = q;
          objective(g);
          finish(QpStatus::max_iterations);
          return;
        }
        d_.noalias() = J_.transpose() * np_;
        const double dnorm = d_.norm();
        // Primal direction zdir = J2 d2 (J2: the columns of J past the active set), dual r = R^-1 d1.
        const double d2norm = d_.tail(n_ - q).norm();
        const bool dependent = !(d2norm > settings_.dependence_tolerance * dnorm);
        if (dependent) {
          zdir_.setZero();
        } else {
          zdir_.noalias() = J_.rightCols(n_ - q) * d_.tail(n_ - q);
        }
        double rmax = 0;
        for (int j = q - 1; j >= 0; --j) {
          double v = d_(j);
          for (int k = j + 1; k < q; ++k) v -= R_(j, k) * r_(k);
          r_(j) = v / R_(j, j);
          rmax = std::max(rmax, std::abs(r_(j)));
        }
        // Partial step t1: the largest dual step keeping every active multiplier >= 0.
        double t1 = std::numeric_limits<double>::infinity();
        int l = -1;
        for (int j = 0; j < q; ++j)
          if (r_(j) > 1e-15 * (1 + rmax) && u_(j) / r_(j) < t1) t1 = u_(j) / r_(j), l = j;
        // Full step t2: the primal step that makes constraint p active.
        const double sp = slack(A, b, p);
        double t2 = std::numeric_limits<double>::infinity();
        if (!dependent) t2 = -sp / zdir_.dot(np_);  // zdir' n = |d2|^2 > 0
        if (!std::isfinite(t1) && !std::isfinite(t2)) {
          // Constraint p cannot be satisfied together with the active ones (nor any dropped): infeasible.
          fill_lambda(q);
          res_.iterations = iter, res_.active = q;
          objective(g);
          finish(QpStatus::infeasible);
          return;
        }
        if (!std::isfinite(t2)) {
          // Dual step only: the new normal is dependent on the active ones; drop the blocking one.
          for (int j = 0; j < q; ++j) u_(j) -= t1 * r_(j);
          u_plus += t1;
          drop(l, q);
          continue;
        }
        const double t = std::min(t1, t2);
        res_.z.noalias() += t * zdir_;
        for (int j = 0; j < q; ++j) u_(j) -= t * r_(j);
        u_plus += t;
        if (t2 <= t1) {
          // Full step: add p.
          if (!add(p, q)) {
            // Cannot happen with d2 != 0; treated as dependence (infeasible) rather than dividing by ~0.
            fill_lambda(q);
            res_.iterations = iter, res_.active = q;
            objective(g);
            finish(QpStatus::infeasible);
            return;
          }
          u_(q - 1) = u_plus;
          break;
        }
        drop(l, q);  // partial step: the blocking constraint leaves, then try p again
      }
    }
    fill_lambda(q);
    res_.iterations = iter, res_.active = q;
    objective(g);
    finish(QpStatus::optimal);
  }

  bool is_active(int i, int q) const {
    for (int j = 0; j < q; ++j)
      if (active_(j) == i) return true;
    return false;
  }

  // d_ = J' n_p: rotate columns q..n-1 of J so that d_ has zeros below entry q, then R(:, q) = d_(0..q).
  bool add(int p, int& q) {
    for (int j = n_ - 1; j > q; --j) {
      const double a = d_(j - 1), c2 = d_(j);
      if (c2 == 0) continue;
      const double h = std::hypot(a, c2), c = a / h, s = c2 / h;
      d_(j - 1) = h, d_(j) = 0;
      for (int k = 0; k < n_; ++k) {
        const double x = J_(k, j - 1), y = J_(k, j);
        J_(k, j - 1) = c * x + s * y;
        J_(k, j) = -s * x + c * y;
      }
    }
    if (!(std::abs(d_(q)) > settings_.dependence_tolerance * d_.norm())) return false;
    for (int i = 0; i <= q; ++i) R_(i, q) = d_(i);
    active_(q) = p;
    ++q;
    return true;
  }

  // Remove active constraint at position l; restore R to upper triangular by rotations of rows (and the
  // same rotations of J's columns).
  void drop(int l, int& q) {
    for (int j = l; j < q - 1; ++j) {
      active_(j) = active_(j + 1);
      u_(j) = u_(j + 1);
      R_.col(j) = R_.col(j + 1);
    }
    R_.col(q - 1).setZero();
    --q;
    for (int j = l; j < q; ++j) {
      const double a = R_(j, j), c2 = R_(j + 1, j);
      if (c2 == 0) continue;
      const double h = std::hypot(a, c2), c = a / h, s = c2 / h;
      for (int k = j; k < q; ++k) {
        const double x = R_(j, k), y = R_(j + 1, k);
        R_(j, k) = c * x + s * y;
        R_(j + 1, k) = -s * x + c * y;
      }
      R_(j + 1, j) = 0;
      for (int k = 0; k < n_; ++k) {
        const double x = J_(k, j), y = J_(k, j + 1);
        J_(k, j) = c * x + s * y;
        J_(k, j + 1) = -s * x + c * y;
      }
    }
  }

  void fill_lambda(int q) {
    res_.lambda.setZero();
    for (int j = 0; j < q; ++j) res_.lambda(active_(j)) = u_(j);
  }

  void objective(const Eigen::Ref<const VecN>& g) {
    tmp_.noalias() = H_ * res_.z;
    res_.objective = 0.5 * res_.z.dot(tmp_) + g.dot(res_.z);
  }

  DenseQpSettings settings_;
  int n_, m_;
  bool have_h_ = false;
  Eigen::LLT<MatN> llt_;
  MatN H_, J0_, J_, R_;
  VecN d_, zdir_, r_, u_, np_, tmp_;
  Eigen::Matrix<int, N, 1> active_;
  VecM s_;
  Result res_;
};

}  // namespace minnorm
