// The min-norm law of learned CLF terms: with no learned residual it is the model's min-norm controller (closed
// form and under a box); with a residual it solves the learned constraint a + b u <= 0 with the least ||u||; the
// margin asks (1 + margin) sigma; bad arguments are refused.
#include "minnorm/control/clf_terms_controller.hpp"
#include "check.hpp"
#include "minnorm/control/min_norm_controller.hpp"
#include "minnorm/systems/double_pendulum.hpp"
#include "minnorm/systems/double_pendulum_clf.hpp"

using namespace minnorm;

int main() {
  using Ctrl = MinNormController<DoublePendulum, QuadraticClf<4>>;
  const auto clf = double_pendulum_clf();
  const EllipsoidSampler<4> region(clf.P(), clf.level());
  Rng rng(5);
  const auto terms = std::make_shared<const MechanicalClfTerms<4>>(make_mechanical_clf_terms(region, 8, 0.6, rng));
  const Ctrl model(DoublePendulum::half_model(), clf);
  const Vector<2> hi(3, 3);
  const Ctrl boxed(DoublePendulum::half_model(), clf, -hi, hi);
  const VectorX zero = VectorX::Zero(terms->num_params()), theta = VectorX::Random(terms->num_params()) * 0.3;
  const ClfTermsController<Ctrl> same(model, terms, zero), same_boxed(boxed, terms, zero, 3.0);
  const ClfTermsController<Ctrl> learned(model, terms, theta), margin(model, terms, theta, 1e300 * 1e300, 0.5);
  int active = 0;
  for (int k = 0; k < 200; ++k) {
    const Vector<4> x = region.sample(rng);
    CHECK_MATRIX_NEAR(same(x), model.act(x), 1e-12);
    CHECK_MATRIX_NEAR(same_boxed(x), boxed.act(x), 1e-12);
    CHECK(same_boxed(x).cwiseAbs().maxCoeff() <= 3.0);
    double a, a_m;
    Matrix<1, 2> b, b_m;
    learned.constraint(x, a, b);
    const Vector<2> u = learned(x);
    if (a > 0) {
      ++active;
      CHECK_NEAR(a + b.dot(u.transpose()), 0.0, 1e-9 * (1 + std::abs(a)));  // on the boundary
      CHECK_NEAR(u.norm(), a / b.norm(), 1e-9 * (1 + u.norm()));            // the least-norm point of it
    } else {
      CHECK(u.isZero());
    }
    margin.constraint(x, a_m, b_m);
    CHECK_NEAR(a_m - a, 0.5 * clf.sigma(x), 1e-9 * (1 + std::abs(a)));
    CHECK(b_m == b);
  }
  CHECK(active > 20);
  CHECK_THROWS(ClfTermsController<Ctrl>(model, terms, VectorX::Zero(3)));
  CHECK_THROWS(ClfTermsController<Ctrl>(model, nullptr, zero));
  CHECK_THROWS(ClfTermsController<Ctrl>(model, terms, zero, -1.0));
  CHECK_THROWS(ClfTermsController<Ctrl>(model, terms, zero, 1.0, -0.1));
  return minnorm_test::report();
}
