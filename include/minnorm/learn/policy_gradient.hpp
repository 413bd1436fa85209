// One-step policy gradient for a policy linear in theta (the paper's learner, with variance cuts):
// rollouts from x ~ U(W^c) apply u(x, theta) +- w (antithetic pair, w ~ N(0, s^2 I)); the pair's
// difference is the action-conditioned baseline, so the penalty's gradient at u is estimated by
// g_u = (h(u + w) - h(u - w)) w / (2 s^2), h = lambda max(0, Delta~). With orthogonal probing (default)
// each state gets nu antithetic pairs along a random orthonormal frame scaled by s, so in the region
// where h is locally affine g_u = grad h exactly, and only the choice of states adds noise. The ||u||^2 part is known,
// so its
// gradient is exact (quadratic_part.hpp) and its Hessian 2 A, A = E[Phi' Phi], preconditions the step
// (a natural gradient in the function space of u): theta <- theta - eta_t (A + r)^-1 (grad Q + g) / 2,
// eta_t = 1 / (1 + t / t0)^kappa (robust stochastic approximation), answer = average of the iterates
// over the last half. With eta_t = 1 / t this is dual averaging with Q as the regularizer.
#pragma once

#include <vector>

#include "minnorm/learn/learner.hpp"
#include "minnorm/learn/quadratic_part.hpp"
#include "minnorm/loss/penalty_loss.hpp"

namespace minnorm {

struct PolicyGradientConfig {
  int rollouts = 50;          // per epoch, in antithetic pairs (must be even)
  double noise = 0.3;         // s, std of the probing noise w (orthogonal: its length)
  bool orthogonal = true;     // nu antithetic pairs per state along a random orthonormal frame
  double step = 0.03;         // eta at t = 0 (larger steps amplify the penalty-gradient noise)
  double step_t0 = 20;        // epochs before the step starts to decay
  double step_power = 0.75;   // kappa in (0.5, 1]
  double average_from = 0.5;  // average the iterates after this share of the epochs
  int quad_states = 20000;    // states (no plant queries) for the known ||u||^2 part
  double ridge = 0.3;         // ridge on E[Phi' Phi], relative to its mean diagonal (preconditioner only)
  int threads = 1;            // for E[Phi' Phi] (results do not depend on it)
};

template <class ProblemT>
requires LinearInParameters<typename ProblemT::Policy, typename ProblemT::State>
class PolicyGradient {
 public:
  using Problem = ProblemT;
  using Config = PolicyGradientConfig;
  using State = typename Problem::State;
  using Input = typename Problem::Input;
  static constexpr int N = Problem::N;
  static constexpr std::string_view name = "pg";

  PolicyGradient(ProblemT problem, Config cfg, Rng& rng)
      : p_(std::make_shared<const Problem>(std::move(problem))), cfg_(cfg) {
    MINNORM_REQUIRE(cfg.rollouts >= 2 && cfg.rollouts % 2 == 0, "PolicyGradient: rollouts is ", cfg.rollouts,
                    ", expected an even number >= 2");
    MINNORM_REQUIRE(cfg.noise > 0, "PolicyGradient: noise is ", cfg.noise, ", expected > 0");
    MINNORM_REQUIRE(p_->lambda > 0, "PolicyGradient: lambda is ", p_->lambda, ", expected > 0");
    MINNORM_REQUIRE(cfg.step > 0 && cfg.step <= 1, "PolicyGradient: step is ", cfg.step, ", expected in (0, 1]");
    MINNORM_REQUIRE(cfg.step_power > 0.5 && cfg.step_power <= 1, "PolicyGradient: step_power is ", cfg.step_power);
    q_ = quadratic_part(p_->policy, p_->region.sample(rng, cfg.quad_states), cfg.ridge, true, cfg.threads);
    theta_ = p_->policy.theta();
  }

