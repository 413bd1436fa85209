// The min-norm stabilizing controller of a control-affine system and a CLF:
// u*(x) = argmin ||u||^2 s.t. grad V(x) (f(x) + g(x) u) <= -sigma(x), optionally within a box.
// Built on a model it is the paper's u_m; built on the true plant it is the reference u*.
#pragma once

#include <optional>

#include "minnorm/control/min_norm.hpp"
#include "minnorm/core/concepts.hpp"

namespace minnorm {

template <ControlAffineSystem S, class C>
requires Clf<C, S::nx>
class MinNormController {
 public:
  using State = typename S::State;
  using Input = Vector<S::nu>;

  MinNormController(S system, C clf) : system_(std::move(system)), clf_(std::move(clf)) {}
  MinNormController(S system, C clf, const Input& lo, const Input& hi)
      : system_(std::move(system)), clf_(std::move(clf)), lo_(lo), hi_(hi) {
    MINNORM_REQUIRE((lo.array() <= 0).all() && (hi.array() >= 0).all(),
                    "MinNormController: the box must contain u = 0, lo = ", lo.transpose(), ", hi = ", hi.transpose());
  }

  // a = grad V f + sigma, b = grad V g: the constraint reads a + b u <= 0.
  void constraint(const State& x, double& a, Matrix<1, S::nu>& b) const {
    const Matrix<1, S::nx> dV = clf_.gradient(x);
    a = dV * system_.f(x) + clf_.sigma(x);
    b = dV * system_.g(x);
  }
  MinNormResult<S::nu> solve(const State& x) const {
    double a;
    Matrix<1, S::nu> b;
    return solve(x, a, b);
  }
  // The same, also returning the constraint a + b u <= 0 it solved (one evaluation of f and g for both).
  MinNormResult<S::nu> solve(const State& x, double& a, Matrix<1, S::nu>& b) const {
    constraint(x, a, b);
    return lo_ ? min_norm_bounded<S::nu>(a, b, *lo_, *hi_) : min_norm_solve<S::nu>(a, b);
  }
  Input act(const State& x) const { return solve(x).u; }
  // The CLF condition's left side for input u: grad V (f + g u) + sigma (<= 0 is satisfied).
  double delta(const State& x, const Input& u) const {
    double a;
    Matrix<1, S::nu> b;
    constraint(x, a, b);
    return a + b.dot(u.transpose());
  }
  const S& system() const { return system_; }
  const C& clf() const { return clf_; }

 private:
  S system_;
  C clf_;
  std::optional<Input> lo_, hi_;
};

static_assert(Policy<MinNormController<detail::Integrator1, detail::Bowl1>, Vector<1>>);

}  // namespace minnorm
