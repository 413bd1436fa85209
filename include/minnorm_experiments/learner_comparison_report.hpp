// Writes a learner comparison (learner_comparison.hpp): compare_learners.csv (one row per run and curve
// point), compare_learners.svg (R_total and loss gap against seconds of data per basis: median over the
// seeds and the min-max band's outline per learner, the oracle and u_m for reference, the paper's point)
// and summary.json (the oracles, and per learner and basis the final medians and spreads).
#pragma once

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "minnorm/io/atomic_file.hpp"
#include "minnorm/io/json.hpp"
#include "minnorm/io/svg.hpp"
#include "minnorm_experiments/learner_comparison.hpp"

namespace minnorm::experiments {

// The paper's result for the double pendulum (policy gradient): R = 0.044 after 8.3 min = 500 s of data.
inline constexpr double kPaperR = 0.044, kPaperDataSeconds = 500;

inline io::Json comparison_summary(const LearnerComparisonConfig& cfg, const LearnerComparison& c) {
  const PendulumExperimentConfig& r = cfg.run;
  io::Json j;
  j.set("seeds", cfg.seeds).set("basis_seed", static_cast<unsigned long long>(cfg.basis_seed));
  j.set("epochs", r.epochs)
      .set("rollouts", r.rollouts)
      .set("dt", r.dt)
      .set("data_seconds", r.epochs * r.rollouts * r.dt);
  j.set("rbf", r.centres)
      .set("centres", r.centres)
      .set("dt", r.dt)
      .set("lambda", r.lambda)
      .set("curve_points", r.curve_points);
  j.set("test_states", r.test_states).set("oracle_states", r.oracle_states).set("eval_states", r.eval_states);
  j.set("threads", cfg.threads).set("wall_seconds", c.wall_seconds).set("cpu_seconds", c.cpu_seconds);
  j.set("paper_R", kPaperR).set("paper_data_seconds", kPaperDataSeconds);
  io::Json oracles;
  for (const auto& o : c.oracles) {
    io::Json k;
    k.set("oracle_loss", o.report.oracle_loss).set("model_only_loss", o.report.model_only_loss);
    k.set("R_oracle", o.report.oracle.R).set("R_total_oracle", o.report.oracle.R_total);
    k.set("R_model_only", o.report.model_only.R).set("R_total_model_only", o.report.model_only.R_total);
    k.set("num_params", o.report.num_params).set("oracle_kkt_violation", o.report.oracle_kkt_violation);
    k.set("wall_seconds", o.report.wall_seconds);
    oracles.set(o.basis, k);
  }
  j.set("oracles", oracles);
  io::Json finals;
  for (const auto& b : c.bands) {
    io::Json k;
    k.set("seeds", b.seeds).set("data_seconds", b.data_seconds.back());
    k.set("R_total_median", b.R_total.median.back())
        .set("R_total_min", b.R_total.min.back())
        .set("R_total_max", b.R_total.max.back());
    k.set("loss_gap_median", b.loss_gap.median.back()).set("loss_gap_min", b.loss_gap.min.back());
    k.set("loss_gap_max", b.loss_gap.max.back()).set("R_median", b.R.median.back());
    k.set("train_seconds_median", b.median_train_seconds);
    k.set("mean_u2_median", b.mean_u2.median.back());
    if (b.stabilized.median.back() >= 0) {
      k.set("stabilized_median", b.stabilized.median.back()).set("stabilized_min", b.stabilized.min.back());
      k.set("converged_median", b.converged.median.back()).set("converged_min", b.converged.min.back());
    }
    finals.set(b.learner + "_" + b.basis, k);
  }
  j.set("final", finals);
  return j;
}

inline void write_comparison_csv(const std::string& path, const LearnerComparison& c) {
  io::AtomicFile file(path);
  std::ostream& f = file.stream();
  f << "learner,basis,seed,epoch,data_seconds,loss,oracle_loss,loss_gap,R,R_total,train_seconds,mean_u2,stabilized,"
       "converged\n";
  for (const auto& r : c.runs) {
    double oracle_loss = 0;
    for (const auto& o : c.oracles)
      if (o.basis == r.basis) oracle_loss = o.report.oracle_loss;
    for (const auto& p : r.curve) {
      char row[320];
      std::snprintf(row, sizeof row, "%s,%s,%llu,%d,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g\n",
                    r.learner.c_str(), r.basis.c_str(), static_cast<unsigned long long>(r.seed), p.epoch,
                    p.data_seconds, p.loss, oracle_loss, p.loss_gap, p.R, p.R_total, r.train_seconds, p.mean_u2,
                    p.stabilized_fraction, p.converged_fraction);
      f << row;
    }
  }
  file.commit();
}

inline io::Figure comparison_figure(const LearnerComparisonConfig& cfg, const LearnerComparison& c) {
  io::Figure fig;
  char title[160];
  std::snprintf(title, sizeof title, "double pendulum: learners side by side (%d seeds: median and min-max band)",
                cfg.seeds);
  fig.title = title;
  fig.width = 900;
  const auto band_outline = [](const std::string& label, const std::vector<double>& x, const SeedSpread& s,
                               const char* col) {
    io::Series o{label, {}, {}, col};
    o.dashed = true;
    for (size_t i = 0; i < x.size(); ++i) o.x.push_back(x[i]), o.y.push_back(s.min[i]);
    for (size_t i = x.size(); i-- > 0;) o.x.push_back(x[i]), o.y.push_back(s.max[i]);
    if (!x.empty()) o.x.push_back(x[0]), o.y.push_back(s.min[0]);
    return o;
  };
  // Four panels per basis; log axes where the learners span decades (pg can diverge by many), clipped so that a
  // diverging run does not flatten the rest.
  enum class What { R_total, mean_u2, stabilized, gap };
  for (const What what : {What::R_total, What::mean_u2, What::stabilized, What::gap})
    for (const auto& o : c.oracles) {
      io::Panel p;
      p.xlabel = "seconds of data";
      double x_end = 0;
      for (size_t l = 0; l < cfg.learners.size(); ++l)
        for (const auto& b : c.bands) {
          if (b.learner != cfg.learners[l] || b.basis != o.basis) continue;
          const SeedSpread& s = what == What::R_total      ? b.R_total
                                : what == What::mean_u2    ? b.mean_u2
                                : what == What::stabilized ? b.stabilized
                                                           : b.loss_gap;
          if (what == What::stabilized && s.median.front() < 0) continue;  // not measured
          const char* col = io::palette(l);
          io::Series m{b.learner + " median", b.data_seconds, s.median, col};
          m.markers = true;
          p.series.push_back(m);
          p.series.push_back(band_outline(b.learner + " min-max", b.data_seconds, s, col));
          x_end = std::max(x_end, b.data_seconds.back());
        }
      const auto level = [&](const char* label, double v, const char* col) {
        io::Series r{label, {0, x_end}, {v, v}, col};
        r.dashed = true;
        p.series.push_back(r);
      };
      char t[160];
      switch (what) {
        case What::R_total:
          std::snprintf(t, sizeof t, "R_total against u* (log, clipped; paper: R %.3f at %.0f s, pg), %s basis",
                        kPaperR, kPaperDataSeconds, o.basis.c_str());
          p.ylabel = "R_total", p.log_y = true, p.y_min = 1e-3, p.y_max = 10;
          level("oracle", o.report.oracle.R_total, "#555555");
          level("u_m (model only)", o.report.model_only.R_total, "#aaaaaa");
          break;
        case What::mean_u2:
          std::snprintf(t, sizeof t, "mean ||u||^2 over the evaluation states (log, clipped), %s basis",
                        o.basis.c_str());
          p.ylabel = "mean ||u||^2", p.log_y = true, p.y_min = 0.1, p.y_max = 1e3;
          level("u* (true min-norm)", o.report.true_min_norm.mean_u2, "#000000");
          level("u_m (model only)", o.report.model_only.mean_u2, "#aaaaaa");
          break;
        case What::stabilized:
          std::snprintf(t, sizeof t, "stabilized share of the closed-loop starts, %s basis", o.basis.c_str());
          p.ylabel = "stabilized", p.y_min = 0, p.y_max = 1;
          break;
        case What::gap:
          std::snprintf(t, sizeof t, "loss gap to the oracle, loss / oracle_loss - 1 (log, clipped), %s basis",
                        o.basis.c_str());
          p.ylabel = "loss gap", p.log_y = true, p.y_min = 1e-2, p.y_max = 1e6;
          break;
      }
      p.title = t;
      if (p.series.empty()) continue;
      fig.panels.push_back(p);
    }
  return fig;
}

// Into `out`'s staging folder; the caller publishes.
inline void write_comparison_report(io::OutputSet& out, const LearnerComparisonConfig& cfg,
                                    const LearnerComparison& c) {
  comparison_summary(cfg, c).write(out.path("summary.json"));
  write_comparison_csv(out.path("compare_learners.csv"), c);
  io::write_svg(out.path("compare_learners.svg"), comparison_figure(cfg, c));
}

}  // namespace minnorm::experiments