  // Estimate of grad_theta E_x E_w [ ||u + w||^2 + lambda max(0, Delta~(x, u + w)) ] at the current
  // theta from cfg.rollouts fresh one-step rollouts (counted in env_steps).
  VectorX gradient_estimate(Rng& rng) {
    const int pairs = cfg_.rollouts / 2, P = p_->policy.num_params();
    VectorX g_pen = VectorX::Zero(P);
    double loss_sum = 0;
    const double s2 = cfg_.noise * cfg_.noise;
    constexpr int NU = Input::RowsAtCompileTime;
    const int per_state = cfg_.orthogonal ? NU : 1;
    int states = 0;
    for (int p = 0; p < pairs; p += per_state) {
      // The last state of an epoch may get fewer than nu directions: a random subset of an
      // orthonormal frame, scaled by nu / k, is still unbiased.
      const int k_dirs = std::min(per_state, pairs - p);
      const State x = p_->region.sample(rng);
      const Input u = p_->policy.act(x, theta_);
      Matrix<NU, NU> frame;
      if (cfg_.orthogonal) {
        // A random orthonormal frame: QR of a Gaussian matrix, signs fixed so it is Haar distributed.
        Matrix<NU, NU> G;
        fill_normal(G, rng);
        Eigen::HouseholderQR<Matrix<NU, NU>> qr(G);
        frame = qr.householderQ();
        for (int j = 0; j < NU; ++j)
          if (qr.matrixQR()(j, j) < 0) frame.col(j) = -frame.col(j);
        frame *= cfg_.noise;
      } else {
        frame.col(0) = normal_vector<NU>(rng, NU, cfg_.noise);
      }
      Input g_u = Input::Zero();
      for (int k = 0; k < k_dirs; ++k) {
        const Input w = frame.col(k);
        const double hp = penalty(x, Input(u + w)), hm = penalty(x, Input(u - w));
        g_u += ((hp - hm) / (2 * s2)) * w;
        loss_sum += (u + w).squaredNorm() + hp + (u - w).squaredNorm() + hm;
      }
      g_pen.noalias() += (static_cast<double>(per_state) / k_dirs) * (p_->policy.features(x).transpose() * g_u);
      ++states;
    }
    loss_estimate_ = loss_sum / cfg_.rollouts;
    env_steps_ += cfg_.rollouts;
    return q_.gradient(theta_) + g_pen / states;
  }

  // One epoch: cfg.rollouts one-step rollouts, one preconditioned step.
  void epoch(Rng& rng) {
    const VectorX g = gradient_estimate(rng);
    const double eta = std::min(1.0, cfg_.step / std::pow(1.0 + epochs_ / cfg_.step_t0, cfg_.step_power));
    theta_ -= eta * q_.llt().solve(0.5 * g);
    MINNORM_CHECK_FINITE(theta_, "PolicyGradient: theta after epoch ", epochs_);
    ++epochs_;
    history_.push_back(theta_);
  }

  // Bytes of the iterates kept after `epochs` epochs with P parameters (the average's window moves with the
  // epoch count, so all are kept), for refusing a run up front.
  static double estimated_bytes(double P, double epochs) { return 8.0 * P * epochs; }

  // The answer: Polyak-Ruppert average of the iterates after average_from of the epochs.
  VectorX theta() const {
    if (history_.empty()) return theta_;
    const size_t start = static_cast<size_t>(cfg_.average_from * static_cast<double>(history_.size()));
    VectorX avg = VectorX::Zero(theta_.size());
    for (size_t i = start; i < history_.size(); ++i) avg += history_[i];
    return avg / static_cast<double>(history_.size() - start);
  }
  PolicyController<Problem> controller() const { return {p_, theta()}; }
  const VectorX& last_iterate() const { return theta_; }
  void set_theta(const VectorX& theta) {
    MINNORM_REQUIRE(theta.size() == theta_.size(), "PolicyGradient: theta has ", theta.size(), " entries, expected ",
                    theta_.size());
    theta_ = theta;
  }
  long env_steps() const { return env_steps_; }
  int epochs() const { return epochs_; }
  double loss_estimate() const { return loss_estimate_; }

 private:
  double penalty(const State& x, const Input& u) const {
    return p_->lambda * std::max(0.0, delta_tilde<N>(p_->clf, x, p_->plant.transition(x, u), p_->plant.dt()));
  }

  std::shared_ptr<const Problem> p_;
  Config cfg_;
  QuadraticPart q_;
  VectorX theta_;
  std::vector<VectorX> history_;
  int epochs_ = 0;
  long env_steps_ = 0;
  double loss_estimate_ = 0;
};

}  // namespace minnorm
