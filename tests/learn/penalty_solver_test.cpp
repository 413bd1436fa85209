// The exact penalty solver (learn/penalty_solver.hpp) against minimizers known in closed form, with a linear
// one-step map (so one linearization is exact): the hinge inactive everywhere (theta* is the quadratic part's own
// minimizer), active and smooth at theta* (a linear equation), and at its kink (a root of Delta~ = 0); then the KKT
// conditions at its solution of a random small problem, checked from the problem itself: stationarity with hinge
// multipliers in [0, lambda / n], complementarity, the loss it reports, and no lower loss nearby.
#include <cmath>
#include <vector>

#include "check.hpp"
#include "minnorm/clf/quadratic_clf.hpp"
#include "minnorm/core/random.hpp"
#include "minnorm/learn/penalty_solver.hpp"
#include "minnorm/learn/quadratic_part.hpp"

using namespace minnorm;

// u(x, theta) = K x + k0 + Phi(x) theta with Phi(x) = M[0] + sum_j x_j M[j + 1] (each NU x P).
template <int N, int NU>
struct AffinePolicy {
  using State = Vector<N>;
  using Input = Vector<NU>;
  std::vector<MatrixX> M;
  Matrix<NU, N> K = Matrix<NU, N>::Zero();
  Input k0 = Input::Zero();
  VectorX theta_;

  int num_params() const { return static_cast<int>(M[0].cols()); }
  MatrixX features(const State& x) const {
    MatrixX F = M[0];
    for (int j = 0; j < N; ++j) F += x(j) * M[j + 1];
    return F;
  }
  Input offset(const State& x) const { return K * x + k0; }
  Input act(const State& x, const VectorX& th) const { return offset(x) + features(x) * th; }
  Input act(const State& x) const { return act(x, theta_); }
  const VectorX& theta() const { return theta_; }
};

// The problem: x+ = Ad x + Bd u, V = x' P x, sigma = x' S x; Delta~_i and its gradient in u computed here, apart
// from the solver.
template <int N, int NU>
struct LinearProblem {
  AffinePolicy<N, NU> policy;
  Matrix<N, N> Ad, P, S;
  Matrix<N, NU> Bd;
  double dt = 0.1;
  std::vector<Vector<N>> states;

  QuadraticClf<N> clf() const { return QuadraticClf<N>(P, S, 1.0); }
  Vector<N> next(int i, const Vector<NU>& u) const { return Ad * states[i] + Bd * u; }
  double delta(int i, const VectorX& th) const {
    const Vector<N>& x = states[i];
    const Vector<N> xn = next(i, policy.act(x, th));
    return (xn.dot(P * xn) - x.dot(P * x)) / dt + x.dot(S * x);
  }
  Vector<NU> delta_gradient(int i, const VectorX& th) const {
    return 2.0 * Bd.transpose() * (P * next(i, policy.act(states[i], th))) / dt;
  }
  PenaltySolution solve(const QuadraticPart& q, double lambda, const PenaltySolverConfig& cfg = {}) const {
    const auto nx = [this](int i, const Vector<NU>& u) { return next(i, u); };
    return minimize_penalty_loss(policy, q, states, nx, clf(), dt, lambda, cfg);
  }
  double loss(const QuadraticPart& q, const VectorX& th, double lambda) const {
    double hinge = 0;
    for (int i = 0; i < static_cast<int>(states.size()); ++i) hinge += std::max(0.0, delta(i, th));
    return q.value(th) + lambda / static_cast<double>(states.size()) * hinge;
  }
};

// One state x0 = 1, u = theta (Phi = 1): x+ = 1.1 + 0.1 u (a = b = 1, dt = 0.1), V = x^2, sigma = x^2, so
// Delta~(u) = ((1.1 + 0.1 u)^2 - 1) / 0.1 + 1 = 3.1 + 2.2 u + 0.1 u^2 and F(theta) = theta^2 + lambda max(0, Delta~).
static LinearProblem<1, 1> one_state() {
  LinearProblem<1, 1> pb;
  pb.policy.M = {MatrixX::Ones(1, 1), MatrixX::Zero(1, 1)};
  pb.policy.theta_ = VectorX::Zero(1);
  pb.Ad << 1.1;
  pb.Bd << 0.1;
  pb.P << 1;
  pb.S << 1;
  pb.dt = 0.1;
  pb.states = {Vector<1>(1.0)};
  return pb;
}

