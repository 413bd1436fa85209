// Learner "terms" on the double pendulum (truth: masses and lengths 1; model: 0.5), small budget: it meets the
// Learner concept, sees only transitions (env_steps counts them), recovers the true plant's a and b from them, and its
// min-norm law is close to the true u*; the same seed gives the same parameters; bad settings are refused.
#include "minnorm/learn/clf_terms_fit.hpp"
#include "check.hpp"
#include "minnorm/control/min_norm_controller.hpp"
#include "minnorm/eval/controller_metrics.hpp"
#include "minnorm/policy/rbf_policy.hpp"
#include "minnorm/policy/residual_policy.hpp"
#include "minnorm/systems/double_pendulum.hpp"
#include "minnorm/systems/double_pendulum_clf.hpp"
#include "minnorm/systems/simulated_plant.hpp"

using namespace minnorm;
using Ctrl = MinNormController<DoublePendulum, QuadraticClf<4>>;
using Residual = ResidualPolicy<Ctrl, RbfPolicy<4, 2>>;
using Problem = PenaltyProblem<Residual, SimulatedPlant<DoublePendulum>, QuadraticClf<4>>;
static_assert(Learner<ClfTermsFit<Problem>> && !LinearLearner<ClfTermsFit<Problem>>);

int main() {
  const auto clf = double_pendulum_clf();
  const EllipsoidSampler<4> region(clf.P(), clf.level());
  const Ctrl model(DoublePendulum::half_model(), clf), truth(DoublePendulum::truth(), clf);
  const Residual policy(model, RbfPolicy<4, 2>(RbfBasis<4>(region, 4, 1.5, 1)));
  const SimulatedPlant<DoublePendulum> plant(DoublePendulum::truth(), 0.001, 10);
  const Problem problem{policy, plant, clf, region, 1e4};
  ClfTermsFitConfig cfg;
  cfg.centres = 48, cfg.width = 0.6;
  const auto train = [&](std::uint64_t seed) {
    Rng rng(seed);
    ClfTermsFit<Problem> l(problem, cfg, rng);
    train_learner(l, 240, rng);  // 12,000 transitions = 12 s of data
    return l;
  };
  auto l = train(1);
  CHECK(l.env_steps() == 240 * 50 && l.rows() == 240 * 50);
  const auto ctrl = l.controller();
  CHECK(l.solves() == 1);
  CHECK(l.controller().theta() == ctrl.theta() && l.solves() == 1);  // no new data: no new solve

  Rng test_rng(99);
  const auto states = region.sample(test_rng, 400);
  double err_a = 0, scale_a = 0, err_b = 0, scale_b = 0;
  for (const auto& x : states) {
    double a, at;
    Matrix<1, 2> b, bt;
    ctrl.constraint(x, a, b);
    truth.constraint(x, at, bt);
    err_a += std::abs(a - at), scale_a += std::abs(at) + clf.sigma(x);
    err_b += (b - bt).norm(), scale_b += bt.norm();
  }
  CHECK_MSG(err_a < 0.03 * scale_a, "a: mean error " << err_a / 400 << ", scale " << scale_a / 400);
  CHECK_MSG(err_b < 0.03 * scale_b, "b: mean error " << err_b / 400 << ", |b| " << scale_b / 400);
  const auto e = controller_errors(
      ctrl, [&](const Vector<4>& x) { return truth.act(x); }, states);
  const auto e_model = controller_errors([&](const Vector<4>& x) { return model.act(x); },
                                         [&](const Vector<4>& x) { return truth.act(x); }, states);
  CHECK_MSG(e.R_total < 0.05 && e_model.R_total > 0.5, "R_total " << e.R_total << ", model's " << e_model.R_total);

  CHECK(train(1).controller().theta() == ctrl.theta());  // reproducible
  CHECK(train(2).controller().theta() != ctrl.theta());

  Rng rng(1);
  ClfTermsFitConfig bad = cfg;
  bad.centres = 0;
  CHECK_THROWS(ClfTermsFit<Problem>(problem, bad, rng));
  bad = cfg, bad.ridge = -1;
  CHECK_THROWS(ClfTermsFit<Problem>(problem, bad, rng));
  bad = cfg, bad.probe = 0;
  CHECK_THROWS(ClfTermsFit<Problem>(problem, bad, rng));
  bad = cfg, bad.centres = MechanicalClfTerms<4>::kMaxCentres + 1;
  CHECK_THROWS(ClfTermsFit<Problem>(problem, bad, rng));
  return minnorm_test::report();
}
