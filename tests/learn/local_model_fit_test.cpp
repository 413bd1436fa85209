// The fit learner: on a plant whose one-step map is affine in u its local models are exact, so its
// answer is the optimum of the exact data loss on its probed states (no perturbation improves it); on the
// double pendulum its expected loss comes within a few percent of the oracle's, from transitions only;
// the same seed gives the same answer; bad settings are refused.
#include "minnorm/learn/local_model_fit.hpp"
#include "check.hpp"
#include "minnorm/control/min_norm_controller.hpp"
#include "minnorm/learn/oracle.hpp"
#include "minnorm/policy/rbf_policy.hpp"
#include "minnorm/policy/residual_policy.hpp"
#include "minnorm/systems/double_pendulum.hpp"
#include "minnorm/systems/double_pendulum_clf.hpp"
#include "minnorm/systems/simulated_plant.hpp"

using namespace minnorm;

// x+ = x + dt (A x + G(x) u): affine in u, G depends on x. Counts its queries.
struct AffinePlant {
  using State = Vector<4>;
  using Input = Vector<2>;
  mutable long queries = 0;
  double dt() const { return 0.05; }
  State transition(const State& x, const Input& u) const {
    ++queries;
    Matrix<4, 4> A;
    A << 0, 0, 1, 0, 0, 0, 0, 1, 3, -1, 0, 0, -1, 2, 0, 0;
    Matrix<4, 2> G = Matrix<4, 2>::Zero();
    G(2, 0) = 1 + 0.3 * std::sin(x(0)), G(3, 1) = 0.8 + 0.2 * std::cos(x(1)), G(2, 1) = 0.1 * x(2);
    return x + dt() * (A * x + G * u);
  }
};

int main() {
  const QuadraticClf<4> clf = double_pendulum_clf();
  const EllipsoidSampler<4> region(clf.P(), clf.level());
  const MinNormController u_m(DoublePendulum::half_model(), clf);
  const ResidualPolicy policy(u_m, RbfPolicy<4, 2>(RbfBasis<4>(region, 40, 1.5, 3)));
  const int P = policy.num_params();
  const double lambda = 10;
  {
    const AffinePlant plant;
    Rng rng(5);
    LocalModelFitConfig cfg;
    cfg.quad_states = 3000;
    LocalModelFit fit(make_penalty_problem(policy, plant, clf, region, lambda), cfg, rng);
    static_assert(LinearLearner<decltype(fit)>);
    for (int e = 0; e < 20; ++e) fit.epoch(rng);
    CHECK(fit.env_steps() == 1000);
    CHECK(fit.problem().plant.queries == 1000);  // the learner owns its copy of the plant
    CHECK(fit.probed_states() == 333);           // 3 rollouts per state, the last one incomplete
    const VectorX theta = fit.theta();
    CHECK_MSG(fit.last_solve().kkt_violation < 1e-5, "kkt violation " << fit.last_solve().kkt_violation);
    // The exact objective on the probed states: the fitted one must equal it and be minimal.
    const auto& xs = fit.probed();
    const auto objective = [&](const VectorX& th) {
      double hinge = 0;
      for (const auto& x : xs) {
        const Vector<2> u = policy.act(x, th);
        hinge += std::max(0.0, delta_tilde<4>(clf, x, plant.transition(x, u), plant.dt()));
      }
      return fit.quadratic().value(th) + lambda * hinge / static_cast<double>(xs.size());
    };
    const double best = objective(theta);
    CHECK_NEAR(fit.last_solve().loss, best, 1e-9 * best);
    CHECK_MSG(best < objective(VectorX::Zero(P)) * 0.9,
              "fit " << best << " vs model-only " << objective(VectorX::Zero(P)));
    int lower = 0;
    for (int t = 0; t < 30; ++t) {
      VectorX d(P);
      fill_normal(d, rng, 1.0);
      d *= (t % 2 ? 1e-2 : 1e-1) / d.norm();
      if (objective(VectorX(theta + d)) < best - 1e-9 * best) ++lower;
    }
    CHECK_MSG(lower == 0, lower << " of 30 perturbations lowered the loss below " << best);
  }
  {
    // The double pendulum (its one-step map is only nearly affine in u): against the oracle on a test batch.
    const SimulatedPlant<DoublePendulum> plant(DoublePendulum::truth(), 0.05, 10);
    const auto run = [&](std::uint64_t seed) {
      Rng rng(seed);
      LocalModelFit fit(make_penalty_problem(policy, plant, clf, region, lambda), LocalModelFitConfig{}, rng);
      for (int e = 0; e < 40; ++e) fit.epoch(rng);
      return VectorX(fit.theta());
    };
    const VectorX theta = run(7);
    CHECK(theta == run(7));  // same seed, same numbers
    CHECK(theta != run(8));
    Rng erng(11);
    const auto oracle_states = region.sample(erng, 2000), test = region.sample(erng, 5000);
    const PenaltySolution orc =
        oracle_minimize(policy, plant, clf, oracle_states, lambda, {}, LocalModelFitConfig{}.theta_ridge);
    const double fit_loss = data_loss(policy, theta, plant, clf, test, lambda);
    const double oracle_loss = data_loss(policy, orc.theta, plant, clf, test, lambda);
    const double model_loss = data_loss(policy, VectorX::Zero(P), plant, clf, test, lambda);
    std::printf("test loss: fit %.4f (666 probed states), oracle %.4f (2000 states), model only %.4f\n", fit_loss,
                oracle_loss, model_loss);
    CHECK_MSG(fit_loss < oracle_loss * 1.05, "fit " << fit_loss << " vs oracle " << oracle_loss);
    CHECK(fit_loss < model_loss * 0.8);
  }
  {
    const SimulatedPlant<DoublePendulum> plant(DoublePendulum::truth(), 0.05, 10);
    Rng rng(1);
    const auto problem = make_penalty_problem(policy, plant, clf, region, lambda);
    LocalModelFitConfig bad;
    bad.probe = 0;
    CHECK_THROWS(LocalModelFit(problem, bad, rng));
    bad = {};
    bad.rollouts = 0;
    CHECK_THROWS(LocalModelFit(problem, bad, rng));
    bad = {};
    bad.theta_ridge = -1;
    CHECK_THROWS(LocalModelFit(problem, bad, rng));
  }
  return minnorm_test::report();
}
