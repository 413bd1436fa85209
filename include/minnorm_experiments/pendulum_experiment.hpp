// The paper's first example end to end: learn u = u_m + delta_u(x, theta) for the true double pendulum (masses and
// lengths 1) from transitions only, where u_m is the min-norm controller of the half-size model; then compare with
// the true min-norm controller u*, the model-only u_m and the oracle, in open loop (R, R_total, CLF violations) and
// in closed loop from many starts (stabilized: V(4 s) < 0.1 V(x0); converged: V(10 s) < 1e-3 V(x0); control
// updated every 0.1 ms). Compiled once in minnorm::experiments (src/experiments).
#pragma once

#include <array>
#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "minnorm/clf/quadratic_clf.hpp"
#include "minnorm/control/min_norm_controller.hpp"
#include "minnorm/core/types.hpp"
#include "minnorm/learn/ars.hpp"
#include "minnorm/learn/clf_terms_fit.hpp"
#include "minnorm/learn/local_model_fit.hpp"
#include "minnorm/learn/policy_gradient.hpp"
#include "minnorm/learn/sac_learner.hpp"
#include "minnorm/policy/rbf_policy.hpp"
#include "minnorm/policy/residual_policy.hpp"
#include "minnorm/systems/double_pendulum.hpp"
#include "minnorm/systems/simulated_plant.hpp"

