// Residual MLP policy: starts near u_m (|residual| tiny against its scale), stays within the
// scale bound, and composes normalized actions as u_m + scale . a.
#include "check.hpp"
#include "minnorm/policy/residual_mlp_policy.hpp"

using Eigen::VectorXd;
using namespace minnorm::policy;

int main() {
  SquashedGaussianPolicy<float> actor(residual_actor_config(14, 4));
  minnorm::Rng rng(1);
  actor.init(rng);
  VectorXd scale = VectorXd::Constant(4, 40.0);
  ResidualMlpPolicy<float> p(actor, scale);
  double worst = 0;
  for (int k = 0; k < 100; ++k) {
    VectorXd obs(14);
    minnorm::fill_normal(obs, rng, 2.0);
    worst = std::max(worst, p.residual(obs).cwiseAbs().maxCoeff());
  }
  CHECK_MSG(worst < 0.01 * 40.0, "initial residual " << worst);
  const VectorXd um = VectorXd::LinSpaced(4, -3, 3);
  VectorXd obs = VectorXd::Ones(14);
  CHECK((p.act(obs, um) - um).cwiseAbs().maxCoeff() < 0.4);
  const VectorXd a = VectorXd::Constant(4, 0.5);
  CHECK_NEAR((p.compose(um, a) - um - 20.0 * VectorXd::Ones(4)).norm(), 0.0, 1e-12);
  // Sampled actions stay inside u_m +- scale even with large noise.
  for (int k = 0; k < 50; ++k) CHECK(((p.act_sample(obs, um, rng) - um).array().abs() <= 40.0).all());
  // A full-size actor (output_scale 1) gives residuals of order the scale: the small init matters.
  SquashedGaussianConfig full = residual_actor_config(14, 4, {64, 64}, 1.0);
  SquashedGaussianPolicy<float> a2(full);
  minnorm::Rng r2(1);
  a2.init(r2);
  ResidualMlpPolicy<float> p2(a2, scale);
  CHECK(p2.residual(VectorXd::Ones(14)).cwiseAbs().maxCoeff() > worst);
  CHECK_THROWS(ResidualMlpPolicy<float>(actor, VectorXd::Ones(3)));
  CHECK_THROWS(p.residual(VectorXd::Ones(13)));
  return minnorm_test::report();
}
