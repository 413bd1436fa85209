// A residual policy on top of a model-based controller: u = u_m(x) + scale . a, a = tanh(mu(obs))
// (deterministic) or a sample of the squashed Gaussian (training), so a in [-1, 1]^m and the learned
// part is bounded by scale. The mean's output layer starts tiny, so training starts from u_m itself.
#pragma once

#include "minnorm/policy/squashed_gaussian.hpp"

namespace minnorm::policy {

// The actor configuration for a residual: output layer scaled by 1e-3 so |residual| << scale at start.
inline SquashedGaussianConfig residual_actor_config(int obs_dim, int act_dim, std::vector<int> hidden = {64, 64},
                                                    double output_scale = 1e-3) {
  SquashedGaussianConfig c;
  c.obs_dim = obs_dim, c.act_dim = act_dim, c.hidden = std::move(hidden);
  c.activation = nn::Activation::tanh, c.layer_norm = true, c.output_scale = output_scale;
  return c;
}

template <class Scalar>
class ResidualMlpPolicy {
 public:
  using VecS = Vec<Scalar>;

  // actor: the (trained or fresh) squashed Gaussian; scale: one bound per input (e.g. 40 N m).
  ResidualMlpPolicy(SquashedGaussianPolicy<Scalar> actor, Eigen::VectorXd scale)
      : actor_(std::move(actor)), scale_(std::move(scale)) {
    MINNORM_REQUIRE(scale_.size() == actor_.act_dim(), "ResidualMlpPolicy: scale has ", scale_.size(),
                    " entries, expected ", actor_.act_dim());
    MINNORM_REQUIRE((scale_.array() > 0).all(), "ResidualMlpPolicy: every scale must be > 0");
  }

  // The bounded residual delta_u = scale . tanh(mu(obs)).
  template <class DO>
  Eigen::VectorXd residual(const Eigen::MatrixBase<DO>& obs) {
    MINNORM_REQUIRE(obs.size() == actor_.obs_dim(), "ResidualMlpPolicy: observation has ", obs.size(),
                    " entries, expected ", actor_.obs_dim());
    obs_ = obs.template cast<Scalar>();
    actor_.mean_action(obs_, ws_, a_);
    return scale_.cwiseProduct(a_.col(0).template cast<double>());
  }

  // u = u_m + delta_u (deterministic: for evaluation and deployment).
  template <class DO, class DU>
  Eigen::VectorXd act(const Eigen::MatrixBase<DO>& obs, const Eigen::MatrixBase<DU>& u_m) {
    MINNORM_REQUIRE(u_m.size() == scale_.size(), "ResidualMlpPolicy: u_m has ", u_m.size(), " entries, expected ",
                    scale_.size());
    return u_m.template cast<double>() + residual(obs);
  }

  // u = u_m + scale . a with a sampled (exploration).
  template <class DO, class DU>
  Eigen::VectorXd act_sample(const Eigen::MatrixBase<DO>& obs, const Eigen::MatrixBase<DU>& u_m, Rng& rng) {
    obs_ = obs.template cast<Scalar>();
    actor_.sample(obs_, rng, batch_);
    return u_m.template cast<double>() + scale_.cwiseProduct(batch_.a.col(0).template cast<double>());
  }

  // From a normalized action a in [-1, 1]^m (what an Environment receives) to the torque.
  template <class DU, class DA>
  Eigen::VectorXd compose(const Eigen::MatrixBase<DU>& u_m, const Eigen::MatrixBase<DA>& a) const {
    return u_m.template cast<double>() + scale_.cwiseProduct(a.template cast<double>());
  }

  SquashedGaussianPolicy<Scalar>& actor() { return actor_; }
  const Eigen::VectorXd& scale() const { return scale_; }

 private:
  SquashedGaussianPolicy<Scalar> actor_;
  Eigen::VectorXd scale_;
  Mat<Scalar> obs_, a_;
  nn::MlpWorkspace<Scalar> ws_;
  SquashedGaussianBatch<Scalar> batch_;
};

}  // namespace minnorm::policy
