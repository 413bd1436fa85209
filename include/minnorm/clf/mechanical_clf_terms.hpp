// Features for the residuals of the CLF's derivative terms a(x) = grad V f + sigma and b(x) = grad V g of a fully
// actuated mechanical system, x = (q, qdot), M(q) qddot + h(q, qdot) = u, over a model's (a_m, b_m). There
// g = [0; M(q)^-1], so with c(x) = dV/dqdot (known from the CLF):
//   b(x) - b_m(x) = c(x)' dW(q),        dW = M^-1 - M_m^-1 (a function of q only),
//   a(x) - a_m(x) = c(x)' dphi(x),      dphi = M^-1 (-h) - M_m^-1 (-h_m) (zero at the equilibrium).
// Each entry of dW is a sum of Gaussian RBFs over q; each entry of dphi the Lagrangian form (q_j, qdot_j and
// qdot_a qdot_b, each times RBFs over q: gravity, damping and Coriolis terms), so the learned a and b keep the
// structure and vanish where the true ones do (x = 0). Linear in theta: least squares on one-step data is exact.
// Evaluation allocates nothing (stack buffers, at most kMaxCentres centres).
#pragma once

#include "minnorm/policy/rbf_basis.hpp"

namespace minnorm {

template <int N>
class MechanicalClfTerms {
 public:
  static_assert(N % 2 == 0, "a mechanical state is x = (q, qdot)");
  static constexpr int n = N / 2;          // joints = inputs (fully actuated)
  static constexpr int kMaxCentres = 512;  // stack buffers below
  static constexpr int kPairs = n * (n + 1) / 2;
  // Per entry of dphi and per centre: q_j (gravity), qdot_j (damping), qdot_a qdot_b for a <= b (Coriolis).
  static constexpr int kPerCentre = n + n + kPairs;
  using State = Vector<N>;
  using Joints = Vector<n>;

  explicit MechanicalClfTerms(RbfBasis<n> q_rbf) : q_rbf_(std::move(q_rbf)) {
    MINNORM_REQUIRE(q_rbf_.size() <= kMaxCentres, "MechanicalClfTerms: ", q_rbf_.size(), " centres, at most ",
                    kMaxCentres);
  }

  const RbfBasis<n>& q_rbf() const { return q_rbf_; }
  int num_a() const { return n * kPerCentre * q_rbf_.size(); }
  int num_b() const { return n * n * q_rbf_.size(); }
  int num_params() const { return num_a() + num_b(); }

  // The regression row of one transition: delta_a + delta_b u = row . theta, for c = dV/dqdot at x and input u.
  template <class Out>
  void row(const State& x, const Joints& c, const Joints& u, Out&& out) const {
    Buffer s;
    rbfs(x, s);
    const auto m = monomials(x);
    const int k = q_rbf_.size();
    int at = 0;
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < kPerCentre; ++j, at += k) out.segment(at, k) = (c(i) * m(j)) * s;
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j, at += k) out.segment(at, k) = (c(i) * u(j)) * s;
  }

  // delta_a and delta_b at x for parameters theta (num_params() entries).
  void residual(const State& x, const Joints& c, const VectorX& theta, double& delta_a, Matrix<1, n>& delta_b) const {
    Buffer s;
    rbfs(x, s);
    const auto m = monomials(x);
    const int k = q_rbf_.size();
    delta_a = 0;
    int at = 0;
    for (int i = 0; i < n; ++i) {
      double dphi_i = 0;
      for (int j = 0; j < kPerCentre; ++j, at += k) dphi_i += m(j) * theta.segment(at, k).dot(s);
      delta_a += c(i) * dphi_i;
    }
    delta_b.setZero();
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j, at += k) delta_b(j) += c(i) * theta.segment(at, k).dot(s);
  }

 private:
  using Buffer = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxCentres, 1>;
  void rbfs(const State& x, Buffer& s) const {
    s.resize(q_rbf_.size());
    q_rbf_.evaluate(x.template head<n>(), s);
  }
  // M qddot + C(q, qdot) qdot + G(q) + D(q) qdot = u makes phi = M^-1 (-h) a sum of these monomials times functions
  // of q (G(0) = 0 at the equilibrium, so G = sum_j q_j G_j(q)).
  static Vector<kPerCentre> monomials(const State& x) {
    Vector<kPerCentre> m;
    m.template head<N>() = x;
    int at = N;
    for (int a = 0; a < n; ++a)
      for (int b = a; b < n; ++b) m(at++) = x(n + a) * x(n + b);
    return m;
  }
  RbfBasis<n> q_rbf_;
};

// Centres at the q of states drawn uniformly in W^c from rng; width in rad.
template <int N>
MechanicalClfTerms<N> make_mechanical_clf_terms(const EllipsoidSampler<N>& region, int q_centres, double q_width,
                                                Rng& rng) {
  constexpr int n = N / 2;
  MINNORM_REQUIRE(q_centres >= 1, "make_mechanical_clf_terms: ", q_centres, " centres, expected >= 1");
  Eigen::Matrix<double, Eigen::Dynamic, n> qc(q_centres, n);
  for (int k = 0; k < q_centres; ++k) qc.row(k) = region.sample(rng).template head<n>().transpose();
  return MechanicalClfTerms<N>(RbfBasis<n>(Matrix<n, n>::Identity(), qc, q_width));
}

}  // namespace minnorm
