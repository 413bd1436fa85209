// The learners side by side: policy gradient, ARS and SAC (and the fit learner) on the
// double pendulum of run_pendulum_experiment, with the same data budget (epochs x rollouts one-step
// transitions), several training seeds and both bases. Each run records its learning curve: R, R_total
// against u* on the fixed evaluation states, and the data loss on the fixed test batch, from which
//   loss_gap = loss / oracle_loss - 1,
// with oracle_loss the oracle's loss on the same test batch. The RBF centres are drawn once (basis_seed)
// and shared by every training seed, so the oracle depends on the basis only and is computed once per
// basis. SAC's residual is an MLP that does not use the basis, so its runs are trained once and shared by
// both bases (only the oracle in its gap differs). Runs are independent jobs on `threads` threads (each run
// single-threaded inside), so the
// numbers do not depend on the thread count. Compiled in minnorm::experiments.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "minnorm_experiments/pendulum_experiment.hpp"

namespace minnorm::experiments {

struct LearnerComparisonConfig {
  // Everything but learner, basis, seed and basis_seed (set per run); its threads and progress are not used.
  PendulumExperimentConfig run{};
  std::vector<std::string> learners = pendulum_learner_names();
  std::vector<std::string> bases{"rbf", "structured"};
  int seeds = 3;                 // training seeds 1 .. seeds
  std::uint64_t basis_seed = 1;  // the centres of train_pendulum --seed 1 (so its oracle)
  int threads = 1;               // runs in parallel
  bool progress = true;
};

struct ComparisonPoint {
  int epoch = 0;
  double data_seconds = 0, loss = 0, loss_gap = 0, R = 0, R_total = 0;
  double mean_u2 = 0, stabilized_fraction = -1, converged_fraction = -1;  // -1: not measured
};

struct ComparisonRun {
  std::string learner, basis;
  std::uint64_t seed = 0;
  std::vector<ComparisonPoint> curve;
  double train_seconds = 0;  // training alone (curve evaluations excluded)
  long env_steps = 0;
};

// Median, smallest and largest value over the seeds at each curve point of one learner and basis.
struct SeedSpread {
  std::vector<double> median, min, max;
};
struct ComparisonBand {
  std::string learner, basis;
  int seeds = 0;
  std::vector<double> data_seconds;
  SeedSpread R, R_total, loss_gap, mean_u2, stabilized, converged;
  double median_train_seconds = 0;
};

struct BasisOracle {
  std::string basis;
  PendulumOracleReport report;
};

struct LearnerComparison {
  std::vector<BasisOracle> oracles;   // one per basis, in cfg.bases order
  std::vector<ComparisonRun> runs;    // learner-major, then basis, then seed
  std::vector<ComparisonBand> bands;  // one per learner and basis
  double wall_seconds = 0, cpu_seconds = 0;
};

LearnerComparison compare_learners(const LearnerComparisonConfig& cfg);

// Bytes the comparison's largest run takes, about (pendulum_memory_bytes); cfg.threads runs go in parallel.
double learner_comparison_run_memory_bytes(const LearnerComparisonConfig& cfg);

// The bands of runs grouped by learner and basis (curves of one group must have the same epochs).
std::vector<ComparisonBand> comparison_bands(const std::vector<ComparisonRun>& runs);

}  // namespace minnorm::experiments
