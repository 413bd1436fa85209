// The learners side by side (include/minnorm_experiments/learner_comparison.hpp): one job per oracle
// (basis) and per run (learner, basis, seed), longest first, on deterministic parallel blocks.
#include "minnorm_experiments/learner_comparison.hpp"

#include <algorithm>
#include <chrono>
#include <ctime>
#include <mutex>

#include "minnorm/core/parallel.hpp"
#include "minnorm/core/require.hpp"
#include "minnorm/core/statistics.hpp"
#include "minnorm/io/progress.hpp"

namespace minnorm::experiments {

namespace {

SeedSpread spread(const std::vector<std::vector<double>>& per_seed) {
  SeedSpread s;
  for (size_t i = 0; i < per_seed.front().size(); ++i) {
    std::vector<double> v;
    for (const auto& c : per_seed) v.push_back(c[i]);
    s.median.push_back(median(v));
    s.min.push_back(*std::min_element(v.begin(), v.end()));
    s.max.push_back(*std::max_element(v.begin(), v.end()));
  }
  return s;
}

// Rough relative cost of one run, to start the longest jobs first (the order changes no number).
double expected_cost(const std::string& learner, const std::string& basis) {
  const double per_learner = learner == "fit"                        ? 30
                             : learner == "sac"                      ? 10
                             : learner == "pg" || learner == "terms" ? 3
                                                                     : 1;
  return per_learner * (basis == "structured" ? (learner == "fit" ? 4 : 2) : 1);
}

}  // namespace

std::vector<ComparisonBand> comparison_bands(const std::vector<ComparisonRun>& runs) {
  std::vector<ComparisonBand> bands;
  std::vector<bool> used(runs.size(), false);
  for (size_t i = 0; i < runs.size(); ++i) {
    if (used[i]) continue;
    ComparisonBand b;
    b.learner = runs[i].learner, b.basis = runs[i].basis;
    std::vector<std::vector<double>> R, R_total, gap, u2, stab, conv;
    std::vector<double> train;
    for (size_t j = i; j < runs.size(); ++j) {
      const ComparisonRun& r = runs[j];
      if (used[j] || r.learner != b.learner || r.basis != b.basis) continue;
      used[j] = true;
      MINNORM_REQUIRE(!r.curve.empty(), "comparison_bands: ", r.learner, "/", r.basis, " seed ", r.seed,
                      " has no curve");
      if (b.data_seconds.empty())
        for (const auto& p : r.curve) b.data_seconds.push_back(p.data_seconds);
      MINNORM_REQUIRE(r.curve.size() == b.data_seconds.size(), "comparison_bands: ", r.learner, "/", r.basis, " seed ",
                      r.seed, " has ", r.curve.size(), " curve points, expected ", b.data_seconds.size());
      R.emplace_back(), R_total.emplace_back(), gap.emplace_back(), u2.emplace_back(), stab.emplace_back();
      conv.emplace_back();
      for (const auto& p : r.curve) {
        R.back().push_back(p.R), R_total.back().push_back(p.R_total), gap.back().push_back(p.loss_gap);
        u2.back().push_back(p.mean_u2), stab.back().push_back(p.stabilized_fraction);
        conv.back().push_back(p.converged_fraction);
      }
      train.push_back(r.train_seconds);
    }
    b.seeds = static_cast<int>(R.size());
    b.R = spread(R), b.R_total = spread(R_total), b.loss_gap = spread(gap);
    b.mean_u2 = spread(u2), b.stabilized = spread(stab), b.converged = spread(conv);
    b.median_train_seconds = median(train);
    bands.push_back(std::move(b));
  }
  return bands;
}

LearnerComparison compare_learners(const LearnerComparisonConfig& cfg) {
  MINNORM_REQUIRE(cfg.seeds >= 1, "compare_learners: seeds is ", cfg.seeds, ", expected >= 1");
  MINNORM_REQUIRE(!cfg.learners.empty() && !cfg.bases.empty(), "compare_learners: no learners or no bases");
  MINNORM_REQUIRE(cfg.threads >= 1, "compare_learners: threads is ", cfg.threads, ", expected >= 1");
  const auto t0 = std::chrono::steady_clock::now();
  const std::clock_t c0 = std::clock();
  LearnerComparison out;
  // Jobs: the oracles, then the runs; each job fills its own slot.
  struct Job {
    int oracle = -1, run = -1;
    double cost = 0;
  };
  std::vector<Job> jobs;
  for (const auto& basis : cfg.bases) {
    out.oracles.push_back({basis, {}});
    jobs.push_back({static_cast<int>(out.oracles.size()) - 1, -1, 20});
  }
  // SAC's residual is an MLP that does not use the basis: its runs are trained once (on the first basis)
  // and shared by the others, where only the oracle of the gap differs.
  std::vector<int> source;  // the run whose training a run shares (itself if trained)
  for (const auto& learner : cfg.learners)
    for (size_t k = 0; k < cfg.bases.size(); ++k)
      for (int s = 1; s <= cfg.seeds; ++s) {
        const int i = static_cast<int>(out.runs.size());
        out.runs.push_back({learner, cfg.bases[k], static_cast<std::uint64_t>(s), {}, 0, 0});
        const bool shared = !pendulum_learner_uses_basis(learner) && k > 0;
        source.push_back(shared ? i - static_cast<int>(k) * cfg.seeds : i);
        if (!shared) jobs.push_back({-1, i, expected_cost(learner, cfg.bases[k])});
      }
  std::stable_sort(jobs.begin(), jobs.end(), [](const Job& a, const Job& b) { return a.cost > b.cost; });
  const auto config_for = [&](const std::string& learner, const std::string& basis, std::uint64_t seed) {
    PendulumExperimentConfig c = cfg.run;
    c.learner = learner, c.basis = basis, c.seed = seed, c.basis_seed = cfg.basis_seed;
    c.threads = 1, c.progress = false, c.evaluation = PendulumEvaluation::curve;
    return c;
  };
  std::vector<PendulumResult> results(out.runs.size());
  std::mutex bar_mutex;
  io::ProgressBar bar(static_cast<long>(jobs.size()), "compare_learners", cfg.progress);
  long done = 0;
  parallel_for_blocks(static_cast<int>(jobs.size()), cfg.threads, [&](int j) {
    const Job& job = jobs[static_cast<size_t>(j)];
    std::string what;
    if (job.oracle >= 0) {
      BasisOracle& o = out.oracles[static_cast<size_t>(job.oracle)];
      o.report = pendulum_oracle(config_for("fit", o.basis, cfg.basis_seed));
      what = "oracle " + o.basis;
    } else {
      const ComparisonRun& r = out.runs[static_cast<size_t>(job.run)];
      results[static_cast<size_t>(job.run)] = run_pendulum_experiment(config_for(r.learner, r.basis, r.seed));
      what = r.learner + " " + r.basis + " seed " + std::to_string(r.seed);
    }
    const std::lock_guard<std::mutex> lock(bar_mutex);
    bar.update(++done, "done: " + what);
  });
  bar.finish();
  for (size_t i = 0; i < out.runs.size(); ++i) {
    ComparisonRun& r = out.runs[i];
    const PendulumResult& res = results[static_cast<size_t>(source[i])];
    double oracle_loss = 0;
    for (const auto& o : out.oracles)
      if (o.basis == r.basis) oracle_loss = o.report.oracle_loss;
    for (const CurvePoint& p : res.curve)
      r.curve.push_back({p.epoch, p.data_seconds, p.loss, p.loss / oracle_loss - 1, p.R, p.R_total, p.mean_u2,
                         p.stabilized_fraction, p.converged_fraction});
    r.train_seconds = res.wall_seconds;
    r.env_steps = res.env_steps;
  }
  out.bands = comparison_bands(out.runs);
  out.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  out.cpu_seconds = static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
  return out;
}

double learner_comparison_run_memory_bytes(const LearnerComparisonConfig& cfg) {
  double largest = 0;
  for (const auto& learner : cfg.learners)
    for (const auto& basis : cfg.bases) {
      PendulumExperimentConfig c = cfg.run;
      c.learner = learner, c.basis = basis;
      largest = std::max(largest, pendulum_memory_bytes(c));
    }
  return largest;
}

}  // namespace minnorm::experiments