namespace minnorm::experiments {

// The learners the pendulum experiment (and compare_learners) can run, by name: adding one is its header and an
// entry here (its configuration, the CLI's choices and the comparison follow). Each is a template over the problem.
template <template <class> class... Ls>
struct LearnerList {};
using PendulumLearners = LearnerList<ClfTermsFit, LocalModelFit, PolicyGradient, Ars, SacLearner>;

// The pendulum's learning problem with plain RBFs (the structured basis changes the policy, not any Config).
using PendulumRbfProblem =
    PenaltyProblem<ResidualPolicy<MinNormController<DoublePendulum, QuadraticClf<4>>, RbfPolicy<4, 2>>,
                   SimulatedPlant<DoublePendulum>, QuadraticClf<4>>;
template <class Problem, class List>
struct LearnerConfigs;
template <class Problem, template <class> class... Ls>
struct LearnerConfigs<Problem, LearnerList<Ls...>> {
  using type = std::tuple<typename Ls<Problem>::Config...>;
};
// One configuration per listed learner.
using PendulumLearnerConfigs = LearnerConfigs<PendulumRbfProblem, PendulumLearners>::type;
std::vector<std::string> pendulum_learner_names();
// Whether the learner's answer depends on the basis (SAC's MLP residual does not).
bool pendulum_learner_uses_basis(const std::string& learner);

enum class PendulumEvaluation {
  full,   // learning curve, oracle, open- and closed-loop metrics, trajectories
  curve,  // the learning curve only
  none,   // train only (benchmarks)
};

// An inclusive range of a setting.
template <class T>
struct SettingRange {
  T lo, hi;
  constexpr bool contains(T v) const { return v >= lo && v <= hi; }  // false for NaN
};
// The ranges train_pendulum's (and compare_learners') flags accept. A saved controller file outside them is
// refused by its loader (experiments/pendulum_controller_file.hpp), so a re-evaluation runs only what a
// training run could have.
struct PendulumRanges {
  static constexpr SettingRange<double> dt{1e-4, 1.0}, width{1e-3, 100.0}, lambda{1e-6, 1e8};
  static constexpr SettingRange<double> theta_ridge{0.0, 1.0}, torque_limit{1e-6, 1e9};
  static constexpr SettingRange<double> terms_width{1e-3, 100.0}, margin{0.0, 100.0};
  static constexpr SettingRange<int> epochs{1, 1000000}, rollouts{2, 1000000};
  static constexpr SettingRange<int> centres{1, 20000}, terms_centres{1, 512};
  static constexpr SettingRange<int> eval_states{10, 1000000}, stabilize_states{1, 100000};
};

struct PendulumExperimentConfig {
  // Defaults chosen from measurements (docs/measurements.md, "Defaults, and why"): the structured basis (RBFs times the
  // components of u_m and b_m' / ||b_m||^2) at dt 1 ms and lambda 1e4 stabilizes; plain RBFs at dt 0.05 and
  // lambda 10 (the paper's setup, preset "paper") do not.
  std::string learner = "terms";     // a name of PendulumLearners
  std::string basis = "structured";  // rbf | structured
  double dt = 0.001;                 // control period of the data (s)
  int epochs = 1200;                 // 1200 x 50 one-step transitions = 60 s of data at dt 1 ms
  int rollouts = 50;                 // one-step rollouts per epoch
  int centres = 64;                  // RBF centres (parameters: 2 per centre for rbf, 8 for structured)
  double width = 1.5;                // RBF width in centre spacings
  double lambda = 1e4;
  // Ridge on theta in the fit learner's objective and the oracle's (relative to mean diag E[Phi' Phi]): with
  // hundreds of parameters and a large lambda the exact minimizer overfits its states; 1e-5 cut the test loss 10%.
  double theta_ridge = 1e-5;
  std::uint64_t seed = 1;
  // The RBF centres are drawn as for this training seed (default: seed itself), so runs with several training
  // seeds can share one basis, and with it one oracle (apps/compare_learners).
  std::optional<std::uint64_t> basis_seed;
  int substeps = 10;               // RK4 substeps per control period in the simulated plant
  int eval_states = 1000;          // for R, R_total, violation_fraction (fixed evaluation seed)
  int stabilize_states = 200;      // closed-loop starts
  int oracle_states = 20000;       // the oracle's fixed batch (as many states as the fit learner probes)
  int test_states = 50000;         // independent batch on which losses and loss_gap are measured
  int curve_points = 20;           // learning-curve evaluations (the fit learner: a few, by doubling)
  bool curve_by_doubling = false;  // every learner's curve at 1/8, 1/4, 1/2 and all of the data (comparisons)
  // Closed loop at each curve point from the first this-many closed-loop starts (0: none; it costs a simulation of
  // converge_T per start); mean ||u||^2 is measured at each point whatever this is.
  int curve_closed_loop_starts = 0;
  double eval_control_dt = 1e-4;  // closed loop: controller updated every 0.1 ms
  double stabilize_T = 4.0, stabilize_ratio = 0.1;
  double converge_T = 10.0, converge_ratio = 1e-3;
  double torque_limit =
      std::numeric_limits<double>::infinity();  // |u_j| <= limit: plant saturates, controllers clipped
  // Normal noise of this std on every coordinate of the next state the learners measure (rad, rad/s); the
  // evaluation's own transitions (test losses, oracle) stay exact.
  double measurement_noise = 0;
  int threads = 2;  // rollouts, solves and evaluations (results do not depend on it)
  bool progress = true;
  PendulumEvaluation evaluation = PendulumEvaluation::full;
  PendulumLearnerConfigs learners{};  // per-learner settings (rollouts and threads are set from above)
};

// The paper's setup (section IV-A as we read it): 500 plain RBFs, dt 0.05, lambda 10, policy gradient, 500 s of data.
PendulumExperimentConfig pendulum_paper_preset();

struct ControllerReport {
  double R = 0, R_total = 0, violation_fraction = 0, stabilized_fraction = 0, converged_fraction = 0;
  // Over the evaluation states: mean ||u||^2, and the mean CLF excess of the true plant E[max(0, Vdot + sigma)] /
  // E[sigma] (a controller that meets the condition with equality violates "Vdot + sigma <= 1e-9" on about half of
  // its states by rounding; the excess says by how much).
  double mean_u2 = 0, mean_excess = 0;
};

struct CurvePoint {
  int epoch;
  double data_seconds, loss, R, R_total;
  double mean_u2 = 0;
  double stabilized_fraction = -1, converged_fraction = -1;  // -1: not measured (curve_closed_loop_starts 0)
};

struct PendulumTrajectory {
  std::string controller;
  int start;
  std::vector<std::pair<double, Vector<4>>> xs;
};

// The four starts of the paper's Fig. 2b (near the boundary of W^c), for trajectories.
std::array<Vector<4>, 4> pendulum_figure_starts();

struct PendulumControllerFile;

struct PendulumResult {
  ControllerReport learned, model_only, oracle, true_min_norm;
  // Data losses on the test batch (estimates of the expected loss the learners minimize).
  double loss = 0, oracle_loss = 0, loss_gap = 0, model_only_loss = 0;
  // The same on the oracle's own batch, which it fits (so there the gap is biased against the learner).
  double loss_oracle_batch = 0, oracle_loss_oracle_batch = 0, loss_gap_oracle_batch = 0;
  double max_abs_learned_input = 0;  // over the evaluation and test states (<= torque_limit by construction)
  double oracle_kkt_violation = 0;
  int oracle_iterations = 0, num_params = 0;
  double data_seconds = 0, wall_seconds = 0, eval_seconds = 0;
  // Where the evaluation's time went (s).
  double oracle_seconds = 0, closed_loop_seconds = 0;
  long env_steps = 0;
  std::vector<CurvePoint> curve;
  VectorX theta;  // linear learners (empty for SAC)
  // Largest |q_learned(t) - q_u*(t)| over t <= 5 s and both joints, from each figure start (rad).
  std::array<double, 4> figure_max_q_deviation{};
  // The learned controller as a file's contents (linear learners and terms; the metrics filled by the evaluation).
  std::shared_ptr<PendulumControllerFile> controller;
  // False for a saved controller re-evaluated: its training-only settings (epochs, rollouts, noise) are not known.
  bool trained = true;
  // For the CSV outputs.
  std::vector<Vector<4>> eval_states;
  std::vector<Vector<2>> u_hat, u_star, u_model;
  std::vector<PendulumTrajectory> trajectories;
};

// What depends on the basis only (not on the learner or its training seed): the oracle, the exact minimizer of the
// data loss over the basis on its fixed batch, and the model-only u_m (theta = 0). Losses are on the same test batch
// as PendulumResult's (the same cfg gives the same batches).
struct PendulumOracleReport {
  double oracle_loss = 0, model_only_loss = 0;  // on the test batch
  double oracle_loss_oracle_batch = 0;
  ControllerReport oracle, model_only;  // R, R_total and violation_fraction (no closed loop)
  ControllerReport true_min_norm;       // u* itself: its mean ||u||^2 and excess (R = 0)
  double oracle_kkt_violation = 0;
  int oracle_iterations = 0, num_params = 0;
  double wall_seconds = 0;
};

// The oracle for cfg.basis (and cfg.basis_seed, or cfg.seed); cfg.learner is not used.
PendulumOracleReport pendulum_oracle(const PendulumExperimentConfig& cfg);

// Trains with cfg.learner from transitions of the true pendulum, then evaluates as cfg.evaluation says.
PendulumResult run_pendulum_experiment(const PendulumExperimentConfig& cfg);

// Bytes the run's largest allocations take, about (an upper bound from cfg alone, to refuse a run up front):
// the oracle's exact solve on its batch, the learner's own (fit: every probed state; pg: every iterate) and
// the evaluation batches.
double pendulum_memory_bytes(const PendulumExperimentConfig& cfg);

// A learned linear controller: everything needed to rebuild u = u_m + delta_u(x, theta) exactly (basis kind, RBF
// centres and width, the whitening of W^c, the structured multipliers' floor, theta, the CLF, the model's and the
// plant's parameters) and the problem it was learned for (dt, lambda, torque limit, substeps), plus the saved run's
// metrics, so a reload can show that it reproduces them. Saved and loaded by experiments/pendulum_controller_file.hpp.
struct PendulumControllerFile {
  static constexpr const char* format = "minnorm pendulum controller";
  static constexpr int version = 2;  // 2 added `controller` and `terms`; version 1 files are read as "policy"

