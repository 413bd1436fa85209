// Learner "fit": probes each sampled state x_i ~ U(W^c) with NU + 1 one-step rollouts (u0 = u_m(x_i), then
// u0 + s f_k along a random orthonormal frame f), fits the affine model x+ = c_i + B_i u of that state's
// one-step map (exact when the map is affine in u, which a control-affine plant nearly is over one
// period), and minimizes the resulting convex penalty loss exactly with oracle.hpp's solver; the ||u||^2
// part is known, so it is taken exactly over many states. Sees the plant only through transitions.
#pragma once

#include <vector>

#include "minnorm/core/ellipsoid_sampling.hpp"
#include "minnorm/learn/oracle.hpp"
#include "minnorm/learn/quadratic_part.hpp"

namespace minnorm {

struct LocalModelFitConfig {
  int rollouts = 50;         // one-step rollouts per epoch (NU + 1 per probed state, carried across epochs)
  double probe = 0.5;        // s, length of the probing steps (N m); the fit is exact for affine maps
  double lambda = 10;        // penalty weight
  int quad_states = 20000;   // states (no plant queries) for the known ||u||^2 part
  OracleConfig solver{};     // solver.threads also sets the threads of the ||u||^2 part
};

template <class Policy, TransitionPlant Plant, class C>
class LocalModelFit {
 public:
  using State = typename Plant::State;
  using Input = typename Plant::Input;
  static constexpr int N = State::RowsAtCompileTime;
  static constexpr int NU = Input::RowsAtCompileTime;

  LocalModelFit(const Policy& policy, const Plant& plant, const C& clf, const EllipsoidSampler<N>& region,
                LocalModelFitConfig cfg, Rng& rng)
      : policy_(policy), plant_(plant), clf_(clf), region_(region), cfg_(cfg),
        q_(quadratic_part(policy, region.sample(rng, cfg.quad_states), 0.0, false, cfg.solver.threads)) {
    MINNORM_REQUIRE(cfg.rollouts >= 1, "LocalModelFit: rollouts is ", cfg.rollouts, ", expected >= 1");
    MINNORM_REQUIRE(cfg.probe > 0, "LocalModelFit: probe is ", cfg.probe, ", expected > 0");
    MINNORM_REQUIRE(cfg.lambda > 0, "LocalModelFit: lambda is ", cfg.lambda, ", expected > 0");
    theta_ = VectorX::Zero(policy.num_params());
  }

  // One epoch: cfg.rollouts one-step rollouts (a probed state's NU + 1 rollouts may span two epochs).
  void epoch(Rng& rng) {
    for (int r = 0; r < cfg_.rollouts; ++r) {
      if (probe_k_ == 0) {
        x_ = region_.sample(rng);
        u0_ = policy_.offset(x_);
        Matrix<NU, NU> G;
        fill_normal(G, rng);
        frame_ = Eigen::HouseholderQR<Matrix<NU, NU>>(G).householderQ();
      }
      const Input u = probe_k_ == 0 ? u0_ : Input(u0_ + cfg_.probe * frame_.col(probe_k_ - 1));
      next_.col(probe_k_) = plant_.transition(x_, u);
      ++env_steps_;
      if (++probe_k_ == NU + 1) {
        probe_k_ = 0;
        Matrix<N, NU> B;
        for (int k = 0; k < NU; ++k) B.col(k) = (next_.col(k + 1) - next_.col(0)) / cfg_.probe;
        B = B * frame_.transpose();  // the frame is orthonormal: B f_k = (x_k+ - x_0+) / s
        MINNORM_CHECK_FINITE(B, "LocalModelFit: fitted input matrix of probed state ", states_.size());
        states_.push_back(x_);
        models_.push_back({State(next_.col(0) - B * u0_), B});
        solved_ = false;
      }
    }
    ++epochs_;
  }

  // The minimizer of the fitted problem over the states probed so far (solved when data has changed,
  // warm-started from the last solution).
  const VectorX& theta() {
    if (!solved_ && !states_.empty()) {
      const auto next = [&](int i, const Input& u) { return State(models_[i].c + models_[i].B * u); };
      last_ = minimize_penalty_loss(policy_, q_, states_, next, clf_, plant_.dt(), cfg_.lambda, cfg_.solver, theta_);
      theta_ = last_.theta;
    }
    solved_ = true;
    return theta_;
  }
  // The fitted problem's loss at the last solution and its solver's report.
  const OracleResult& last_solve() const { return last_; }
  const std::vector<State>& probed() const { return states_; }
  const QuadraticPart& quadratic() const { return q_; }
  long env_steps() const { return env_steps_; }
  int epochs() const { return epochs_; }
  int probed_states() const { return static_cast<int>(states_.size()); }

 private:
  struct Model {
    State c;
    Matrix<N, NU> B;
  };
  const Policy& policy_;
  const Plant& plant_;
  const C& clf_;
  const EllipsoidSampler<N>& region_;
  LocalModelFitConfig cfg_;
  QuadraticPart q_;
  VectorX theta_;
  OracleResult last_;
  bool solved_ = true;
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
