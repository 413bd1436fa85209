// A policy linear in its parameters: delta_u_j(x, theta) = sum_i m_i(x) sum_k phi_k(x) theta_{j,i,k},
// with Gaussian RBFs phi_k and multipliers m_i. Plain RBFs: m = 1. The structured basis multiplies
// the RBFs by the components of the model's u_m(x) and b_m(x)' / ||b_m(x)||^2 (structured_basis.hpp).
// Linear in theta, so the paper's penalty loss stays convex (its lemma).
#pragma once

#include <concepts>

#include "minnorm/core/concepts.hpp"
#include "minnorm/policy/rbf_basis.hpp"

namespace minnorm {

// Multipliers for plain RBFs: one constant 1.
template <int N>
struct UnitMultiplier {
  static constexpr int size = 1;
  Vector<1> operator()(const Vector<N>&) const { return Vector<1>::Ones(); }
};

// What multiplies each RBF: `size` values m(x) (UnitMultiplier; MinNormStructure in structured_basis.hpp).
template <class M, int N>
concept RbfMultipliers = requires(const M& m, const Vector<N>& x) {
  requires std::same_as < std::remove_cv_t<decltype(M::size)>,
  int > ;
  { m(x) } -> std::convertible_to<Vector<M::size>>;
};

template <int N, int NU, class Multipliers = UnitMultiplier<N>>
requires RbfMultipliers<Multipliers, N>
class RbfPolicy {
 public:
  static constexpr int M = Multipliers::size;
  using State = Vector<N>;
  using Input = Vector<NU>;

  RbfPolicy(RbfBasis<N> basis, Multipliers m = {}) : basis_(std::move(basis)), m_(std::move(m)) {
    theta_ = VectorX::Zero(num_params());
  }

  int num_params() const { return NU * M * basis_.size(); }
  int num_centres() const { return basis_.size(); }
  const RbfBasis<N>& basis() const { return basis_; }
  const Multipliers& multipliers() const { return m_; }
  const VectorX& theta() const { return theta_; }
  void set_theta(const VectorX& theta) {
    MINNORM_REQUIRE(theta.size() == num_params(), "RbfPolicy: theta has ", theta.size(), " entries, expected ",
                    num_params());
    MINNORM_CHECK_FINITE(theta, "RbfPolicy::set_theta");
    theta_ = theta;
  }

  // Phi(x), NU x num_params, with theta laid out as [j][i][k] (output, multiplier, centre).
  MatrixX features(const State& x) const {
    const VectorX phi = basis_.evaluate(x);
    const Vector<M> m = m_(x);
    const int K = basis_.size();
    MatrixX F = MatrixX::Zero(NU, num_params());
    for (int j = 0; j < NU; ++j)
      for (int i = 0; i < M; ++i) F.row(j).segment((j * M + i) * K, K) = m(i) * phi.transpose();
    return F;
  }
  Input offset(const State&) const { return Input::Zero(); }

  Input act(const State& x, const VectorX& theta) const {
    MINNORM_REQUIRE(theta.size() == num_params(), "RbfPolicy: theta has ", theta.size(), " entries, expected ",
                    num_params());
    const int K = basis_.size();
    // phi on the stack for bases up to kStack centres (the usual case: act runs every control period),
    // aligned as Eigen's heap is: Eigen computes the first unaligned entries with scalar exp and the rest with
    // packet exp, so an unaligned buffer would give different last bits on different thread stacks.
    constexpr int kStack = 1024;
    alignas(EIGEN_MAX_ALIGN_BYTES) double buffer[kStack];
    VectorX heap;
    if (K > kStack) heap.resize(K);
    Eigen::Map<VectorX> phi(K > kStack ? heap.data() : buffer, K);
    basis_.evaluate(x, phi);
    const Vector<M> m = m_(x);
    // theta as a K x (NU M) matrix: column (j, i) holds theta_{j,i,.}.
    const Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, NU * M>> Theta(theta.data(), K, NU * M);
    const Eigen::Matrix<double, NU * M, 1> s = Theta.transpose() * phi;
    Input u;
    for (int j = 0; j < NU; ++j) u(j) = s.template segment<M>(j * M).dot(m);
    return u;
  }
  Input act(const State& x) const { return act(x, theta_); }

 private:
  RbfBasis<N> basis_;
  Multipliers m_;
  VectorX theta_;
};
static_assert(LinearInParameters<RbfPolicy<4, 2>, Vector<4>>);

}  // namespace minnorm