  // "policy": u = u_m + delta_u(x, theta). "clf_terms": the min-norm law of the learned CLF terms
  // (learn/clf_terms_fit.hpp), with its parameters in `terms`; theta is then all zeros (the basis fields still
  // describe the run's policy basis, on which the oracle is computed).
  std::string controller = "policy";
  struct Terms {                                       // clf/mechanical_clf_terms.hpp
    Eigen::Matrix<double, Eigen::Dynamic, 2> centres;  // RBF centres over q (rad), one per row
    double width = 0;                                  // rad
    VectorX theta;
    double margin = 0;
  } terms;

  std::string basis;                                 // rbf | structured
  Eigen::Matrix<double, Eigen::Dynamic, 4> centres;  // whitened coordinates, one per row
  double width = 0;                                  // in whitened units
  double width_spacings = 0;                         // as configured
  Matrix<4, 4> whitening = Matrix<4, 4>::Zero();
  double structure_floor = 0;  // structured basis: b' / (||b||^2 + floor)
  VectorX theta;
  Matrix<4, 4> P = Matrix<4, 4>::Zero(), S = Matrix<4, 4>::Zero();
  double level = 0;  // c of W^c
  DoublePendulumParams model, plant;
  double dt = 0, lambda = 0, torque_limit = 0;  // torque_limit: +inf for none
  double theta_ridge = 0;
  int substeps = 0;
  // Provenance and the saved run's metrics.
  std::string learner;
  std::uint64_t seed = 0;
  long env_steps = 0;
  ControllerReport metrics;
  int eval_states = 0, stabilize_states = 0;
};

// The settings of the run that saved `file` (basis, centres, width, dt, lambda, torque limit, ridge, substeps, learner,
// seed, evaluation states), with `evaluation`'s for the rest (oracle and test batches, threads, progress).
PendulumExperimentConfig pendulum_config_of(const PendulumControllerFile& file,
                                            const PendulumExperimentConfig& evaluation);

// Re-evaluates a saved controller exactly as the run that saved it (cfg: the evaluation settings, which must
// match the file's problem: basis, centres, width, dt, lambda, torque limit; the learner is not run).
PendulumResult evaluate_pendulum_controller(const PendulumControllerFile& file, const PendulumExperimentConfig& cfg);

}  // namespace minnorm::experiments
