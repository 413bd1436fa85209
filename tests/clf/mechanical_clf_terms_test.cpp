// The CLF-terms features: the regression row and the evaluation agree (row . theta = delta_a + delta_b u for any
// theta), the terms vanish at the equilibrium, and with exact targets on the double pendulum (truth: masses and
// lengths 1, model: 0.5) least squares over these features recovers a and b of the true plant.
#include "minnorm/clf/mechanical_clf_terms.hpp"
#include "check.hpp"
#include "minnorm/control/min_norm_controller.hpp"
#include "minnorm/systems/double_pendulum.hpp"
#include "minnorm/systems/double_pendulum_clf.hpp"

using namespace minnorm;

int main() {
  const auto clf = double_pendulum_clf();
  const EllipsoidSampler<4> region(clf.P(), clf.level());
  Rng rng(3);
  const auto terms = make_mechanical_clf_terms(region, 32, 0.6, rng);
  CHECK(terms.num_params() == 32 * (2 * 7 + 4));
  CHECK_THROWS(make_mechanical_clf_terms(region, 0, 0.6, rng));

  // Row and evaluation agree.
  const VectorX theta = VectorX::Random(terms.num_params());
  VectorX row(terms.num_params());
  for (int k = 0; k < 20; ++k) {
    const Vector<4> x = region.sample(rng);
    const Vector<2> c = clf.gradient(x).tail<2>().transpose(), u = Vector<2>::Random() * 5;
    terms.row(x, c, u, row);
    double da;
    Matrix<1, 2> db;
    terms.residual(x, c, theta, da, db);
    CHECK_NEAR(row.dot(theta), da + db.dot(u.transpose()), 1e-9 * (1 + std::abs(da)));
  }
  {
    double da;
    Matrix<1, 2> db;
    terms.residual(Vector<4>::Zero(), Vector<2>::Zero(), theta, da, db);
    CHECK(da == 0 && db.isZero());  // c = 0 at x = 0
  }

  // Exact targets: the true plant's (a, b) minus the model's, at 4,000 states, three inputs each.
  using Ctrl = MinNormController<DoublePendulum, QuadraticClf<4>>;
  const Ctrl model(DoublePendulum::half_model(), clf), truth(DoublePendulum::truth(), clf);
  MatrixX A = MatrixX::Zero(terms.num_params(), terms.num_params());
  VectorX rhs = VectorX::Zero(terms.num_params());
  for (int i = 0; i < 4000; ++i) {
    const Vector<4> x = region.sample(rng);
    double am, at;
    Matrix<1, 2> bm, bt;
    model.constraint(x, am, bm);
    truth.constraint(x, at, bt);
    const Vector<2> c = clf.gradient(x).tail<2>().transpose();
    for (const Vector<2>& u : {Vector<2>(0, 0), Vector<2>(1, 0), Vector<2>(0, 1)}) {
      terms.row(x, c, u, row);
      A.selfadjointView<Eigen::Lower>().rankUpdate(row);
      rhs += row * ((at - am) + (bt - bm).dot(u.transpose()));
    }
  }
  MatrixX Af = A.selfadjointView<Eigen::Lower>();
  Af.diagonal().array() += 1e-9 * Af.diagonal().mean();
  const VectorX fit = Af.ldlt().solve(rhs);
  double err_a = 0, norm_a = 0, err_b = 0, norm_b = 0, model_err_b = 0;
  for (int i = 0; i < 500; ++i) {
    const Vector<4> x = region.sample(rng);
    double am, at, da;
    Matrix<1, 2> bm, bt, db;
    model.constraint(x, am, bm);
    truth.constraint(x, at, bt);
    terms.residual(x, clf.gradient(x).tail<2>().transpose(), fit, da, db);
    err_a += std::abs(am + da - at), norm_a += std::abs(at - am);
    err_b += (bm + db - bt).norm(), norm_b += bt.norm(), model_err_b += (bm - bt).norm();
  }
  // The model's own errors are of the order of the terms themselves; the fit removes almost all of them.
  CHECK_MSG(err_a < 0.05 * norm_a, "a: mean error " << err_a / 500 << " against the model's " << norm_a / 500);
  CHECK_MSG(err_b < 0.05 * norm_b && err_b < 0.01 * model_err_b,
            "b: mean error " << err_b / 500 << ", model's " << model_err_b / 500 << ", |b| " << norm_b / 500);
  return minnorm_test::report();
}
