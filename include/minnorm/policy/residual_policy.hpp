// The residual form u(x, theta) = u_m(x) + delta_u(x, theta): a fixed model-based controller plus a
// learned correction. If delta_u is linear in theta, so is u (offset u_m, same features).
#pragma once

#include "minnorm/core/concepts.hpp"
#include "minnorm/core/types.hpp"
#include "minnorm/policy/rbf_policy.hpp"

namespace minnorm {

template <class Base, class Learned>
requires Policy<Base, typename Learned::State> && Policy<Learned, typename Learned::State>
class ResidualPolicy {
 public:
  using State = typename Learned::State;
  using Input = typename Learned::Input;

  ResidualPolicy(Base base, Learned learned) : base_(std::move(base)), learned_(std::move(learned)) {}

  Input act(const State& x) const { return base_.act(x) + learned_.act(x); }
  Input act(const State& x, const VectorX& theta) const { return base_.act(x) + learned_.act(x, theta); }
  Input offset(const State& x) const { return base_.act(x) + learned_.offset(x); }
  MatrixX features(const State& x) const { return learned_.features(x); }
  int num_params() const { return learned_.num_params(); }
  const VectorX& theta() const { return learned_.theta(); }
  void set_theta(const VectorX& theta) { learned_.set_theta(theta); }
  const Base& base() const { return base_; }
  const Learned& learned() const { return learned_; }

 private:
  Base base_;
  Learned learned_;
};

namespace detail {
struct ZeroPolicy42 {  // the smallest base for the check below
  Vector<2> act(const Vector<4>&) const { return Vector<2>::Zero(); }
};
}  // namespace detail
static_assert(LinearInParameters<ResidualPolicy<detail::ZeroPolicy42, RbfPolicy<4, 2>>, Vector<4>>);

}  // namespace minnorm
