// The min-norm controller of learned CLF terms: a = a_m + delta_a, b = b_m + delta_b (the model's terms plus the
// learned residuals of clf/mechanical_clf_terms.hpp), then the exact min-norm law u = argmin ||u||^2 s.t.
// a + margin sigma + b u <= 0: closed form, or the exact box solver (control/min_norm.hpp) under an input box.
// A value: copies share the (immutable) features and hold theta, so it is safe to call from several threads.
#pragma once

#include <limits>
#include <memory>

#include "minnorm/clf/mechanical_clf_terms.hpp"
#include "minnorm/control/min_norm.hpp"

namespace minnorm {

// Model: a controller with constraint(x, a_m, b_m) and clf() (control/min_norm_controller.hpp).
template <class Model>
class ClfTermsController {
 public:
  using State = typename Model::State;
  using Input = typename Model::Input;
  static constexpr int N = State::RowsAtCompileTime, NU = Input::RowsAtCompileTime;
  using Terms = MechanicalClfTerms<N>;
  static_assert(Terms::n == NU, "ClfTermsController: a fully actuated mechanical system (nu = nx / 2)");

  // input_limit: |u_j| <= input_limit (infinity: none). margin: the law asks dV/dt <= -(1 + margin) sigma.
  ClfTermsController(Model model, std::shared_ptr<const Terms> terms, VectorX theta,
                     double input_limit = std::numeric_limits<double>::infinity(), double margin = 0)
      : model_(std::move(model)),
        terms_(std::move(terms)),
        theta_(std::move(theta)),
        limit_(input_limit),
        margin_(margin) {
    MINNORM_REQUIRE(terms_ != nullptr, "ClfTermsController: no features");
    MINNORM_REQUIRE(theta_.size() == terms_->num_params(), "ClfTermsController: theta has ", theta_.size(),
                    " entries, the features ", terms_->num_params());
    MINNORM_CHECK_FINITE(theta_, "ClfTermsController: theta");
    MINNORM_REQUIRE(input_limit > 0, "ClfTermsController: input_limit is ", input_limit, ", expected > 0");
    MINNORM_REQUIRE(margin >= 0 && std::isfinite(margin), "ClfTermsController: margin is ", margin,
                    ", expected finite and >= 0");
  }

  // The learned constraint a + b u <= 0 at x (the margin included in a).
  void constraint(const State& x, double& a, Matrix<1, NU>& b) const {
    model_.constraint(x, a, b);
    const Vector<NU> c = model_.clf().gradient(x).template tail<NU>().transpose();
    double da;
    Matrix<1, NU> db;
    terms_->residual(x, c, theta_, da, db);
    a += da + margin_ * model_.clf().sigma(x);
    b += db;
  }
  Input operator()(const State& x) const {
    double a;
    Matrix<1, NU> b;
    constraint(x, a, b);
    if (!std::isfinite(limit_)) return min_norm_solve<NU>(a, b).u;
    const Input hi = Input::Constant(limit_);
    return min_norm_bounded<NU>(a, b, -hi, hi).u;
  }

  const Model& model() const { return model_; }
  const Terms& terms() const { return *terms_; }
  const VectorX& theta() const { return theta_; }
  double input_limit() const { return limit_; }
  double margin() const { return margin_; }

 private:
  Model model_;
  std::shared_ptr<const Terms> terms_;
  VectorX theta_;
  double limit_, margin_;
};

}  // namespace minnorm
