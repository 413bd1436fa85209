// A user's program (the README's C++ example, with a smaller budget): include the umbrella header, learn a residual
// for the double pendulum with the default learner, and exit 0 when the loss fell below the model-only controller's.
#include <minnorm/minnorm.hpp>

#include <cstdio>

using namespace minnorm;

int main() {
  const QuadraticClf<4> clf = double_pendulum_clf();               // V = x'Px, sigma = x'x, c = 2
  const EllipsoidSampler<4> region(clf.P(), clf.level());          // uniform in W^c
  const MinNormController u_m(DoublePendulum::half_model(), clf);  // the model's min-norm controller
  using Structure = MinNormStructure<decltype(u_m)>;               // RBFs times u_m and b_m'/|b_m|^2
  const ResidualPolicy policy(u_m,
                              RbfPolicy<4, 2, Structure>(RbfBasis<4>(region, 16, 1.5, /*seed*/ 1), Structure{u_m}));
  const SimulatedPlant<DoublePendulum> plant(DoublePendulum::truth(), 0.001, 2);  // seen only by transitions
  const double lambda = 1e4;
  Rng rng(1);
  LocalModelFitConfig cfg;
  cfg.quad_states = 4000;
  LocalModelFit fit(make_penalty_problem(policy, plant, clf, region, lambda), cfg, rng);
  for (int epoch = 0; epoch < 120; ++epoch) fit.epoch(rng);  // 50 one-step rollouts each
  const auto controller = fit.controller();                  // u(x) = u_m(x) + delta_u(x, theta)
  const Vector<4> x(0.3, -0.2, 0.0, 0.1);
  const Vector<2> u = controller(x);
  Rng erng(2);
  const auto states = region.sample(erng, 500);
  const double before = data_loss(policy, VectorX::Zero(policy.num_params()), plant, clf, states, lambda);
  const double after = data_loss(policy, fit.theta(), plant, clf, states, lambda);
  std::printf("u = %g %g after %ld transitions; loss %.3f -> %.3f\n", u(0), u(1), fit.env_steps(), before, after);
  return after < before ? 0 : 1;
}
