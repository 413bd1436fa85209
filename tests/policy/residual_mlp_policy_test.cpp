// Residual MLP policy and its bound: starts near u_m (|residual| tiny against its scale), stays within the
// scale bound and the actuator box, composes normalized actions as clip(u_m + S . clip(a)), and reads its
// actor only (two workspaces give the same answer as one).
#include "minnorm/policy/residual_mlp_policy.hpp"
#include "check.hpp"

using Eigen::VectorXd;
using namespace minnorm;

int main() {
  SquashedGaussianPolicy<float> actor(residual_actor_config(14, 4));
  minnorm::Rng rng(1);
  actor.init(rng);
  const ResidualBound bound(4, 40.0);
  const ResidualMlpPolicy<float> p(actor, bound);
  ResidualMlpPolicy<float>::Workspace ws, ws2;
  double worst = 0;
  for (int k = 0; k < 100; ++k) {
    VectorXd obs(14);
    minnorm::fill_normal(obs, rng, 2.0);
    worst = std::max(worst, p.residual(obs, ws).cwiseAbs().maxCoeff());
  }
  CHECK_MSG(worst < 0.01 * 40.0, "initial residual " << worst);
  const VectorXd um = VectorXd::LinSpaced(4, -3, 3);
  VectorXd obs = VectorXd::Ones(14);
  CHECK((p.act(obs, um, ws) - um).cwiseAbs().maxCoeff() < 0.4);
  CHECK((p.act(obs, um, ws) - p.act(obs, um, ws2)).norm() == 0.0);
  const VectorXd a = VectorXd::Constant(4, 0.5);
  CHECK_NEAR((p.compose(um, a) - um - 20.0 * VectorXd::Ones(4)).norm(), 0.0, 1e-12);
  // Actions outside [-1, 1] are clipped before scaling; the sum is clipped to the box.
  CHECK_NEAR((p.compose(um, VectorXd::Constant(4, 3.0)) - um - 40.0 * VectorXd::Ones(4)).norm(), 0.0, 1e-12);
  const ResidualBound boxed(VectorXd::Constant(4, 40.0), 38.0);
  const Eigen::Vector4d ub = boxed.compose(Eigen::Vector4d(0, 1, -1, 10), Eigen::Vector4d(1, -1, -1, 0.1));
  CHECK_NEAR((ub - Eigen::Vector4d(38, -38, -38, 14)).norm(), 0.0, 1e-12);
  // Sampled actions stay inside u_m +- scale even with large noise.
  SquashedGaussianSampleWorkspace<float> batch;
  for (int k = 0; k < 50; ++k) CHECK(((p.act_sample(obs, um, rng, batch) - um).array().abs() <= 40.0).all());
  // A full-size actor (output_scale 1) gives residuals of order the scale: the small init matters.
  SquashedGaussianConfig full = residual_actor_config(14, 4, {64, 64}, 1.0);
  SquashedGaussianPolicy<float> a2(full);
  minnorm::Rng r2(1);
  a2.init(r2);
  const ResidualMlpPolicy<float> p2(a2, bound);
  CHECK(p2.residual(VectorXd::Ones(14), ws).cwiseAbs().maxCoeff() > worst);
  CHECK_THROWS(ResidualMlpPolicy<float>(actor, ResidualBound(3, 1.0)));
  CHECK_THROWS(ResidualBound(VectorXd::Constant(4, 0.0)));
  CHECK_THROWS(ResidualBound(4, 1.0, 0.0));
  CHECK_THROWS(p.residual(VectorXd::Ones(13), ws));
  CHECK_THROWS(bound.compose(VectorXd::Ones(3), VectorXd::Ones(4)));
  return minnorm_test::report();
}
