// Penalty loss: Delta~ tends to the continuous-time grad V (f + g u) + sigma as dt -> 0; the loss of a
// residual RBF policy is convex in theta along random segments on a fixed sample set (the paper's
// lemma), exactly with the continuous-time Delta and within rounding with the dt = 0.01 data estimate.
#include "minnorm/loss/penalty_loss.hpp"
#include "check.hpp"
#include "minnorm/control/min_norm_controller.hpp"
#include "minnorm/policy/rbf_policy.hpp"
#include "minnorm/policy/residual_policy.hpp"
#include "minnorm/systems/double_pendulum.hpp"
#include "minnorm/systems/double_pendulum_clf.hpp"
#include "minnorm/systems/simulated_plant.hpp"

using namespace minnorm;

int main() {
  const QuadraticClf<4> clf = double_pendulum_clf();
  const EllipsoidSampler<4> region(clf.P(), clf.level());
  const MinNormController truth(DoublePendulum::truth(), clf), u_m(DoublePendulum::half_model(), clf);
  Rng rng(8);
  for (int t = 0; t < 5; ++t) {
    const Vector<4> x = region.sample(rng);
    const Vector<2> u = normal_vector<2>(rng);
    const SimulatedPlant<DoublePendulum> plant(DoublePendulum::truth(), 1e-5, 1);
    CHECK_NEAR(delta_tilde<4>(clf, x, plant.transition(x, u), plant.dt()), truth.delta(x, u), 1e-3);
  }
  CHECK_NEAR(penalty_loss(Vector<2>(3, 4), -1.0, 10), 25.0, 0);
  CHECK_NEAR(penalty_loss(Vector<2>(3, 4), 0.5, 10), 30.0, 1e-12);

  const ResidualPolicy policy(u_m, RbfPolicy<4, 2>(RbfBasis<4>(region, 50, 1.5, 2)));
  const auto states = region.sample(rng, 200);
  const double lambda = 10;
  const auto ct_loss = [&](const VectorX& th) {
    double s = 0;
    for (const auto& x : states) {
      const Vector<2> u = policy.act(x, th);
      s += penalty_loss(u, truth.delta(x, u), lambda);
    }
    return s / states.size();
  };
  const SimulatedPlant<DoublePendulum> plant(DoublePendulum::truth(), 0.01, 4);
  const auto dt_loss = [&](const VectorX& th) { return data_loss(policy, th, plant, clf, states, lambda); };
  int ct_bad = 0, dt_bad = 0;
  for (int seg = 0; seg < 30; ++seg) {
    VectorX a(policy.num_params()), b(policy.num_params());
    fill_normal(a, rng, 2.0), fill_normal(b, rng, 2.0);
    for (double s : {0.25, 0.5, 0.75}) {
      const VectorX m = (1 - s) * a + s * b;
      ct_bad += ct_loss(m) > (1 - s) * ct_loss(a) + s * ct_loss(b) + 1e-9;
      dt_bad += dt_loss(m) > (1 - s) * dt_loss(a) + s * dt_loss(b) + 1e-6;
    }
  }
  CHECK_MSG(ct_bad == 0, ct_bad << " convexity violations (continuous time)");
  CHECK_MSG(dt_bad == 0, dt_bad << " convexity violations (dt = 0.01 data loss)");
  return minnorm_test::report();
}
