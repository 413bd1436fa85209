// A residual policy on top of a model-based controller: u = clip(u_m(x) + S . a), a = tanh(mu(obs))
// (deterministic) or a sample of the squashed Gaussian (training), composed by residual_bound.hpp, so the
// learned part is bounded by S. The mean's output layer starts tiny, so training starts from u_m itself.
#pragma once

#include "minnorm/policy/residual_bound.hpp"
#include "minnorm/policy/squashed_gaussian.hpp"

namespace minnorm {

// The actor configuration for a residual: output layer scaled by 1e-3 so |residual| << scale at start.
inline SquashedGaussianConfig residual_actor_config(int obs_dim, int act_dim, std::vector<int> hidden = {64, 64},
                                                    double output_scale = 1e-3) {
  SquashedGaussianConfig c;
  c.obs_dim = obs_dim, c.act_dim = act_dim, c.hidden = std::move(hidden);
  c.activation = nn::Activation::tanh, c.layer_norm = true, c.output_scale = output_scale;
  return c;
}

// Only reads its actor: each caller brings a Workspace (or a batch for sampling), so one policy serves several
// threads at once.
template <class Scalar>
class ResidualMlpPolicy {
 public:
  using Workspace = SquashedGaussianEvalWorkspace<Scalar>;

  // actor: the (trained or fresh) squashed Gaussian; bound: S per input (e.g. 40 N m) and the actuator box.
  ResidualMlpPolicy(SquashedGaussianPolicy<Scalar> actor, ResidualBound bound)
      : actor_(std::move(actor)), bound_(std::move(bound)) {
    MINNORM_REQUIRE(bound_.size() == actor_.act_dim(), "ResidualMlpPolicy: the bound has ", bound_.size(),
                    " entries, the actor ", actor_.act_dim(), " actions");
  }

  // The normalized action tanh(mu(obs)) in [-1, 1]^m, in ws (valid until ws is used again).
  template <class DO>
  auto mean_action(const Eigen::MatrixBase<DO>& obs, Workspace& ws) const {
    return actor_.mean_action(obs, ws).col(0);
  }
  // The residual part S . tanh(mu(obs)) alone (before the actuator box).
  template <class DO>
  Eigen::VectorXd residual(const Eigen::MatrixBase<DO>& obs, Workspace& ws) const {
    return bound_.scale.cwiseProduct(mean_action(obs, ws).template cast<double>());
  }
  // u = clip(u_m + S . tanh(mu(obs))): deterministic, for evaluation and deployment.
  template <class DO, class DU>
  Eigen::Matrix<double, DU::RowsAtCompileTime, 1> act(const Eigen::MatrixBase<DO>& obs,
                                                      const Eigen::MatrixBase<DU>& u_m, Workspace& ws) const {
    return bound_.compose(u_m, mean_action(obs, ws));
  }
  // u = clip(u_m + S . a) with a sampled (exploration), in the caller's batch.
  template <class DO, class DU>
  Eigen::Matrix<double, DU::RowsAtCompileTime, 1> act_sample(const Eigen::MatrixBase<DO>& obs,
                                                             const Eigen::MatrixBase<DU>& u_m, Rng& rng,
                                                             SquashedGaussianSampleWorkspace<Scalar>& batch) const {
    MINNORM_REQUIRE(obs.size() == actor_.obs_dim(), "ResidualMlpPolicy: observation has ", obs.size(),
                    " entries, expected ", actor_.obs_dim());
    actor_.sample(obs.template cast<Scalar>().eval(), rng, batch);
    return bound_.compose(u_m, batch.a.col(0));
  }
  // From a normalized action a (what an Environment receives) to the input.
  template <class DU, class DA>
  Eigen::Matrix<double, DU::RowsAtCompileTime, 1> compose(const Eigen::MatrixBase<DU>& u_m,
                                                          const Eigen::MatrixBase<DA>& a) const {
    return bound_.compose(u_m, a);
  }

  const SquashedGaussianPolicy<Scalar>& actor() const { return actor_; }
  const ResidualBound& bound() const { return bound_; }

 private:
  SquashedGaussianPolicy<Scalar> actor_;
  ResidualBound bound_;
};

}  // namespace minnorm
