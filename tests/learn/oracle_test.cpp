// The oracle's solution satisfies its optimality conditions: the interior-point duality gap is closed, the hinge
// multipliers are complementary to the margins, and no random perturbation of theta lowers the exact data loss.
#include "minnorm/learn/oracle.hpp"
#include "check.hpp"
#include "minnorm/control/min_norm_controller.hpp"
#include "minnorm/eval/controller_metrics.hpp"
#include "minnorm/policy/rbf_policy.hpp"
#include "minnorm/policy/residual_policy.hpp"
#include "minnorm/systems/double_pendulum.hpp"
#include "minnorm/systems/double_pendulum_clf.hpp"
#include "minnorm/systems/simulated_plant.hpp"

using namespace minnorm;

int main() {
  const QuadraticClf<4> clf = double_pendulum_clf();
  const EllipsoidSampler<4> region(clf.P(), clf.level());
  const MinNormController u_m(DoublePendulum::half_model(), clf);
  const ResidualPolicy policy(u_m, RbfPolicy<4, 2>(RbfBasis<4>(region, 40, 1.5, 3)));
  const SimulatedPlant<DoublePendulum> plant(DoublePendulum::truth(), 0.05, 10);
  Rng rng(2);
  const auto states = region.sample(rng, 600);
  const double lambda = 10;
  const PenaltySolution r = oracle_minimize(policy, plant, clf, states, lambda);
  CHECK_MSG(r.kkt_violation < 1e-7, "duality gap " << r.kkt_violation);
  CHECK_MSG(r.stationarity < 1e-5, "stationarity " << r.stationarity);
  // Complementarity, sample by sample: alpha = 0 where the margin is negative, 1 where positive.
  int bad = 0;
  for (size_t i = 0; i < states.size(); ++i) {
    const double m = r.margin[i] / lambda, a = r.alpha[i];
    if ((m < -1e-3 && a > 1e-4) || (m > 1e-3 && a < 1 - 1e-4)) ++bad;
  }
  CHECK_MSG(bad == 0, bad << " samples violate complementarity");
  const double zero_loss = data_loss(policy, VectorX::Zero(policy.num_params()), plant, clf, states, lambda);
  CHECK_MSG(r.loss < zero_loss, "oracle " << r.loss << " vs model-only " << zero_loss);
  int lower = 0;
  for (int t = 0; t < 40; ++t) {
    VectorX d(policy.num_params());
    fill_normal(d, rng, 1.0);
    d *= (t % 2 ? 1e-2 : 1e-1) / d.norm();
    if (data_loss(policy, VectorX(r.theta + d), plant, clf, states, lambda) < r.loss - 1e-9 * r.loss) ++lower;
  }
  CHECK_MSG(lower == 0, lower << " of 40 perturbations lowered the loss below " << r.loss);
  return minnorm_test::report();
}
