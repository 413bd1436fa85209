// Learner "terms": learns the true plant's CLF terms a(x) = grad V f + sigma and b(x) = grad V g as residuals over
// the model's (a_m, b_m), and controls with the exact min-norm law of the learned (a, b) (the approach of Taylor et
// al. 2019, "Episodic learning with control Lyapunov functions for uncertain robotic systems"). Data: the fit
// learner's probes (each sampled x ~ U(W^c) held at u_m(x), then at u_m(x) + s f_k along a random orthonormal
// frame), each transition giving Delta~ = (V(x+) - V(x)) / dt + sigma(x) ~ a(x) + b(x) u, a linear equation in the
// residuals' parameters (clf/mechanical_clf_terms.hpp). Ridge least squares over all transitions, accumulated in
// normal equations (memory K^2, whatever the data). Sees the plant only through transitions.
// Why not the penalty loss: u* = -max(0, a) b' / ||b||^2 has a kink and a ratio no policy linear in theta follows,
// while a and b are smooth; all of u*'s nonlinearity is the min-norm map, which is known exactly.
#pragma once

#include <Eigen/Cholesky>
#include <memory>

#include "minnorm/control/clf_terms_controller.hpp"
#include "minnorm/learn/learner.hpp"
#include "minnorm/loss/penalty_loss.hpp"

