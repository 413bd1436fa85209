// A user's program (the README's example, with fewer epochs): include the umbrella header, learn a
// residual for the double pendulum, and exit 0 when the loss fell below the model-only controller's.
#include <minnorm/minnorm.hpp>

#include <cstdio>

using namespace minnorm;

int main() {
  const QuadraticClf<4> clf = double_pendulum_clf();
  const EllipsoidSampler<4> region(clf.P(), clf.level());
  const MinNormController u_m(DoublePendulum::half_model(), clf);
  const ResidualPolicy policy(u_m, RbfPolicy<4, 2>(RbfBasis<4>(region, 100, 1.5, /*seed*/ 1)));
  const SimulatedPlant<DoublePendulum> plant(DoublePendulum::truth(), 0.05, 10);
  Rng rng(1);
  PolicyGradientConfig cfg;
  cfg.quad_states = 4000;
  PolicyGradient pg(policy, plant, clf, region, cfg, rng);
  for (int epoch = 0; epoch < 40; ++epoch) pg.epoch(rng);
  const Vector<4> x(0.3, -0.2, 0.0, 0.1);
  const Vector<2> u = policy.act(x, pg.theta());
  Rng erng(2);
  const auto states = region.sample(erng, 300);
  const double before = data_loss(policy, VectorX::Zero(policy.num_params()), plant, clf, states, cfg.lambda);
  const double after = data_loss(policy, pg.theta(), plant, clf, states, cfg.lambda);
  std::printf("u = %g %g after %ld transitions; loss %.3f -> %.3f\n", u(0), u(1), pg.env_steps(), before, after);
  return after < before ? 0 : 1;
}