int main() {
  // 1. The hinge inactive at the minimizer: a stable open loop (x+ = 0.9 x + 0.1 u) and a policy whose quadratic
  //    part (with a ridge, so u* is not 0) keeps Delta~ < 0 at every state: theta* = -(A + r I)^-1 c.
  {
    LinearProblem<1, 1> pb;
    MatrixX M0(1, 2), M1(1, 2);
    M0 << 0, 1;  // Phi(x) = [x, 1]
    M1 << 1, 0;
    pb.policy.M = {M0, M1};
    pb.policy.theta_ = VectorX::Zero(2);
    pb.policy.K << 0.3;
    pb.policy.k0 << 0.2;
    pb.Ad << 0.9;
    pb.Bd << 0.1;
    pb.P << 1;
    pb.S << 0.5;
    pb.states = {Vector<1>(-1.0), Vector<1>(-0.6), Vector<1>(-0.2), Vector<1>(0.3), Vector<1>(0.7), Vector<1>(1.0)};
    QuadraticPart q = quadratic_part(pb.policy, pb.states, 0.0, false);
    q.A.diagonal().array() += 0.1;
    const VectorX theta_q = q.A.llt().solve(-q.c);
    double worst = -INFINITY;
    for (int i = 0; i < 6; ++i) worst = std::max(worst, pb.delta(i, theta_q));
    CHECK_MSG(worst < -0.01, "the test problem's hinge is not inactive at theta_q: max Delta~ " << worst);
    const PenaltySolution r = pb.solve(q, 10.0);
    CHECK_MATRIX_NEAR(r.theta, theta_q, 1e-7);
    CHECK_NEAR(r.loss, q.value(theta_q), 1e-9);
    for (int i = 0; i < 6; ++i) {
      CHECK_MSG(r.alpha[i] < 1e-6, "state " << i << ": alpha " << r.alpha[i] << " where Delta~ < 0");
      CHECK_NEAR(r.margin[i], 10.0 * pb.delta(i, r.theta), 1e-7);
    }
    CHECK(r.outer_iterations <= 2);  // an affine map: the first linearization is exact, the second confirms it
  }

  // 2. The hinge active and smooth at the minimizer (lambda = 1): F' = 2 theta + lambda (2.2 + 0.2 theta) = 0 gives
  //    theta* = -lambda 2.2 / (2 + 0.2 lambda) = -1, where Delta~ = 1 > 0; F(theta*) = 1 + 1.
  {
    const LinearProblem<1, 1> pb = one_state();
    const QuadraticPart q = quadratic_part(pb.policy, pb.states, 0.0, false);
    CHECK(q.A(0, 0) == 1 && q.c(0) == 0 && q.c0 == 0);
    const PenaltySolution r = pb.solve(q, 1.0);
    CHECK_NEAR(r.theta(0), -1.0, 1e-7);
    CHECK_NEAR(r.loss, 2.0, 1e-8);
    CHECK_NEAR(r.alpha[0], 1.0, 1e-6);
    CHECK_NEAR(r.margin[0], 1.0, 1e-7);
  }

  // 3. At the kink (lambda = 100): the smooth stationary point -10 has Delta~ = -8.9 < 0, so theta* is the root of
  //    0.1 theta^2 + 2.2 theta + 3.1 = 0 nearest 0, theta* = (-2.2 + sqrt(3.6)) / 0.2, with the hinge multiplier
  //    from 2 theta* + lambda alpha (2.2 + 0.2 theta*) = 0 strictly inside (0, 1).
  {
    const LinearProblem<1, 1> pb = one_state();
    const QuadraticPart q = quadratic_part(pb.policy, pb.states, 0.0, false);
    const double lambda = 100, theta_star = (-2.2 + std::sqrt(3.6)) / 0.2;
    const double alpha_star = -2 * theta_star / (lambda * (2.2 + 0.2 * theta_star));
    CHECK(alpha_star > 0.01 && alpha_star < 0.02);
    const PenaltySolution r = pb.solve(q, lambda);
    CHECK_NEAR(r.theta(0), theta_star, 1e-7);
    CHECK_NEAR(r.loss, theta_star * theta_star, 1e-7);
    CHECK_NEAR(r.alpha[0], alpha_star, 1e-6);
    CHECK_NEAR(pb.delta(0, r.theta), 0.0, 1e-7);
  }

  // 4. KKT conditions on a random problem: 3 states, 2 inputs, 5 parameters, 40 states, partly unstable.
  {
    constexpr int N = 3, NU = 2, P = 5, n = 40;
    Rng rng(7);
    const auto random = [&](int rows, int cols, double scale) {
      MatrixX m(rows, cols);
      fill_normal(m, rng, scale);
      return m;
    };
    LinearProblem<N, NU> pb;
    for (int j = 0; j <= N; ++j) pb.policy.M.push_back(random(NU, P, 1.0));
    pb.policy.theta_ = VectorX::Zero(P);
    pb.policy.K = random(NU, N, 0.3);
    pb.dt = 0.05;
    pb.Ad = Matrix<N, N>::Identity() + pb.dt * random(N, N, 1.0);
    pb.Bd = pb.dt * random(N, NU, 1.0);
    const MatrixX L = random(N, N, 1.0);
    pb.P = L * L.transpose() + Matrix<N, N>::Identity();
    pb.S = 0.5 * Matrix<N, N>::Identity();
    for (int i = 0; i < n; ++i) pb.states.push_back(random(N, 1, 0.6));
    const QuadraticPart q = quadratic_part(pb.policy, pb.states, 0.0, false);
    const double lambda = 5, w = lambda / n;
    const PenaltySolution r = pb.solve(q, lambda);
    CHECK_MSG(r.kkt_violation < 1e-8, "duality gap " << r.kkt_violation);
    CHECK_NEAR(r.loss, pb.loss(q, r.theta, lambda), 1e-10 * (1 + r.loss));

    // Stationarity: grad Q + sum_i v_i Phi_i' grad_u Delta~_i = 0 with v_i = w alpha_i in [0, w]; complementarity:
    // v_i = 0 where Delta~_i < 0, v_i = w where Delta~_i > 0.
    const double tol = 1e-6;
    VectorX g = q.gradient(r.theta);
    const double g_scale = std::max(1.0, g.norm());
    int active = 0, inactive = 0, kink = 0, bad = 0;
    std::vector<int> at_kink;
    VectorX g_fixed = g;  // the gradient with the multipliers of the states off the kink set by their sign
    for (int i = 0; i < n; ++i) {
      const double D = pb.delta(i, r.theta), a = r.alpha[i];
      const VectorX gi = pb.policy.features(pb.states[i]).transpose() * pb.delta_gradient(i, r.theta);
      CHECK_MSG(a >= 0 && a <= 1, "state " << i << ": alpha " << a << " outside [0, 1]");
      CHECK_NEAR(r.margin[i], lambda * D, 1e-7 * (1 + std::abs(lambda * D)));
      g += (w * a) * gi;
      if (D > tol) {
        ++active, g_fixed += w * gi;
        if (a < 1 - 1e-6) ++bad;
      } else if (D < -tol) {
        ++inactive;
        if (a > 1e-6) ++bad;
      } else {
        ++kink, at_kink.push_back(i);
      }
    }
    CHECK_MSG(active > 0 && inactive > 0,
              "not a test of the hinge: " << active << " active, " << inactive << " inactive states");
    CHECK_MSG(bad == 0, bad << " states violate complementarity");
    CHECK_MSG(g.norm() / g_scale < 1e-6, "stationarity residual " << g.norm() / g_scale);
    // The same from the problem alone: multipliers of the kink states, fitted to cancel the rest of the gradient,
    // exist in [0, w] (the solver's alpha is not used).
    if (kink > 0) {
      MatrixX J(P, kink);
      for (int k = 0; k < kink; ++k) {
        const int i = at_kink[k];
        J.col(k) = w * pb.policy.features(pb.states[i]).transpose() * pb.delta_gradient(i, r.theta);
      }
      const VectorX a = J.colPivHouseholderQr().solve(-g_fixed);
      CHECK_MSG((J * a + g_fixed).norm() / g_scale < 1e-6, "no kink multipliers cancel the gradient");
      CHECK_MSG(a.minCoeff() > -1e-5 && a.maxCoeff() < 1 + 1e-5, "kink multipliers outside [0, 1]: " << a.transpose());
    } else {
      CHECK_MSG(g_fixed.norm() / g_scale < 1e-6, "stationarity residual " << g_fixed.norm() / g_scale);
    }
    std::printf("random problem: %d active, %d inactive, %d at the kink; loss %.10g\n", active, inactive, kink, r.loss);
    // Convex: no nearby point is lower.
    int lower = 0;
    for (int t = 0; t < 40; ++t) {
      VectorX d(P);
      fill_normal(d, rng, 1.0);
      d *= (t % 2 ? 1e-3 : 1e-1) / d.norm();
      if (pb.loss(q, VectorX(r.theta + d), lambda) < r.loss - 1e-12 * (1 + r.loss)) ++lower;
    }
    CHECK_MSG(lower == 0, lower << " of 40 perturbations lowered the loss below " << r.loss);
    // The thread count does not change the result.
    PenaltySolverConfig two;
    two.threads = 2;
    const PenaltySolution r2 = pb.solve(q, lambda, two);
    CHECK(r2.theta == r.theta && r2.loss == r.loss);
  }
  return minnorm_test::report();
}
