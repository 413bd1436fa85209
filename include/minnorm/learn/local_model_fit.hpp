// Learner "fit": probes each sampled state x_i ~ U(W^c) with NU + 1 one-step rollouts (u0, then u0 + s f_k along a
// random orthonormal frame f), fits the affine model x+ = c_i + B_i u of that state's one-step map (exact when the
// map is affine in u, which a control-affine plant nearly is over a short period), and minimizes the resulting convex
// penalty loss exactly (penalty_solver.hpp); the ||u||^2 part is known, so it is taken exactly over many states.
// u0 = u_m(x_i). Probing around the current answer's input instead (re-solving as data doubles) was measured and
// did not lower the test loss (the one-step map is affine in u to high precision at short periods), so it is not
// done. A small ridge on theta is the regularization that did help: with hundreds of parameters and a large lambda
// the exact minimizer overfits its states (test loss 2x the training loss), and ridge 1e-5 cut the test loss 10%.
// Sees the plant only through transitions.
#pragma once

#include <memory>
#include <vector>

#include "minnorm/learn/learner.hpp"
#include "minnorm/learn/penalty_solver.hpp"
#include "minnorm/learn/quadratic_part.hpp"

namespace minnorm {

struct LocalModelFitConfig {
  int rollouts = 50;          // one-step rollouts per epoch (NU + 1 per probed state, carried across epochs)
  double probe = 0.5;         // s, length of the probing steps (N m); the fit is exact for affine maps
  int quad_states = 20000;    // states (no plant queries) for the known ||u||^2 part
  double theta_ridge = 1e-5;  // adds theta_ridge * mean diag E[Phi' Phi] * ||theta||^2 to the objective
  PenaltySolverConfig solver = single_linearization();  // solver.threads also sets the threads of the ||u||^2 part

  // The fitted models are affine in u, so the solver's first linearization is already exact.
  static PenaltySolverConfig single_linearization() {
    PenaltySolverConfig c;
    c.max_linearizations = 1;
    return c;
  }
};

template <class ProblemT>
requires LinearInParameters<typename ProblemT::Policy, typename ProblemT::State> &&
    QuadraticClfLike<typename ProblemT::ClfType, ProblemT::N>  // the exact solve writes Delta~ with P
class LocalModelFit {
 public:
  using Problem = ProblemT;
  using Config = LocalModelFitConfig;
  using State = typename Problem::State;
  using Input = typename Problem::Input;
  static constexpr int N = Problem::N, NU = Problem::NU;
  static constexpr std::string_view name = "fit";
  static constexpr bool solves_on_demand = true;  // controller() and theta() solve when data has changed

  LocalModelFit(ProblemT problem, Config cfg, Rng& rng)
      : p_(std::make_shared<const Problem>(std::move(problem))),
        cfg_(cfg),
        q_(quadratic_part(p_->policy, p_->region.sample(rng, cfg.quad_states), 0.0, false, cfg.solver.threads)) {
    MINNORM_REQUIRE(cfg.rollouts >= 1, "LocalModelFit: rollouts is ", cfg.rollouts, ", expected >= 1");
    MINNORM_REQUIRE(cfg.probe > 0, "LocalModelFit: probe is ", cfg.probe, ", expected > 0");
    MINNORM_REQUIRE(p_->lambda > 0, "LocalModelFit: lambda is ", p_->lambda, ", expected > 0");
    MINNORM_REQUIRE(cfg.theta_ridge >= 0, "LocalModelFit: theta_ridge is ", cfg.theta_ridge, ", expected >= 0");
    if (cfg.theta_ridge > 0) q_.A.diagonal().array() += cfg.theta_ridge * q_.A.diagonal().mean();
    theta_ = VectorX::Zero(p_->policy.num_params());
  }

  // Bytes of the largest allocations with P parameters after `epochs` epochs of `rollouts` (an upper bound, for
  // refusing a run up front): the P x P matrices of the ||u||^2 part and the solve, and per probed state its
  // model, the solver's features (twice NU x P) and its per-state vectors. Every probed state is kept: the
  // exact solve needs them all.
  static double estimated_bytes(double P, double epochs, double rollouts) {
    const double states = epochs * rollouts / (NU + 1) + 1;
    return 8.0 * ((gram_chunks + 8) * P * P + states * (2.0 * NU * P + 2 * N + N * NU + 48));
  }

  // One epoch: cfg.rollouts one-step rollouts (a probed state's NU + 1 rollouts may span two epochs).
  void epoch(Rng& rng) {
    for (int r = 0; r < cfg_.rollouts; ++r) {
      if (probe_k_ == 0) {
        x_ = p_->region.sample(rng);
        u0_ = p_->policy.offset(x_);
        Matrix<NU, NU> G;
        fill_normal(G, rng);
        frame_ = Eigen::HouseholderQR<Matrix<NU, NU>>(G).householderQ();
      }
      const Input u = probe_k_ == 0 ? u0_ : Input(u0_ + cfg_.probe * frame_.col(probe_k_ - 1));
      next_.col(probe_k_) = p_->plant.transition(x_, u);
      ++env_steps_;
      if (++probe_k_ == NU + 1) {
        probe_k_ = 0;
        Matrix<N, NU> B;
        for (int k = 0; k < NU; ++k) B.col(k) = (next_.col(k + 1) - next_.col(0)) / cfg_.probe;
        B = B * frame_.transpose();  // the frame is orthonormal: B f_k = (x_k+ - x_0+) / s
        MINNORM_CHECK_FINITE(B, "LocalModelFit: fitted input matrix of probed state ", states_.size());
        states_.push_back(x_);
        models_.push_back({State(next_.col(0) - B * u0_), B});
      }
    }
    ++epochs_;
  }

  // The minimizer of the fitted problem over the states probed so far (solved when data has changed, starting from
  // the last solution).
  const VectorX& theta() {
    if (solved_states_ != states_.size() && !states_.empty()) solve();
    return theta_;
  }
  PolicyController<Problem> controller() { return {p_, theta()}; }

  const PenaltySolution& last_solve() const { return last_; }
  const std::vector<State>& probed() const { return states_; }
  const QuadraticPart& quadratic() const { return q_; }
  const Problem& problem() const { return *p_; }
  long env_steps() const { return env_steps_; }
  int epochs() const { return epochs_; }
  int probed_states() const { return static_cast<int>(states_.size()); }
  int solves() const { return solves_; }

 private:
  void solve() {
    const auto next = [&](int i, const Input& u) { return State(models_[i].c + models_[i].B * u); };
    last_ =
        minimize_penalty_loss(p_->policy, q_, states_, next, p_->clf, p_->plant.dt(), p_->lambda, cfg_.solver, theta_);
    theta_ = last_.theta;
    solved_states_ = states_.size();
    ++solves_;
  }
  struct Model {
    State c;
    Matrix<N, NU> B;
  };
  std::shared_ptr<const Problem> p_;
  Config cfg_;
  QuadraticPart q_;
  VectorX theta_;
  PenaltySolution last_;
  size_t solved_states_ = 0;
  int solves_ = 0;
  std::vector<State> states_;
  std::vector<Model> models_;
  // The state being probed.
  int probe_k_ = 0;
  State x_;
  Input u0_;
  Matrix<NU, NU> frame_;
  Matrix<N, NU + 1> next_;
  int epochs_ = 0;
  long env_steps_ = 0;
};

}  // namespace minnorm
