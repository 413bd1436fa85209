// Writes a pendulum experiment's results: summary.json, controller_eval.csv, learning_curve.csv/.svg,
// trajectories.csv (q, qdot over time for learned, true min-norm and model-only controllers) and trajectories.svg
// (the paper's Fig. 2b: q1 and q2 from four starts, u* solid, learned dashed, one colour per start).
#pragma once

#include <cmath>
#include <filesystem>

#include "minnorm/io/atomic_file.hpp"
#include "minnorm/io/csv.hpp"
#include "minnorm/io/json.hpp"
#include "minnorm/io/svg.hpp"
#include "minnorm_experiments/pendulum_experiment.hpp"

namespace minnorm::experiments {

// policy_file: where the learned controller was written ("" if none: SAC's is not saved).
inline io::Json pendulum_summary(const PendulumExperimentConfig& cfg, const PendulumResult& r,
                                 const std::string& policy_file = "") {
  io::Json j;
  j.set("learner", cfg.learner).set("basis", cfg.basis).set("seed", static_cast<unsigned long long>(cfg.seed));
  j.set("rbf", cfg.centres)
      .set("centres", cfg.centres)
      .set("width", cfg.width)
      .set("num_params", r.num_params)
      .set("lambda", cfg.lambda);
  // A re-evaluated file does not say how it was trained: those settings are null, not the flags' defaults.
  const auto training = [&](const char* key, auto v) -> io::Json& {
    return r.trained ? j.set(key, v) : j.set_null(key);
  };
  training("noise", std::get<PolicyGradientConfig>(cfg.learners).noise).set("theta_ridge", cfg.theta_ridge);
  j.set("dt", cfg.dt), training("epochs", cfg.epochs), training("rollouts", cfg.rollouts);
  j.set("threads", cfg.threads);
  j.set("R", r.learned.R).set("R_total", r.learned.R_total);
  j.set("violation_fraction", r.learned.violation_fraction).set("stabilized_fraction", r.learned.stabilized_fraction);
  j.set("converged_fraction", r.learned.converged_fraction);
  j.set("stabilize_states", cfg.stabilize_states);
  j.set("figure_max_q_deviation",
        std::vector<double>(r.figure_max_q_deviation.begin(), r.figure_max_q_deviation.end()));
  if (policy_file.empty())
    j.set_null("policy_file");
  else
    j.set("policy_file", policy_file);
  j.set("loss", r.loss).set("oracle_loss", r.oracle_loss).set("loss_gap", r.loss_gap);
  j.set("model_only_loss", r.model_only_loss);
  j.set("loss_oracle_batch", r.loss_oracle_batch).set("oracle_loss_oracle_batch", r.oracle_loss_oracle_batch);
  j.set("loss_gap_oracle_batch", r.loss_gap_oracle_batch).set("test_states", cfg.test_states);
  j.set("oracle_states", cfg.oracle_states);
  j.set("max_abs_learned_input", r.max_abs_learned_input);
  if (std::isfinite(cfg.torque_limit)) j.set("torque_limit", cfg.torque_limit);
  training("measurement_noise", cfg.measurement_noise);
  j.set("R_model_only", r.model_only.R).set("R_total_model_only", r.model_only.R_total);
  j.set("violation_fraction_model_only", r.model_only.violation_fraction);
  j.set("stabilized_fraction_model_only", r.model_only.stabilized_fraction);
  j.set("R_oracle", r.oracle.R).set("R_total_oracle", r.oracle.R_total);
  j.set("violation_fraction_oracle", r.oracle.violation_fraction);
  j.set("stabilized_fraction_oracle", r.oracle.stabilized_fraction);
  j.set("converged_fraction_oracle", r.oracle.converged_fraction);
  j.set("stabilized_fraction_true_min_norm", r.true_min_norm.stabilized_fraction);
  j.set("converged_fraction_true_min_norm", r.true_min_norm.converged_fraction);
  j.set("violation_fraction_true_min_norm", r.true_min_norm.violation_fraction);
  j.set("oracle_kkt_violation", r.oracle_kkt_violation).set("oracle_iterations", r.oracle_iterations);
  j.set("data_seconds", r.data_seconds).set("env_steps", static_cast<long long>(r.env_steps));
  j.set("wall_seconds", r.wall_seconds).set("eval_seconds", r.eval_seconds);
  j.set("oracle_seconds", r.oracle_seconds).set("closed_loop_seconds", r.closed_loop_seconds);
  j.set("mean_u2", r.learned.mean_u2).set("mean_u2_true_min_norm", r.true_min_norm.mean_u2);
  j.set("mean_u2_model_only", r.model_only.mean_u2).set("mean_u2_oracle", r.oracle.mean_u2);
  j.set("mean_excess", r.learned.mean_excess).set("mean_excess_true_min_norm", r.true_min_norm.mean_excess);
  j.set("mean_excess_model_only", r.model_only.mean_excess).set("mean_excess_oracle", r.oracle.mean_excess);
  j.set("paper_R", 0.044);
  return j;
}

// Into `out`'s staging folder; the caller publishes (with the policy file, when there is one).
inline void write_pendulum_report(io::OutputSet& out, const PendulumExperimentConfig& cfg, const PendulumResult& r,
                                  const std::string& policy_file = "") {
  pendulum_summary(cfg, r, policy_file).write(out.path("summary.json"));
  {
    io::CsvWriter csv(out.path("controller_eval.csv"),
                      {"x1", "x2", "x3", "x4", "u_hat1", "u_hat2", "u_star1", "u_star2", "u_model1", "u_model2"});
    for (size_t i = 0; i < r.eval_states.size(); ++i) {
      const auto& x = r.eval_states[i];
      csv.row({x(0), x(1), x(2), x(3), r.u_hat[i](0), r.u_hat[i](1), r.u_star[i](0), r.u_star[i](1), r.u_model[i](0),
               r.u_model[i](1)});
    }
    csv.close();
  }
  {
    io::CsvWriter csv(out.path("learning_curve.csv"), {"epoch", "data_seconds", "loss", "R", "R_total", "mean_u2"});
    io::Series loss{"learned", {}, {}}, oracle{"oracle", {}, {}}, rt{"learned", {}, {}}, rto{"oracle", {}, {}},
        rtm{"model only", {}, {}};
    oracle.dashed = rto.dashed = rtm.dashed = true;
    for (const auto& p : r.curve) {
      csv.row({static_cast<double>(p.epoch), p.data_seconds, p.loss, p.R, p.R_total, p.mean_u2});
      loss.x.push_back(p.data_seconds), loss.y.push_back(p.loss);
      rt.x.push_back(p.data_seconds), rt.y.push_back(p.R_total);
    }
    csv.close();
    if (!r.curve.empty()) {
      const double x0 = 0, x1 = r.curve.back().data_seconds;
      oracle.x = {x0, x1}, oracle.y = {r.oracle_loss, r.oracle_loss};
      rto.x = {x0, x1}, rto.y = {r.oracle.R_total, r.oracle.R_total};
      rtm.x = {x0, x1}, rtm.y = {r.model_only.R_total, r.model_only.R_total};
    }
    io::Figure fig;
    fig.title = "train_pendulum: " + cfg.learner +
                (pendulum_learner_uses_basis(cfg.learner) ? ", " + cfg.basis + " basis" : std::string());
    // Log axes: the learners' errors span two decades and more (R_total 0.006 to 1).
    fig.panels.push_back({"data loss on the test states (log)", "seconds of data", "loss", {loss, oracle}});
    fig.panels.push_back({"R_total against u* (log)", "seconds of data", "R_total", {rt, rto, rtm}});
    for (auto& panel : fig.panels) panel.log_y = true;
    io::write_svg(out.path("learning_curve.svg"), fig);
  }
  {
    // Rows for every controller; the figure shows u* (solid) and learned (dashed), one colour per start.
    io::CsvWriter csv(out.path("trajectories.csv"), {"start", "controller", "t", "q1", "q2", "q1dot", "q2dot"});
    io::Figure fig;
    fig.title = "true plant from four starts: u* solid, learned dashed (control updated every 0.1 ms)";
    fig.panel_height = 260;
    const char* names[] = {"learned", "true_min_norm", "model_only"};
    io::Panel p1{"q1 (link 1 from upright)", "t (s)", "q1 (rad)", {}},
        p2{"q2 (link 2 relative to link 1)", "t (s)", "q2 (rad)", {}};
    for (const auto& tr : r.trajectories) {
      const int c = tr.controller == names[0] ? 0 : tr.controller == names[1] ? 1 : 2;
      for (const auto& [t, x] : tr.xs)
        csv.row({static_cast<double>(tr.start), static_cast<double>(c), t, x(0), x(1), x(2), x(3)});
      if (c == 2) continue;
      const std::string label = "start " + std::to_string(tr.start) + (c == 1 ? " u*" : " learned");
      io::Series q1{label, {}, {}, io::palette(static_cast<size_t>(tr.start))}, q2 = q1;
      q1.dashed = q2.dashed = c == 0;
      for (const auto& [t, x] : tr.xs) q1.x.push_back(t), q1.y.push_back(x(0)), q2.x.push_back(t), q2.y.push_back(x(1));
      p1.series.push_back(q1), p2.series.push_back(q2);
    }
    p1.y_min = p2.y_min = -1.0, p1.y_max = p2.y_max = 1.0;
    fig.panels = {p1, p2};
    csv.close();
    io::write_svg(out.path("trajectories.svg"), fig);
  }
}

}  // namespace minnorm::experiments
