// Augmented random search (Mania et al. 2018, ARS V1-t) on one-step rollouts: for each of N random
// directions delta_i, evaluate theta +- nu delta_i on the same fresh states, keep the b best
// directions, and step theta += alpha / (b sigma_R) sum (r+ - r-) delta, with r = -H(x, u) the
// negative pointwise penalty loss and sigma_R the std of the kept rewards. Uses rewards only.
#pragma once

#include <algorithm>
#include <numeric>
#include <vector>

#include "minnorm/core/parallel.hpp"
#include "minnorm/learn/learner.hpp"
#include "minnorm/loss/penalty_loss.hpp"

namespace minnorm {

struct ArsConfig {
  int rollouts = 50;  // per epoch: 2 * directions * states_per_direction
  int states_per_direction = 1;
  double top_fraction = 0.5;  // b = top_fraction * directions
  double nu = 0.02;           // exploration std in parameter space
  double step = 0.02;         // alpha
  int threads = 1;            // rollouts of an epoch in parallel (results do not depend on it)
};

template <class ProblemT>
requires LinearInParameters<typename ProblemT::Policy, typename ProblemT::State>
class Ars {
 public:
  using Problem = ProblemT;
  using Config = ArsConfig;
  using State = typename Problem::State;
  using Input = typename Problem::Input;
  static constexpr int N = Problem::N;
  static constexpr std::string_view name = "ars";

  // rng is not needed to start (the directions are drawn per epoch); taken for the common learner shape.
  Ars(ProblemT problem, Config cfg, Rng& /*rng*/)
      : p_(std::make_shared<const Problem>(std::move(problem))), cfg_(cfg), theta_(p_->policy.theta()) {
    MINNORM_REQUIRE(cfg.states_per_direction >= 1, "Ars: states_per_direction is ", cfg.states_per_direction);
    MINNORM_REQUIRE(cfg.rollouts >= 2 * cfg.states_per_direction && cfg.rollouts % (2 * cfg.states_per_direction) == 0,
                    "Ars: rollouts (", cfg.rollouts, ") must be a multiple of 2 * states_per_direction (",
                    2 * cfg.states_per_direction, ")");
    MINNORM_REQUIRE(cfg.top_fraction > 0 && cfg.top_fraction <= 1, "Ars: top_fraction is ", cfg.top_fraction);
    MINNORM_REQUIRE(cfg.nu > 0 && cfg.step > 0 && p_->lambda > 0, "Ars: nu, step and lambda must be > 0");
  }

  void epoch(Rng& rng) {
    const int dirs = cfg_.rollouts / (2 * cfg_.states_per_direction), P = p_->policy.num_params();
    std::vector<VectorX> delta(dirs);
    std::vector<double> rp(dirs), rm(dirs);
    double loss_sum = 0;
    // Random draws first, in a fixed order; then the rollouts, one direction per block.
    const int S = cfg_.states_per_direction;
    std::vector<State> xs(static_cast<size_t>(dirs * S));
    for (int i = 0; i < dirs; ++i) {
      delta[i].resize(P);
      fill_normal(delta[i], rng);
      for (int s = 0; s < S; ++s) xs[i * S + s] = p_->region.sample(rng);
    }
    std::vector<double> lsum(dirs, 0.0);
    parallel_for_blocks(dirs, cfg_.threads, [&](int i) {
      const VectorX tp = theta_ + cfg_.nu * delta[i], tm = theta_ - cfg_.nu * delta[i];
      rp[i] = rm[i] = 0;
      for (int s = 0; s < S; ++s) {
        const double lp = loss(xs[i * S + s], tp), lm = loss(xs[i * S + s], tm);
        rp[i] -= lp, rm[i] -= lm, lsum[i] += lp + lm;
      }
    });
    for (int i = 0; i < dirs; ++i) loss_sum += lsum[i];
    std::vector<int> order(dirs);
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(), [&](int a, int b) {
      return std::max(rp[a], rm[a]) > std::max(rp[b], rm[b]) ||
             (std::max(rp[a], rm[a]) == std::max(rp[b], rm[b]) && a < b);
    });
    const int b = std::max(1, static_cast<int>(cfg_.top_fraction * dirs));
    double mean = 0, var = 0;
    for (int k = 0; k < b; ++k) mean += rp[order[k]] + rm[order[k]];
    mean /= 2 * b;
    for (int k = 0; k < b; ++k) var += std::pow(rp[order[k]] - mean, 2) + std::pow(rm[order[k]] - mean, 2);
    const double sigma_r = std::sqrt(var / (2 * b));
    VectorX step = VectorX::Zero(P);
    for (int k = 0; k < b; ++k) step += (rp[order[k]] - rm[order[k]]) * delta[order[k]];
    if (sigma_r > 0) theta_ += cfg_.step / (b * sigma_r) * step;
    MINNORM_CHECK_FINITE(theta_, "Ars: theta after epoch ", epochs_);
    loss_estimate_ = loss_sum / cfg_.rollouts;
    env_steps_ += cfg_.rollouts;
    ++epochs_;
  }

  VectorX theta() const { return theta_; }
  PolicyController<Problem> controller() const { return {p_, theta_}; }
  long env_steps() const { return env_steps_; }
  int epochs() const { return epochs_; }
  double loss_estimate() const { return loss_estimate_; }

 private:
  double loss(const State& x, const VectorX& theta) const {
    const Input u = p_->policy.act(x, theta);
    return penalty_loss(u, delta_tilde<N>(p_->clf, x, p_->plant.transition(x, u), p_->plant.dt()), p_->lambda);
  }

  std::shared_ptr<const Problem> p_;
  Config cfg_;
  VectorX theta_;
  int epochs_ = 0;
  long env_steps_ = 0;
  double loss_estimate_ = 0;
};

}  // namespace minnorm
