// The paper's first example end to end: learn u = u_m + delta_u(x, theta) for the true double pendulum
// (masses and lengths 1) from transitions only, where u_m is the min-norm controller of the half-size
// model; then compare with the true min-norm controller u*, the model-only u_m and the oracle.
#pragma once

#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "minnorm/core/types.hpp"

namespace minnorm {

struct PendulumExperimentConfig {
  std::string learner = "fit";    // fit | pg (the paper's) | ars | sac
  std::string basis = "rbf";      // rbf | structured
  double dt = 0.05;               // control period of the data (s)
  int epochs = 200;
  int rollouts = 50;              // one-step rollouts per epoch
  int rbf = 500;                  // RBF centres (structured: rbf / 4 centres, same parameter count)
  double width = 1.5;             // RBF width in centre spacings
  double lambda = 10;             // see README: the gradient noise grows with lambda^2
  double noise = 0.3;             // probing noise std (N m)
  std::uint64_t seed = 1;
  // The RBF centres are drawn as for this training seed (default: seed itself), so runs with several
  // training seeds can share one basis, and with it one oracle (apps/compare_learners).
  std::optional<std::uint64_t> basis_seed;
  int substeps = 10;              // RK4 substeps per control period in the simulated plant
  int eval_states = 1000;         // for R, R_total, violation_fraction (fixed evaluation seed)
  int stabilize_states = 100;     // for stabilized_fraction
  int oracle_states = 10000;      // the oracle's fixed batch
  int test_states = 50000;        // independent batch on which losses and loss_gap are measured
  int curve_points = 20;          // learning-curve evaluations
  double eval_control_dt = 1e-4;  // closed-loop evaluation: controller updated every 0.1 ms
  double stabilize_T = 4.0;
  double pg_step = 0.03;
  double ars_step = 0.02, ars_nu = 0.02;
  double fit_probe = 0.5;         // fit: length of the probing steps (N m)
  double torque_limit = std::numeric_limits<double>::infinity();  // |u_j| <= limit (N m): plant saturates, controllers clipped
  double sac_scale = 10;          // SAC residual range (N m): u = u_m + scale * a, a in [-1, 1]^2
  int threads = 1;                // rollouts, solves and evaluations in parallel (results do not depend on it)
  bool progress = true;
  bool evaluate = true;           // false: train only (for benchmarks)
  bool final_evaluation = true;   // false: the learning curve only (no oracle, no closed-loop evaluation)
};

struct ControllerReport {
  double R = 0, R_total = 0, violation_fraction = 0, stabilized_fraction = 0;
};

struct CurvePoint {
  int epoch;
  double data_seconds, loss, R, R_total;
};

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
  long env_steps = 0;
  std::vector<CurvePoint> curve;
  VectorX theta;
  // For the CSV outputs.
  std::vector<Vector<4>> eval_states;
  std::vector<Vector<2>> u_hat, u_star, u_model;
  struct Trajectory {
    std::string controller;
    int start;
    std::vector<std::pair<double, Vector<4>>> xs;
  };
  std::vector<Trajectory> trajectories;
};

// What depends on the basis only (not on the learner or its training seed): the oracle, the exact
// minimizer of the data loss over the basis on its fixed batch, and the model-only u_m (theta = 0).
// Losses are on the same test batch as PendulumResult's (the same cfg gives the same batches).
struct PendulumOracleReport {
  double oracle_loss = 0, model_only_loss = 0;  // on the test batch
  double oracle_loss_oracle_batch = 0;
  ControllerReport oracle, model_only;          // R, R_total and violation_fraction (no closed loop)
  double oracle_kkt_violation = 0;
  int oracle_iterations = 0, num_params = 0;
  double wall_seconds = 0;
};

// The oracle for cfg.basis (and cfg.basis_seed, or cfg.seed); cfg.learner is not used.
PendulumOracleReport pendulum_oracle(const PendulumExperimentConfig& cfg);

// Trains with cfg.learner from transitions of the true pendulum, then (unless cfg.evaluate is false)
// evaluates against u*, u_m and the oracle. Compiled once in minnorm::experiments (src/experiments).
PendulumResult run_pendulum_experiment(const PendulumExperimentConfig& cfg);

}  // namespace minnorm