namespace minnorm {

// Centres and width measured on the double pendulum with exact targets (a, b at 20,000 states): 64 centres at
// 0.65 rad gave R 0.018 against u*, 128 at 0.5 rad R 0.008; widths of 1 rad or more fit worse (R 0.13).
struct ClfTermsFitConfig {
  int rollouts = 50;     // one-step rollouts per epoch (NU + 1 per probed state, carried across epochs)
  double probe = 0.5;    // s, probing step length (N m)
  int centres = 128;     // RBFs over q (clf/mechanical_clf_terms.hpp)
  double width = 0.5;    // their width (rad)
  double ridge = 1e-9;   // adds ridge * mean diag(A) to the normal equations' diagonal
  double margin = 0;     // the law asks dV/dt <= -(1 + margin) sigma
  bool midpoint = true;  // write each transition's equation at its midpoint (second-order in dt)
  double input_limit = std::numeric_limits<double>::infinity();  // |u_j| bound of the law (exact box solver)
};

template <class ProblemT>
requires requires(const typename ProblemT::Policy& p, const typename ProblemT::State& x, double& a,
                  Matrix<1, ProblemT::NU>& b) {
  p.base().constraint(x, a, b);  // the model's (a_m, b_m): the residual policy's base is a min-norm controller
  p.base().act(x);
} &&(ProblemT::N == 2 * ProblemT::NU) class ClfTermsFit {
 public:
  using Problem = ProblemT;
  using Config = ClfTermsFitConfig;
  using State = typename Problem::State;
  using Input = typename Problem::Input;
  using Model = std::remove_cvref_t<decltype(std::declval<const typename Problem::Policy&>().base())>;
  using LearnedController = ClfTermsController<Model>;
  using Terms = typename LearnedController::Terms;
  static constexpr int N = Problem::N, NU = Problem::NU;
  static constexpr std::string_view name = "terms";
  static constexpr bool solves_on_demand = true;  // controller() solves when data has changed
  static constexpr bool uses_basis = false;       // the answer does not depend on the policy's basis

  ClfTermsFit(ProblemT problem, Config cfg, Rng& rng)
      : p_(std::make_shared<const Problem>(std::move(problem))), cfg_(cfg) {
    MINNORM_REQUIRE(cfg.rollouts >= 1, "ClfTermsFit: rollouts is ", cfg.rollouts, ", expected >= 1");
    MINNORM_REQUIRE(cfg.probe > 0 && std::isfinite(cfg.probe), "ClfTermsFit: probe is ", cfg.probe, ", expected > 0");
    MINNORM_REQUIRE(cfg.centres >= 1 && cfg.centres <= Terms::kMaxCentres, "ClfTermsFit: centres is ", cfg.centres,
                    ", expected 1 to ", Terms::kMaxCentres);
    MINNORM_REQUIRE(cfg.width > 0 && std::isfinite(cfg.width), "ClfTermsFit: width is ", cfg.width, ", expected > 0");
    MINNORM_REQUIRE(cfg.ridge >= 0 && cfg.ridge <= 1, "ClfTermsFit: ridge is ", cfg.ridge, ", expected in [0, 1]");
    terms_ = std::make_shared<const Terms>(make_mechanical_clf_terms(p_->region, cfg.centres, cfg.width, rng));
    const int K = terms_->num_params();
    A_ = MatrixX::Zero(K, K);
    rhs_ = VectorX::Zero(K);
    block_.resize(kBlock, K);
    y_.resize(kBlock);
    theta_ = VectorX::Zero(K);
  }

  void epoch(Rng& rng) {
    for (int r = 0; r < cfg_.rollouts; ++r) {
      if (probe_k_ == 0) {
        x_ = p_->region.sample(rng);
        u0_ = p_->policy.base().act(x_);
        Matrix<NU, NU> G;
        fill_normal(G, rng);
        frame_ = Eigen::HouseholderQR<Matrix<NU, NU>>(G).householderQ();
      }
      const Input u = probe_k_ == 0 ? u0_ : Input(u0_ + cfg_.probe * frame_.col(probe_k_ - 1));
      add(x_, u, p_->plant.transition(x_, u));
      ++env_steps_;
      if (++probe_k_ == NU + 1) probe_k_ = 0;
    }
    ++epochs_;
  }

  // The least-squares parameters of the residuals over all transitions so far (solved when data has changed). Not
  // named theta(): they are not the problem policy's parameters (so this is no LinearLearner).
  const VectorX& terms_theta() {
    if (solved_rows_ != rows_ && rows_ > 0) solve();
    return theta_;
  }
  LearnedController controller() { return {p_->policy.base(), terms_, terms_theta(), cfg_.input_limit, cfg_.margin}; }

  const Problem& problem() const { return *p_; }
  std::shared_ptr<const Terms> terms() const { return terms_; }
  long env_steps() const { return env_steps_; }
  long rows() const { return rows_; }
  int epochs() const { return epochs_; }
  int solves() const { return solves_; }

 private:
  static constexpr int kBlock = 256;  // rows gathered before one rank update of the normal equations

  // One transition: Delta~ - a_m - b_m u = row . theta. The plant's input box is applied to u as the plant does.
  // (V(x+) - V(x)) / dt is dV/dt at the start plus dt/2 d2V/dt2; at the midpoint x_mid = (x + x+) / 2 it is dV/dt
  // to O(dt^2) (u is held over the period), so the equation is written at x_mid (unless cfg.midpoint is off).
  void add(const State& x0, const Input& u_cmd, const State& x_next) {
    const auto& clf = p_->clf;
    const double lim = cfg_.input_limit;
    const Input u = std::isfinite(lim) ? Input(u_cmd.cwiseMax(-lim).cwiseMin(lim)) : u_cmd;
    const State x = cfg_.midpoint ? State(0.5 * (x0 + x_next)) : x0;
    double a_m;
    Matrix<1, NU> b_m;
    p_->policy.base().constraint(x, a_m, b_m);
    const double d = delta_tilde(clf.value(x0), clf.value(x_next), clf.sigma(x), p_->plant.dt());
    MINNORM_CHECK_FINITE(d, "ClfTermsFit: Delta~ of transition ", rows_);
    const Vector<NU> c = clf.gradient(x).template tail<NU>().transpose();
    terms_->row(x, c, u, block_.row(fill_).transpose());
    y_(fill_) = d - a_m - b_m.dot(u.transpose());
    ++rows_;
    if (++fill_ == kBlock) flush();
  }
  void flush() {
    if (fill_ == 0) return;
    A_.template selfadjointView<Eigen::Lower>().rankUpdate(block_.topRows(fill_).transpose());
    rhs_.noalias() += block_.topRows(fill_).transpose() * y_.head(fill_);
    fill_ = 0;
  }
  void solve() {
    flush();
    MatrixX A = A_.template selfadjointView<Eigen::Lower>();
    const double mean_diag = A.diagonal().mean();
    A.diagonal().array() += cfg_.ridge * (mean_diag > 0 ? mean_diag : 1.0);
    Eigen::LDLT<MatrixX> ldlt(A);
    MINNORM_REQUIRE(ldlt.info() == Eigen::Success, "ClfTermsFit: the normal equations of ", rows_,
                    " transitions could not be factored (ridge ", cfg_.ridge, ")");
    theta_ = ldlt.solve(rhs_);
    MINNORM_CHECK_FINITE(theta_, "ClfTermsFit: fitted theta from ", rows_, " transitions");
    solved_rows_ = rows_;
    ++solves_;
  }

  std::shared_ptr<const Problem> p_;
  Config cfg_;
  std::shared_ptr<const Terms> terms_;
  MatrixX A_, block_;  // normal equations (lower triangle), rows not yet added
  VectorX rhs_, y_, theta_;
  int fill_ = 0;
  long rows_ = 0, solved_rows_ = 0;
  int solves_ = 0, epochs_ = 0;
  long env_steps_ = 0;
  // The state being probed.
  int probe_k_ = 0;
  State x_;
  Input u0_;
  Matrix<NU, NU> frame_;
};

}  // namespace minnorm
