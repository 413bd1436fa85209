// Adam (Kingma and Ba 2015) on one flat parameter vector, with PyTorch's bias correction:
// m = b1 m + (1 - b1) g, v = b2 v + (1 - b2) g^2, theta -= lr / (1 - b1^t) m / (sqrt(v / (1 - b2^t)) + eps).
// Moments and the step count are public state so checkpoints can save them.
#pragma once

#include <Eigen/Core>
#include <cmath>

#include "minnorm/core/require.hpp"

namespace minnorm::nn {

struct AdamConfig {
  double lr = 3e-4;
  double beta1 = 0.9, beta2 = 0.999, eps = 1e-8;
};

template <class Scalar>
class Adam {
 public:
  using VecS = Eigen::Matrix<Scalar, Eigen::Dynamic, 1>;

  Adam() = default;
  Adam(Eigen::Index n, AdamConfig config = {}) : config_(config), m_(VecS::Zero(n)), v_(VecS::Zero(n)) {
    MINNORM_REQUIRE(config.lr > 0 && config.beta1 >= 0 && config.beta1 < 1 && config.beta2 >= 0 && config.beta2 < 1 &&
                        config.eps > 0,
                    "Adam: bad config lr ", config.lr, " beta1 ", config.beta1, " beta2 ", config.beta2, " eps ",
                    config.eps);
  }

  template <class DP, class DG>
  void step(Eigen::MatrixBase<DP>& theta, const Eigen::MatrixBase<DG>& g) {
    MINNORM_REQUIRE(theta.size() == m_.size() && g.size() == m_.size(), "Adam::step: sizes ", theta.size(), " and ",
                    g.size(), ", expected ", m_.size());
    ++t_;
    const double bc1 = 1.0 - std::pow(config_.beta1, static_cast<double>(t_));
    const double bc2 = 1.0 - std::pow(config_.beta2, static_cast<double>(t_));
    const auto b1 = static_cast<Scalar>(config_.beta1), b2 = static_cast<Scalar>(config_.beta2);
    const auto step_size = static_cast<Scalar>(config_.lr / bc1);
    const auto inv_sqrt_bc2 = static_cast<Scalar>(1.0 / std::sqrt(bc2));
    const auto eps = static_cast<Scalar>(config_.eps);
    m_.array() = b1 * m_.array() + (Scalar(1) - b1) * g.derived().array();
    v_.array() = b2 * v_.array() + (Scalar(1) - b2) * g.derived().array().square();
    theta.derived().array() -= step_size * m_.array() / (v_.array().sqrt() * inv_sqrt_bc2 + eps);
  }

  const AdamConfig& config() const { return config_; }
  VecS& m() { return m_; }
  VecS& v() { return v_; }
  const VecS& m() const { return m_; }
  const VecS& v() const { return v_; }
  long long& t() { return t_; }
  long long t() const { return t_; }

 private:
  AdamConfig config_;
  VecS m_, v_;
  long long t_ = 0;
};

}  // namespace minnorm::nn
