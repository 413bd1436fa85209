// The pendulum experiment's evaluation of a learned controller: open- and closed-loop reports, the oracle and
// evaluate (losses, metrics, trajectories); private to src/experiments, for the training and file drivers.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <utility>
#include <vector>

#include "minnorm/eval/controller_metrics.hpp"
#include "minnorm/io/bench.hpp"
#include "minnorm/learn/oracle.hpp"
#include "minnorm/learn/penalty_solver.hpp"
#include "minnorm/loss/penalty_loss.hpp"
#include "minnorm_experiments/pendulum_experiment.hpp"
#include "pendulum_setup.hpp"

namespace minnorm::experiments::pendulum_detail {

using Clock = io::BenchClock;  // the clock io::seconds_since reads

template <class Ctrl>
ControllerReport open_loop_report(const Ctrl& ctrl, const ModelCtrl& u_star, const std::vector<State>& states) {
  ControllerReport r;
  const auto e = controller_errors(
      ctrl, [&](const State& x) { return u_star.act(x); }, states);
  r.R = e.R, r.R_total = e.R_total;
  r.violation_fraction = violation_fraction(
      ctrl, [&](const State& x, const Input& u) { return u_star.delta(x, u); }, states);
  double u2 = 0, excess = 0, sigma = 0;
  for (const auto& x : states) {
    const Input u = ctrl(x);
    u2 += u.squaredNorm();
    excess += std::max(0.0, u_star.delta(x, u));
    sigma += u_star.clf().sigma(x);
  }
  r.mean_u2 = states.empty() ? 0 : u2 / states.size();
  r.mean_excess = sigma > 0 ? excess / sigma : 0;
  return r;
}

// Stabilized (V(stabilize_T) < ratio V0) and, if converge is set, converged (V(converge_T) < ratio V0): one
// simulation per start.
template <class Ctrl>
void closed_loop_report(const PendulumExperimentConfig& cfg, const Setup& s, const Ctrl& ctrl,
                        const std::vector<State>& starts, bool converge, ControllerReport& r) {
  std::vector<double> times{cfg.stabilize_T};
  if (converge) times.push_back(cfg.converge_T);
  const auto ratios = closed_loop_ratios(s.truth, ctrl, s.clf, starts, times, cfg.eval_control_dt, cfg.threads);
  r.stabilized_fraction = share_below(ratios, 0, cfg.stabilize_ratio);
  if (converge) r.converged_fraction = share_below(ratios, 1, cfg.converge_ratio);
}

struct Progress {
  bool on;
  void stage(const char* what, double seconds) const {
    if (on) std::fprintf(stderr, "  %-44s %6.1f s\n", what, seconds);
  }
};

// The oracle: the exact minimizer of the data loss over the basis on its batch, transitions from the true plant.
template <class Policy>
PenaltySolution solve_oracle(const PendulumExperimentConfig& cfg, const Setup& s, const Policy& policy,
                             const Batches& batches) {
  PenaltySolverConfig oc;
  oc.threads = cfg.threads;
  return oracle_minimize(policy, s.plant, s.clf, batches.oracle, cfg.lambda, oc, cfg.theta_ridge);
}
// Instantiated in pendulum_training.cpp only, beside the fit learner: both run the same solver on the same policies,
// so it is compiled once.
extern template PenaltySolution solve_oracle(const PendulumExperimentConfig&, const Setup&, const RbfResidual&,
                                             const Batches&);
extern template PenaltySolution solve_oracle(const PendulumExperimentConfig&, const Setup&, const StructuredResidual&,
                                             const Batches&);

// Everything after training, for any learned controller (clipped to the torque limit); theta is the oracle's start
// and what the learned controller's comparisons are made against.
template <class Policy, class Learned>
void evaluate(const PendulumExperimentConfig& cfg, const Setup& s, const Policy& policy, const Batches& batches,
              const Learned& learned, PendulumResult& res) {
  const double L = cfg.torque_limit;
  const auto clip = [L](const Input& u) { return clip_to(L, u); };
  const Progress pr{cfg.progress};
  auto t = Clock::now();
  const PenaltySolution orc = solve_oracle(cfg, s, policy, batches);
  res.oracle_kkt_violation = orc.kkt_violation;
  res.oracle_iterations = orc.newton_iterations;
  res.oracle_seconds = io::seconds_since(t);
  pr.stage("oracle (exact minimizer on its batch)", res.oracle_seconds);
  const auto oracle = [&](const State& x) { return clip(policy.act(x, orc.theta)); };
  const auto model = [&](const State& x) { return policy.base().act(x); };
  const auto u_star = [&](const State& x) { return s.u_star.act(x); };

  t = Clock::now();
  res.loss = controller_data_loss(learned, s.plant, s.clf, batches.test, cfg.lambda, cfg.threads);
  res.oracle_loss = controller_data_loss(oracle, s.plant, s.clf, batches.test, cfg.lambda, cfg.threads);
  res.model_only_loss = controller_data_loss(model, s.plant, s.clf, batches.test, cfg.lambda, cfg.threads);
  res.loss_gap = res.loss / res.oracle_loss - 1;
  res.loss_oracle_batch = controller_data_loss(learned, s.plant, s.clf, batches.oracle, cfg.lambda, cfg.threads);
  res.oracle_loss_oracle_batch = orc.loss;
  res.loss_gap_oracle_batch = res.loss_oracle_batch / res.oracle_loss_oracle_batch - 1;
  res.learned = open_loop_report(learned, s.u_star, batches.eval);
  res.model_only = open_loop_report(model, s.u_star, batches.eval);
  res.oracle = open_loop_report(oracle, s.u_star, batches.eval);
  res.true_min_norm = open_loop_report(u_star, s.u_star, batches.eval);
  pr.stage("test losses and open-loop metrics", io::seconds_since(t));

  t = Clock::now();
  closed_loop_report(cfg, s, learned, batches.stabilize, true, res.learned);
  closed_loop_report(cfg, s, oracle, batches.stabilize, true, res.oracle);
  closed_loop_report(cfg, s, u_star, batches.stabilize, true, res.true_min_norm);
  closed_loop_report(cfg, s, model, batches.stabilize, false, res.model_only);
  res.closed_loop_seconds = io::seconds_since(t);
  pr.stage("closed loop from every start (0.1 ms updates)", res.closed_loop_seconds);

  for (const auto& x : batches.test)
    res.max_abs_learned_input = std::max(res.max_abs_learned_input, learned(x).cwiseAbs().maxCoeff());
  res.eval_states = batches.eval;
  for (const auto& x : batches.eval) {
    res.u_hat.push_back(learned(x));
    res.max_abs_learned_input = std::max(res.max_abs_learned_input, res.u_hat.back().cwiseAbs().maxCoeff());
    res.u_star.push_back(u_star(x));
    res.u_model.push_back(model(x));
  }
  // The paper's Fig. 2b: trajectories from four starts, and how far the learned one strays from u*'s.
  const auto starts = pendulum_figure_starts();
  const int rec = std::max(1, static_cast<int>(std::round(0.01 / cfg.eval_control_dt)));
  for (int k = 0; k < 4; ++k) {
    const auto a = simulate_closed_loop(s.truth, learned, starts[k], 5.0, cfg.eval_control_dt, 1);
    const auto b = simulate_closed_loop(s.truth, u_star, starts[k], 5.0, cfg.eval_control_dt, 1);
    double dev = 0;
    for (size_t i = 0; i < std::min(a.size(), b.size()); ++i)
      dev = std::max(dev, (a[i].second.template head<2>() - b[i].second.template head<2>()).cwiseAbs().maxCoeff());
    res.figure_max_q_deviation[k] =
        a.size() == b.size() && std::isfinite(dev) ? dev : std::numeric_limits<double>::infinity();
    const auto keep = [&](const std::vector<std::pair<double, State>>& tr) {
      std::vector<std::pair<double, State>> out;
      for (size_t i = 0; i < tr.size(); i += rec) out.push_back(tr[i]);
      return out;
    };
    res.trajectories.push_back({"learned", k, keep(a)});
    res.trajectories.push_back({"true_min_norm", k, keep(b)});
    res.trajectories.push_back(
        {"model_only", k, simulate_closed_loop(s.truth, model, starts[k], 5.0, cfg.eval_control_dt, rec)});
  }
}

}  // namespace minnorm::experiments::pendulum_detail
