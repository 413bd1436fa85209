// The pendulum experiment's driver (include/minnorm/experiments/pendulum_experiment.hpp): the learners,
// both bases and the evaluation are instantiated here once, not in every app and test that runs it.
#include "minnorm/experiments/pendulum_experiment.hpp"

#include <chrono>
#include <cmath>
#include <functional>
#include <memory>

#include "minnorm/control/min_norm_controller.hpp"
#include "minnorm/eval/controller_metrics.hpp"
#include "minnorm/io/progress.hpp"
#include "minnorm/learn/ars.hpp"
#include "minnorm/learn/local_model_fit.hpp"
#include "minnorm/learn/oracle.hpp"
#include "minnorm/learn/policy_gradient.hpp"
#include "minnorm/learn/sac.hpp"
#include "minnorm/learn/sac_train.hpp"
#include "minnorm/policy/rbf_policy.hpp"
#include "minnorm/policy/residual_policy.hpp"
#include "minnorm/policy/structured_basis.hpp"
#include "minnorm/systems/double_pendulum.hpp"
#include "minnorm/systems/double_pendulum_clf.hpp"
#include "minnorm/systems/pendulum_residual_env.hpp"
#include "minnorm/systems/simulated_plant.hpp"

namespace minnorm {

namespace detail {
namespace {  // this file's helpers
using PendulumModelCtrl = MinNormController<DoublePendulum, QuadraticClf<4>>;
using State = Vector<4>;

// Fixed evaluation sets, independent of the training seed.
struct PendulumBatches {
  std::vector<State> eval, stabilize, oracle, test;
};
PendulumBatches sample_batches(const PendulumExperimentConfig& cfg, const EllipsoidSampler<4>& region) {
  Rng eval_rng(20200421);
  PendulumBatches b;
  b.eval = region.sample(eval_rng, cfg.eval_states);
  b.stabilize = region.sample(eval_rng, cfg.stabilize_states);
  b.oracle = region.sample(eval_rng, cfg.oracle_states);
  // The expected loss E_x[...] is estimated on a large independent batch: the oracle's own batch
  // favours it (it fits that batch's sample), so gaps are measured here.
  b.test = region.sample(eval_rng, cfg.test_states);
  return b;
}

// Actuator limits belong to the plant: learners see saturated transitions, and every controller we
// report is clipped to the limit, so no learned action exceeds it.
SimulatedPlant<DoublePendulum> pendulum_plant(const PendulumExperimentConfig& cfg) {
  return SimulatedPlant<DoublePendulum>(DoublePendulum::truth(), cfg.dt, cfg.substeps, cfg.torque_limit);
}

// The oracle (exact minimizer of the data loss over the basis on the oracle batch) and the data losses
// of the oracle and of u_m (theta = 0) on the test batch.
struct OraclePart {
  OracleResult orc;
  double oracle_loss = 0, model_only_loss = 0;
};
template <class Policy>
OraclePart oracle_part(const PendulumExperimentConfig& cfg, const Policy& policy, const SimulatedPlant<DoublePendulum>& plant,
                       const QuadraticClf<4>& clf, const PendulumBatches& batches) {
  OracleConfig oc;
  oc.threads = cfg.threads;
  OraclePart o;
  o.orc = oracle_minimize(policy, plant, clf, batches.oracle, cfg.lambda, oc);
  o.oracle_loss = data_loss(policy, o.orc.theta, plant, clf, batches.test, cfg.lambda, cfg.threads);
  o.model_only_loss = data_loss(policy, VectorX::Zero(policy.num_params()), plant, clf, batches.test, cfg.lambda, cfg.threads);
  return o;
}

// R, R_total against u* and the fraction of states where the true CLF condition is violated.
template <class Ctrl>
ControllerReport open_loop_report(const Ctrl& ctrl, const PendulumModelCtrl& u_star_ctrl, const std::vector<State>& states) {
  ControllerReport r;
  const auto e = controller_errors(ctrl, [&](const State& x) { return u_star_ctrl.act(x); }, states);
  r.R = e.R, r.R_total = e.R_total;
  r.violation_fraction = violation_fraction(ctrl, [&](const State& x, const Vector<2>& u) { return u_star_ctrl.delta(x, u); }, states);
  return r;
}

template <class Policy>
PendulumOracleReport oracle_report(const PendulumExperimentConfig& cfg, const Policy& policy, const PendulumModelCtrl& u_star_ctrl,
                                   const EllipsoidSampler<4>& region, const QuadraticClf<4>& clf) {
  const auto t0 = std::chrono::steady_clock::now();
  const PendulumBatches batches = sample_batches(cfg, region);
  const auto plant = pendulum_plant(cfg);
  const OraclePart o = oracle_part(cfg, policy, plant, clf, batches);
  const double L = cfg.torque_limit;
  PendulumOracleReport r;
  r.oracle_loss = o.oracle_loss, r.model_only_loss = o.model_only_loss, r.oracle_loss_oracle_batch = o.orc.loss;
  r.oracle_kkt_violation = o.orc.kkt_violation, r.oracle_iterations = o.orc.outer_iterations;
  r.num_params = policy.num_params();
  r.oracle = open_loop_report([&](const State& x) -> Vector<2> { return policy.act(x, o.orc.theta).cwiseMax(-L).cwiseMin(L); },
                              u_star_ctrl, batches.eval);
  r.model_only = open_loop_report([&](const State& x) { return policy.base().act(x); }, u_star_ctrl, batches.eval);
  r.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

template <class Policy>
PendulumResult run_pendulum(const PendulumExperimentConfig& cfg, const Policy& policy, const PendulumModelCtrl& u_star_ctrl,
                            const EllipsoidSampler<4>& region, const QuadraticClf<4>& clf) {
  const auto plant = pendulum_plant(cfg);
  const double L = cfg.torque_limit;
  const auto clip = [L](const Vector<2>& u) -> Vector<2> { return u.cwiseMax(-L).cwiseMin(L); };
  const DoublePendulum truth = DoublePendulum::truth();
  PendulumResult res;
  res.num_params = policy.num_params();
  const PendulumBatches batches = sample_batches(cfg, region);
  res.eval_states = batches.eval;
  const std::vector<State>& stab_states = batches.stabilize;
  const std::vector<State>& oracle_states = batches.oracle;
  const std::vector<State>& test_states = batches.test;
  const auto u_star = [&](const State& x) { return u_star_ctrl.act(x); };

  Rng rng(cfg.seed);
  const auto t0 = std::chrono::steady_clock::now();
  std::function<void()> epoch;
  std::function<VectorX()> theta;
  std::function<long()> steps;
  // The learned controller; for pg and ars it is the policy at theta().
  std::function<Vector<2>(const State&)> learned_now;
  std::unique_ptr<PolicyGradient<Policy, SimulatedPlant<DoublePendulum>, QuadraticClf<4>>> pg;
  std::unique_ptr<Ars<Policy, SimulatedPlant<DoublePendulum>, QuadraticClf<4>>> ars;
  std::unique_ptr<LocalModelFit<Policy, SimulatedPlant<DoublePendulum>, QuadraticClf<4>>> fit;
  if (cfg.learner == "pg") {
    PolicyGradientConfig pc;
    pc.rollouts = cfg.rollouts, pc.noise = cfg.noise, pc.lambda = cfg.lambda, pc.step = cfg.pg_step;
    pc.threads = cfg.threads;
    pg = std::make_unique<PolicyGradient<Policy, SimulatedPlant<DoublePendulum>, QuadraticClf<4>>>(policy, plant, clf, region, pc, rng);
    epoch = [&] { pg->epoch(rng); };
    theta = [&] { return pg->theta(); };
    steps = [&] { return pg->env_steps(); };
  } else if (cfg.learner == "ars") {
    ArsConfig ac;
    ac.rollouts = cfg.rollouts, ac.lambda = cfg.lambda, ac.step = cfg.ars_step, ac.nu = cfg.ars_nu;
    ac.threads = cfg.threads;
    ars = std::make_unique<Ars<Policy, SimulatedPlant<DoublePendulum>, QuadraticClf<4>>>(policy, plant, clf, region, ac);
    epoch = [&] { ars->epoch(rng); };
    theta = [&] { return ars->theta(); };
    steps = [&] { return ars->env_steps(); };
  } else if (cfg.learner == "fit") {
    LocalModelFitConfig fc;
    fc.rollouts = cfg.rollouts, fc.probe = cfg.fit_probe, fc.lambda = cfg.lambda;
    fc.solver.threads = cfg.threads;
    fit = std::make_unique<LocalModelFit<Policy, SimulatedPlant<DoublePendulum>, QuadraticClf<4>>>(policy, plant, clf, region, fc, rng);
    epoch = [&] { fit->epoch(rng); };
    theta = [&] { return fit->theta(); };
    steps = [&] { return fit->env_steps(); };
  } else if (cfg.learner != "sac") {
    MINNORM_REQUIRE(false, "unknown learner '", cfg.learner, "' (expected fit, pg, ars or sac)");
  }
  // SAC on one-step episodes with the same data budget: epochs * rollouts env steps.
  learn::SacConfig sc;
  sc.obs_dim = 4, sc.act_dim = 2, sc.seed = derive_seed(cfg.seed, 2), sc.actor_output_scale = 1e-3;
  sc.warmup_steps = std::min<long>(1000, cfg.epochs * cfg.rollouts / 5);
  std::unique_ptr<learn::Sac<float>> sac;
  PendulumResidualEnv env(policy.base(), plant, clf, region, cfg.lambda, cfg.sac_scale);
  long sac_steps = 0;
  if (cfg.learner == "sac") {
    sac = std::make_unique<learn::Sac<float>>(sc);
    epoch = [&] {
      learn::train(*sac, env, cfg.rollouts, rng);
      sac_steps += cfg.rollouts;
    };
    theta = [&] { return VectorX::Zero(policy.num_params()); };
    steps = [&] { return sac_steps; };
    learned_now = [&](const State& x) {
      return clip(env.input(x, sac->act_deterministic(x).template cast<double>()));
    };
  } else {
    learned_now = [&](const State& x) -> Vector<2> { return clip(policy.act(x, theta())); };
  }
  // A controller that does not change while it is evaluated (pg/ars: theta fixed once).
  const auto frozen = [&](const VectorX& th) -> std::function<Vector<2>(const State&)> {
    if (cfg.learner == "sac") return learned_now;
    return [&policy, th, clip](const State& x) -> Vector<2> { return clip(policy.act(x, th)); };
  };
  // SAC's actor keeps workspaces, so its controller is evaluated on one thread.
  const int learned_threads = cfg.learner == "sac" ? 1 : cfg.threads;
  double eval_time = 0;
  io::ProgressBar bar(cfg.epochs, "train_pendulum " + cfg.learner, cfg.progress);
  const int every = std::max(1, cfg.epochs / std::max(1, cfg.curve_points));
  // The fit learner solves its problem at each curve point, so it gets fewer points, spaced by
  // doubling the data back from the end (cost ~ twice the final solve).
  const auto on_curve = [&](int e) {
    if (e == cfg.epochs) return true;
    if (cfg.learner != "fit") return e % every == 0;
    for (int k = 1, n = std::max(1, cfg.curve_points / 3); k <= n; ++k)
      if (e == cfg.epochs >> k) return true;
    return false;
  };
  for (int e = 1; e <= cfg.epochs; ++e) {
    epoch();
    if (cfg.evaluate && on_curve(e)) {
      const VectorX th = theta();  // training work (the fit learner solves here), not evaluation
      const auto te = std::chrono::steady_clock::now();
      const auto ctrl = frozen(th);
      const double loss = controller_data_loss(ctrl, plant, clf, test_states, cfg.lambda, learned_threads);
      const auto err = controller_errors(ctrl, u_star, res.eval_states);
      res.curve.push_back({e, steps() * cfg.dt, loss, err.R, err.R_total});
      eval_time += std::chrono::duration<double>(std::chrono::steady_clock::now() - te).count();
      char info[96];
      std::snprintf(info, sizeof info, "loss %.3f  R_total %.3f", loss, err.R_total);
      bar.update(e, info);
    }
  }
  bar.finish();
  res.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() - eval_time;
  res.theta = theta();
  res.env_steps = steps();
  res.data_seconds = res.env_steps * cfg.dt;
  if (!cfg.evaluate || !cfg.final_evaluation) return res;

  const auto te = std::chrono::steady_clock::now();
  const OraclePart op = oracle_part(cfg, policy, plant, clf, batches);
  const OracleResult& orc = op.orc;
  res.oracle_kkt_violation = orc.kkt_violation;
  res.oracle_iterations = orc.outer_iterations;
  const auto learned = frozen(res.theta);
  res.loss = controller_data_loss(learned, plant, clf, test_states, cfg.lambda, learned_threads);
  res.oracle_loss = op.oracle_loss;
  res.model_only_loss = op.model_only_loss;
  res.loss_gap = res.loss / res.oracle_loss - 1;
  res.loss_oracle_batch = controller_data_loss(learned, plant, clf, oracle_states, cfg.lambda, learned_threads);
  res.oracle_loss_oracle_batch = orc.loss;
  res.loss_gap_oracle_batch = res.loss_oracle_batch / res.oracle_loss_oracle_batch - 1;

  const auto oracle = [&](const State& x) { return clip(policy.act(x, orc.theta)); };
  const auto model = [&](const State& x) { return policy.base().act(x); };
  auto report = [&](const auto& ctrl, int threads) {
    ControllerReport r = open_loop_report(ctrl, u_star_ctrl, res.eval_states);
    r.stabilized_fraction = stabilized_fraction(truth, ctrl, clf, stab_states, cfg.stabilize_T, cfg.eval_control_dt, 0.1, threads);
    return r;
  };
  res.learned = report(learned, learned_threads);
  res.model_only = report(model, cfg.threads);
  res.oracle = report(oracle, cfg.threads);
  res.true_min_norm = report(u_star, cfg.threads);
  for (const auto& x : test_states) res.max_abs_learned_input = std::max(res.max_abs_learned_input, learned(x).cwiseAbs().maxCoeff());
  for (const auto& x : res.eval_states) {
    res.u_hat.push_back(learned(x));
    res.max_abs_learned_input = std::max(res.max_abs_learned_input, res.u_hat.back().cwiseAbs().maxCoeff());
    res.u_star.push_back(u_star(x));
    res.u_model.push_back(model(x));
  }
  // Trajectories from four initial states on the boundary region of W^c (like the paper's figure).
  const State starts[4] = {State(0.6, -0.4, 0.0, 0.0), State(-0.5, 0.8, 0.0, 0.0), State(0.3, 0.3, -0.6, 0.2),
                           State(-0.7, 0.2, 0.5, -0.5)};
  const int rec = std::max(1, static_cast<int>(std::round(0.01 / cfg.eval_control_dt)));
  for (int s = 0; s < 4; ++s) {
    res.trajectories.push_back({"learned", s, simulate_closed_loop(truth, learned, starts[s], 5.0, cfg.eval_control_dt, rec)});
    res.trajectories.push_back({"true_min_norm", s, simulate_closed_loop(truth, u_star, starts[s], 5.0, cfg.eval_control_dt, rec)});
    res.trajectories.push_back({"model_only", s, simulate_closed_loop(truth, model, starts[s], 5.0, cfg.eval_control_dt, rec)});
  }
  res.eval_seconds = eval_time + std::chrono::duration<double>(std::chrono::steady_clock::now() - te).count();
  return res;
}

// Builds the CLF, u_m, u* and cfg.basis's residual policy, and returns f(policy, u*, region, clf).
template <class F>
auto with_pendulum_policy(const PendulumExperimentConfig& cfg, F&& f) {
  MINNORM_REQUIRE(cfg.basis == "rbf" || cfg.basis == "structured", "unknown basis '", cfg.basis, "'");
  const QuadraticClf<4> clf = double_pendulum_clf();
  const EllipsoidSampler<4> region(clf.P(), clf.level());
  MINNORM_REQUIRE(cfg.torque_limit > 0, "torque_limit is ", cfg.torque_limit, ", expected > 0");
  // Under a torque limit, u_m and the reference u* are the bounded min-norm controllers (exact box solver).
  const auto min_norm = [&](const DoublePendulum& sys) {
    if (!std::isfinite(cfg.torque_limit)) return PendulumModelCtrl(sys, clf);
    const Vector<2> hi = Vector<2>::Constant(cfg.torque_limit);
    return PendulumModelCtrl(sys, clf, -hi, hi);
  };
  const PendulumModelCtrl u_m = min_norm(DoublePendulum::half_model());
  const PendulumModelCtrl u_star = min_norm(DoublePendulum::truth());
  // The basis's centres come from the seed too, but from their own stream.
  const std::uint64_t centres_seed = derive_seed(cfg.basis_seed.value_or(cfg.seed), 1);
  if (cfg.basis == "rbf") {
    RbfBasis<4> basis(region, cfg.rbf, cfg.width, centres_seed);
    const ResidualPolicy policy(u_m, RbfPolicy<4, 2>(std::move(basis)));
    return f(policy, u_star, region, clf);
  }
  MINNORM_REQUIRE(cfg.rbf >= 4, "structured basis needs rbf >= 4, got ", cfg.rbf);
  RbfBasis<4> basis(region, cfg.rbf / 4, cfg.width, centres_seed);
  const ResidualPolicy policy(u_m, RbfPolicy<4, 2, MinNormStructure<PendulumModelCtrl>>(
                                       std::move(basis), MinNormStructure<PendulumModelCtrl>{u_m}));
  return f(policy, u_star, region, clf);
}
}  // namespace
}  // namespace detail

PendulumResult run_pendulum_experiment(const PendulumExperimentConfig& cfg) {
  return detail::with_pendulum_policy(cfg, [&](const auto& policy, const auto& u_star, const auto& region, const auto& clf) {
    return detail::run_pendulum(cfg, policy, u_star, region, clf);
  });
}

PendulumOracleReport pendulum_oracle(const PendulumExperimentConfig& cfg) {
  return detail::with_pendulum_policy(cfg, [&](const auto& policy, const auto& u_star, const auto& region, const auto& clf) {
    return detail::oracle_report(cfg, policy, u_star, region, clf);
  });
}

}  // namespace minnorm
