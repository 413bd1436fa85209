// The policy-gradient estimator is unbiased on a toy problem with a closed-form smoothed loss, and a
// short seeded run on the double pendulum lowers the data loss and the CLF violations.
#include "minnorm/learn/policy_gradient.hpp"
#include "check.hpp"
#include "learn/toy_problem.hpp"
#include "minnorm/control/min_norm_controller.hpp"
#include "minnorm/eval/controller_metrics.hpp"
#include "minnorm/learn/oracle.hpp"
#include "minnorm/policy/rbf_policy.hpp"
#include "minnorm/policy/residual_policy.hpp"
#include "minnorm/systems/double_pendulum.hpp"
#include "minnorm/systems/double_pendulum_clf.hpp"
#include "minnorm/systems/simulated_plant.hpp"

using namespace minnorm;

int main() {
  {
    const toy::Plant plant;
    const toy::LinearV V;
    const toy::Policy policy;
    const EllipsoidSampler<1> region(Matrix<1, 1>::Ones(), 1.0);
    // Gaussian probing estimates the Gaussian-smoothed gradient; orthogonal probing (in 1-D: w = +-s)
    // the two-point-smoothed one. Both against closed forms.
    for (const bool orthogonal : {false, true}) {
      PolicyGradientConfig cfg;
      cfg.noise = 0.2, cfg.rollouts = 50, cfg.quad_states = 200000, cfg.orthogonal = orthogonal;
      const double lambda = 3;
      Rng rng(11);
      PolicyGradient pg(make_penalty_problem(policy, plant, V, region, lambda), cfg, rng);
      const VectorX theta = (VectorX(2) << -0.8, 0.1).finished();
      pg.set_theta(theta);
      const int reps = 4000;
      VectorX mean = VectorX::Zero(2), sq = VectorX::Zero(2);
      for (int r = 0; r < reps; ++r) {
        const VectorX g = pg.gradient_estimate(rng);
        mean += g, sq += g.cwiseProduct(g);
      }
      mean /= reps;
      const VectorX se = ((sq / reps - mean.cwiseProduct(mean)) / reps).cwiseSqrt();
      const VectorX exact = orthogonal ? toy::two_point_gradient(theta, lambda, cfg.noise)
                                       : toy::smoothed_gradient(theta, lambda, cfg.noise);
      for (int i = 0; i < 2; ++i)
        CHECK_MSG(std::abs(mean(i) - exact(i)) < 4 * se(i) + 2e-3 * std::abs(exact(i)),
                  (orthogonal ? "orthogonal" : "gaussian")
                      << " component " << i << ": estimate " << mean(i) << " +- " << se(i) << ", exact " << exact(i));
      CHECK(pg.env_steps() == static_cast<long>(reps) * cfg.rollouts);
    }
  }
  {
    // Short seeded pendulum run: the loss and violations fall from the model-only controller's.
    const QuadraticClf<4> clf = double_pendulum_clf();
    const EllipsoidSampler<4> region(clf.P(), clf.level());
    const MinNormController u_m(DoublePendulum::half_model(), clf), u_star(DoublePendulum::truth(), clf);
    const ResidualPolicy policy(u_m, RbfPolicy<4, 2>(RbfBasis<4>(region, 100, 1.5, 3)));
    const SimulatedPlant<DoublePendulum> plant(DoublePendulum::truth(), 0.05, 10);
    Rng rng(5), erng(6);
    const auto states = region.sample(erng, 500);
    PolicyGradientConfig cfg;
    cfg.quad_states = 4000;
    const double lambda = 10;
    const auto problem = make_penalty_problem(policy, plant, clf, region, lambda);
    PolicyGradient pg(problem, cfg, rng);
    static_assert(LinearLearner<decltype(pg)>);
    const VectorX zero = VectorX::Zero(policy.num_params());
    const double loss0 = data_loss(policy, zero, plant, clf, states, lambda);
    for (int e = 0; e < 60; ++e) pg.epoch(rng);
    const double loss1 = data_loss(policy, pg.theta(), plant, clf, states, lambda);
    const auto delta = [&](const Vector<4>& x, const Vector<2>& u) { return u_star.delta(x, u); };
    const double v0 = violation_fraction([&](const Vector<4>& x) { return policy.act(x, zero); }, delta, states);
    const double v1 = violation_fraction([&](const Vector<4>& x) { return policy.act(x, pg.theta()); }, delta, states);
    CHECK_MSG(loss1 < 0.8 * loss0, "loss " << loss0 << " -> " << loss1);
    CHECK_MSG(v1 < 0.8 * v0, "violations " << v0 << " -> " << v1);
    // Determinism: the same seed gives the same numbers.
    Rng rng2(5);
    PolicyGradient pg2(problem, cfg, rng2);
    for (int e = 0; e < 60; ++e) pg2.epoch(rng2);
    CHECK((pg2.theta() - pg.theta()).norm() == 0.0);
    // Its controller is the policy at the answer's theta.
    const auto ctrl = pg.controller();
    CHECK(ctrl(states[0]) == policy.act(states[0], pg.theta()));
  }
  return minnorm_test::report();
}
