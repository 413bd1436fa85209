// The pendulum experiment's driver (include/minnorm_experiments/pendulum_experiment.hpp): the learners of
// PendulumLearners, both bases and the evaluation are instantiated here once, not in every app and test.
#include "minnorm_experiments/pendulum_experiment.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>

#include "minnorm/control/min_norm_controller.hpp"
#include "minnorm/eval/controller_metrics.hpp"
#include "minnorm_experiments/pendulum_controller_file.hpp"
#include "minnorm/io/progress.hpp"
#include "minnorm/learn/oracle.hpp"
#include "minnorm/policy/rbf_policy.hpp"
#include "minnorm/policy/residual_policy.hpp"
#include "minnorm/policy/structured_basis.hpp"
#include "minnorm/systems/double_pendulum.hpp"
#include "minnorm/systems/double_pendulum_clf.hpp"
#include "minnorm/systems/simulated_plant.hpp"

namespace minnorm {

namespace {

using State = Vector<4>;
using Input = Vector<2>;
using ModelCtrl = MinNormController<DoublePendulum, QuadraticClf<4>>;
using Plant = SimulatedPlant<DoublePendulum>;
using Clock = std::chrono::steady_clock;
double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// The actuator box |u_j| <= L (L = infinity: none): every learned or reference input is clipped by this one map.
Input clip_to(double L, const Input& u) { return u.cwiseMax(-L).cwiseMin(L); }

// ---- Learners by name -------------------------------------------------------------------------------------

template <class Problem, class F, template <class> class... Ls>
bool dispatch(LearnerList<Ls...>, const std::string& name, F&& f) {
  bool found = false;
  const auto one = [&]<template <class> class L>() {
    using Learner_ = L<Problem>;
    static_assert(Learner<Learner_>, "every entry of PendulumLearners must model Learner");
    if (!found && name == Learner_::name) found = true, f.template operator()<Learner_>();
  };
  (one.template operator()<Ls>(), ...);
  return found;
}

template <template <class> class... Ls>
std::vector<std::string> names(LearnerList<Ls...>) {
  return {std::string(Ls<PendulumRbfProblem>::name)...};
}
// A learner whose answer does not depend on the basis says so (LearnerTraits, learn/learner.hpp).
template <template <class> class... Ls>
bool uses_basis_by_name(LearnerList<Ls...>, const std::string& name) {
  bool uses = true;
  ((name == Ls<PendulumRbfProblem>::name ? (uses = LearnerTraits<Ls<PendulumRbfProblem>>::uses_basis) : false), ...);
  return uses;
}

// The learner's own settings from the experiment's: rollouts, threads and seeds where the learner has them.
template <class Config>
Config learner_config(const PendulumExperimentConfig& cfg) {
  Config c = std::get<Config>(cfg.learners);
  if constexpr (requires { c.rollouts; }) c.rollouts = cfg.rollouts;
  if constexpr (requires { c.threads; }) c.threads = cfg.threads;
  if constexpr (requires { c.solver.threads; }) c.solver.threads = cfg.threads;
  if constexpr (requires { c.theta_ridge; }) c.theta_ridge = cfg.theta_ridge;
  if constexpr (requires { c.input_limit; }) c.input_limit = cfg.torque_limit;
  if constexpr (requires { c.sac.seed; }) {
    c.sac.seed = derive_seed(cfg.seed, 2);
    c.sac.actor_output_scale = 1e-3;
    c.sac.warmup_steps = std::min<long>(1000, static_cast<long>(cfg.epochs) * cfg.rollouts / 5);
  }
  return c;
}

// ---- The fixed batches and the problem ----------------------------------------------------------------------

// Fixed evaluation sets, independent of the training seed.
struct Batches {
  std::vector<State> eval, stabilize, oracle, test;
};
Batches sample_batches(const PendulumExperimentConfig& cfg, const EllipsoidSampler<4>& region) {
  Rng eval_rng(20200421);
  Batches b;
  b.eval = region.sample(eval_rng, cfg.eval_states);
  b.stabilize = region.sample(eval_rng, cfg.stabilize_states);
  b.oracle = region.sample(eval_rng, cfg.oracle_states);
  // The expected loss is estimated on a large independent batch: the oracle's own batch favours it.
  b.test = region.sample(eval_rng, cfg.test_states);
  return b;
}

// Everything but the policy: CLF, region, u_m (model), u* (truth), the plant.
struct Setup {
  QuadraticClf<4> clf;
  EllipsoidSampler<4> region;
  ModelCtrl u_m, u_star;
  Plant plant;
  DoublePendulum truth;
};
Setup make_setup(const PendulumExperimentConfig& cfg, const DoublePendulum& model = DoublePendulum::half_model(),
                 const DoublePendulum& truth = DoublePendulum::truth()) {
  MINNORM_REQUIRE(cfg.torque_limit > 0, "torque_limit is ", cfg.torque_limit, ", expected > 0");
  const QuadraticClf<4> clf = double_pendulum_clf();
  // Under a torque limit, u_m and the reference u* are the bounded min-norm controllers (exact box solver).
  const auto min_norm = [&](const DoublePendulum& sys) {
    if (!std::isfinite(cfg.torque_limit)) return ModelCtrl(sys, clf);
    const Input hi = Input::Constant(cfg.torque_limit);
    return ModelCtrl(sys, clf, -hi, hi);
  };
  // Actuator limits belong to the plant: learners see saturated transitions.
  return {clf, EllipsoidSampler<4>(clf.P(), clf.level()), min_norm(model), min_norm(truth),
          Plant(truth, cfg.dt, cfg.substeps, cfg.torque_limit), truth};
}

using RbfResidual = PendulumRbfProblem::Policy;
using StructuredResidual = ResidualPolicy<ModelCtrl, RbfPolicy<4, 2, MinNormStructure<ModelCtrl>>>;

// Builds cfg.basis's residual policy (centres from the seed, or those of a saved file) and calls f(policy).
template <class F>
auto with_policy(const PendulumExperimentConfig& cfg, const Setup& s, const PendulumControllerFile* file, F&& f) {
  MINNORM_REQUIRE(cfg.basis == "rbf" || cfg.basis == "structured", "unknown basis '", cfg.basis,
                  "' (expected rbf or structured)");
  MINNORM_REQUIRE(cfg.centres >= 1, "centres is ", cfg.centres, ", expected >= 1");
  // The centres come from the seed, but from their own stream.
  const auto basis = [&] {
    if (file) return RbfBasis<4>(file->whitening, file->centres, file->width);
    return RbfBasis<4>(s.region, cfg.centres, cfg.width, derive_seed(cfg.basis_seed.value_or(cfg.seed), 1));
  };
  if (cfg.basis == "rbf") return f(RbfResidual(s.u_m, RbfPolicy<4, 2>(basis())));
  MinNormStructure<ModelCtrl> m{s.u_m};
  if (file) m.floor = file->structure_floor;
  return f(StructuredResidual(s.u_m, RbfPolicy<4, 2, MinNormStructure<ModelCtrl>>(basis(), m)));
}

// ---- Evaluation ------------------------------------------------------------------------------------------------

template <class Ctrl>
ControllerReport open_loop_report(const Ctrl& ctrl, const ModelCtrl& u_star, const std::vector<State>& states) {
  ControllerReport r;
  const auto e = controller_errors(ctrl, [&](const State& x) { return u_star.act(x); }, states);
  r.R = e.R, r.R_total = e.R_total;
  r.violation_fraction =
      violation_fraction(ctrl, [&](const State& x, const Input& u) { return u_star.delta(x, u); }, states);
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

// Everything after training, for any learned controller (clipped to the torque limit); theta is the oracle's start
// and what the learned controller's comparisons are made against.
template <class Policy, class Learned>
void evaluate(const PendulumExperimentConfig& cfg, const Setup& s, const Policy& policy, const Batches& batches,
              const Learned& learned, PendulumResult& res) {
  const double L = cfg.torque_limit;
  const auto clip = [L](const Input& u) { return clip_to(L, u); };
  const Progress pr{cfg.progress};
  // The oracle: the exact minimizer of the data loss over the basis on its batch, transitions from the true plant.
  auto t = Clock::now();
  PenaltySolverConfig oc;
  oc.threads = cfg.threads;
  const PenaltySolution orc = oracle_minimize(policy, s.plant, s.clf, batches.oracle, cfg.lambda, oc, cfg.theta_ridge);
  res.oracle_kkt_violation = orc.kkt_violation;
  res.oracle_iterations = orc.newton_iterations;
  res.oracle_seconds = since(t);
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
  pr.stage("test losses and open-loop metrics", since(t));

  t = Clock::now();
  closed_loop_report(cfg, s, learned, batches.stabilize, true, res.learned);
  closed_loop_report(cfg, s, oracle, batches.stabilize, true, res.oracle);
  closed_loop_report(cfg, s, u_star, batches.stabilize, true, res.true_min_norm);
  closed_loop_report(cfg, s, model, batches.stabilize, false, res.model_only);
  res.closed_loop_seconds = since(t);
  pr.stage("closed loop from every start (0.1 ms updates)", res.closed_loop_seconds);

  for (const auto& x : batches.test) res.max_abs_learned_input = std::max(res.max_abs_learned_input, learned(x).cwiseAbs().maxCoeff());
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
    res.figure_max_q_deviation[k] = a.size() == b.size() && std::isfinite(dev) ? dev : std::numeric_limits<double>::infinity();
    const auto keep = [&](const std::vector<std::pair<double, State>>& tr) {
      std::vector<std::pair<double, State>> out;
      for (size_t i = 0; i < tr.size(); i += rec) out.push_back(tr[i]);
      return out;
    };
    res.trajectories.push_back({"learned", k, keep(a)});
    res.trajectories.push_back({"true_min_norm", k, keep(b)});
    res.trajectories.push_back({"model_only", k, simulate_closed_loop(s.truth, model, starts[k], 5.0, cfg.eval_control_dt, rec)});
  }
}

// The learned linear controller as a file's contents (its metrics are filled after the evaluation).
template <class Policy>
std::shared_ptr<PendulumControllerFile> controller_file(const PendulumExperimentConfig& cfg, const Setup& s,
                                                        const Policy& policy, const VectorX& theta, long env_steps) {
  auto f = std::make_shared<PendulumControllerFile>();
  const auto& learned = policy.learned();
  f->basis = cfg.basis;
  f->centres = learned.basis().centres();
  f->width = learned.basis().width();
  f->width_spacings = cfg.width;
  f->whitening = learned.basis().whitening();
  if constexpr (requires { learned.multipliers().floor; }) f->structure_floor = learned.multipliers().floor;
  f->theta = theta;
  f->P = s.clf.P(), f->S = s.clf.S(), f->level = s.clf.level();
  f->model = s.u_m.system().params(), f->plant = s.truth.params();
  f->dt = cfg.dt, f->lambda = cfg.lambda, f->torque_limit = cfg.torque_limit, f->substeps = cfg.substeps;
  f->theta_ridge = cfg.theta_ridge;
  f->learner = cfg.learner, f->seed = cfg.seed, f->env_steps = env_steps;
  f->eval_states = cfg.eval_states, f->stabilize_states = cfg.stabilize_states;
  return f;
}

// The terms controller's parameters as a file's record, and back.
PendulumControllerFile::Terms terms_record(const ClfTermsController<ModelCtrl>& c) {
  PendulumControllerFile::Terms t;
  t.centres = c.terms().q_rbf().centres(), t.width = c.terms().q_rbf().width();
  t.theta = c.theta(), t.margin = c.margin();
  return t;
}
ClfTermsController<ModelCtrl> terms_controller(const PendulumControllerFile& f, const ModelCtrl& u_m) {
  const auto& t = f.terms;
  auto terms = std::make_shared<const MechanicalClfTerms<4>>(RbfBasis<2>(Matrix<2, 2>::Identity(), t.centres, t.width));
  return {u_m, std::move(terms), t.theta, f.torque_limit, t.margin};
}

// ---- Training ----------------------------------------------------------------------------------------------

template <class L, class Policy>
PendulumResult train_and_evaluate(const PendulumExperimentConfig& cfg, const Setup& s, const Policy& policy) {
  using Problem = typename L::Problem;
  const double L_ = cfg.torque_limit;
  const auto clip = [L_](const Input& u) { return clip_to(L_, u); };
  PendulumResult res;
  res.num_params = policy.num_params();
  const Batches batches = sample_batches(cfg, s.region);
  Rng rng(cfg.seed);
  const auto t0 = Clock::now();
  MINNORM_REQUIRE(cfg.measurement_noise >= 0 && std::isfinite(cfg.measurement_noise), "measurement_noise is ",
                  cfg.measurement_noise, ", expected finite and >= 0");
  const Plant measured = s.plant.with_measurement_noise(cfg.measurement_noise, derive_seed(cfg.seed, 3));
  L learner(Problem{policy, measured, s.clf, s.region, cfg.lambda}, learner_config<typename L::Config>(cfg), rng);
  // Learning-curve points: every `every` epochs; a learner whose answer costs a solve (`solves_on_demand`) gets a
  // few, spaced by doubling the data back from the end (about one extra final solve in all).
  const int every = std::max(1, cfg.epochs / std::max(1, cfg.curve_points));
  constexpr bool solves_per_point = LearnerTraits<L>::solves_on_demand;  // by value: false means false
  const auto on_curve = [&](int e) {
    if (e == cfg.epochs) return true;
    if (!solves_per_point && !cfg.curve_by_doubling) return e % every == 0;
    for (int k = 1; k <= 3; ++k)
      if (e == cfg.epochs >> k) return true;
    return false;
  };
  double eval_time = 0;
  io::ProgressBar bar(cfg.epochs, "train_pendulum " + cfg.learner, cfg.progress);
  struct Curve {
    const std::function<void(L&, int)> f;
    void end_epoch(L& l, int e) { f(l, e); }
  } curve{[&](L& l, int e) {
    if (cfg.evaluation != PendulumEvaluation::none && on_curve(e)) {
      const auto ctrl = l.controller();  // training work (the fit learner solves here), not evaluation
      const auto te = Clock::now();
      const auto clipped = [&](const State& x) { return clip(ctrl(x)); };
      const double loss = controller_data_loss(clipped, s.plant, s.clf, batches.test, cfg.lambda, cfg.threads);
      const auto err = controller_errors(clipped, [&](const State& x) { return s.u_star.act(x); }, batches.eval);
      CurvePoint point{e, l.env_steps() * cfg.dt, loss, err.R, err.R_total};
      for (const auto& x : batches.eval) point.mean_u2 += clipped(x).squaredNorm() / batches.eval.size();
      if (cfg.curve_closed_loop_starts > 0) {
        const auto n = std::min<size_t>(batches.stabilize.size(), cfg.curve_closed_loop_starts);
        ControllerReport cl;
        closed_loop_report(cfg, s, clipped, {batches.stabilize.begin(), batches.stabilize.begin() + n}, true, cl);
        point.stabilized_fraction = cl.stabilized_fraction, point.converged_fraction = cl.converged_fraction;
      }
      res.curve.push_back(point);
      eval_time += since(te);
      char info[96];
      std::snprintf(info, sizeof info, "loss %.3f  R_total %.3f", loss, err.R_total);
      bar.update(e, info);
    } else if (e % std::max(1, cfg.epochs / 100) == 0) {
      bar.update(e);
    }
  }};
  train_learner(learner, cfg.epochs, rng, curve);
  const auto final_ctrl = learner.controller();
  bar.finish();
  res.wall_seconds = since(t0) - eval_time;
  res.env_steps = learner.env_steps();
  res.data_seconds = res.env_steps * cfg.dt;
  if constexpr (std::is_same_v<std::remove_cvref_t<decltype(final_ctrl)>, ClfTermsController<ModelCtrl>>) {
    res.controller = controller_file(cfg, s, policy, VectorX::Zero(policy.num_params()), res.env_steps);
    res.controller->controller = "clf_terms";
    res.controller->terms = terms_record(final_ctrl);
    res.num_params = final_ctrl.terms().num_params();
  } else if constexpr (LinearLearner<L>) {
    res.theta = learner.theta();
    res.controller = controller_file(cfg, s, policy, res.theta, res.env_steps);
  }
  if (cfg.evaluation != PendulumEvaluation::full) return res;
  const auto te = Clock::now();
  evaluate(cfg, s, policy, batches, [&](const State& x) { return clip(final_ctrl(x)); }, res);
  res.eval_seconds = eval_time + since(te);
  if (res.controller) res.controller->metrics = res.learned;
  return res;
}

}  // namespace

std::vector<std::string> pendulum_learner_names() { return names(PendulumLearners{}); }

bool pendulum_learner_uses_basis(const std::string& learner) { return uses_basis_by_name(PendulumLearners{}, learner); }

PendulumExperimentConfig pendulum_paper_preset() {
  PendulumExperimentConfig c;
  c.learner = "pg", c.basis = "rbf", c.centres = 500, c.dt = 0.05, c.lambda = 10, c.epochs = 200;
  c.oracle_states = 10000;
  c.theta_ridge = 0;  // the paper's problem as it was: no regularization
  return c;
}

std::array<Vector<4>, 4> pendulum_figure_starts() {
  return {State(0.6, -0.4, 0.0, 0.0), State(-0.5, 0.8, 0.0, 0.0), State(0.3, 0.3, -0.6, 0.2), State(-0.7, 0.2, 0.5, -0.5)};
}

PendulumResult run_pendulum_experiment(const PendulumExperimentConfig& cfg) {
  MINNORM_REQUIRE(cfg.epochs >= 1 && cfg.rollouts >= 1, "epochs ", cfg.epochs, " and rollouts ", cfg.rollouts,
                  " must be >= 1");
  MINNORM_REQUIRE(cfg.threads >= 1, "threads is ", cfg.threads, ", expected >= 1");
  const Setup s = make_setup(cfg);
  return with_policy(cfg, s, nullptr, [&](const auto& policy) {
    using Problem = PenaltyProblem<std::remove_cvref_t<decltype(policy)>, Plant, QuadraticClf<4>>;
    PendulumResult out;
    const bool found = dispatch<Problem>(PendulumLearners{}, cfg.learner, [&]<class L>() {
      out = train_and_evaluate<L>(cfg, s, policy);
    });
    if (!found) {
      std::string known;
      for (const auto& n : pendulum_learner_names()) known += (known.empty() ? "" : ", ") + n;
      MINNORM_REQUIRE(false, "unknown learner '", cfg.learner, "' (expected one of ", known, ")");
    }
    return out;
  });
}

PendulumOracleReport pendulum_oracle(const PendulumExperimentConfig& cfg) {
  const Setup s = make_setup(cfg);
  return with_policy(cfg, s, nullptr, [&](const auto& policy) {
    const auto t0 = Clock::now();
    const Batches batches = sample_batches(cfg, s.region);
    PenaltySolverConfig oc;
    oc.threads = cfg.threads;
    const PenaltySolution orc = oracle_minimize(policy, s.plant, s.clf, batches.oracle, cfg.lambda, oc, cfg.theta_ridge);
    const double L = cfg.torque_limit;
    const auto oracle = [&](const State& x) { return clip_to(L, policy.act(x, orc.theta)); };
    const auto model = [&](const State& x) { return policy.base().act(x); };
    PendulumOracleReport r;
    r.oracle_loss = controller_data_loss(oracle, s.plant, s.clf, batches.test, cfg.lambda, cfg.threads);
    r.model_only_loss = controller_data_loss(model, s.plant, s.clf, batches.test, cfg.lambda, cfg.threads);
    r.oracle_loss_oracle_batch = orc.loss;
    r.oracle_kkt_violation = orc.kkt_violation, r.oracle_iterations = orc.newton_iterations;
    r.num_params = policy.num_params();
    r.oracle = open_loop_report(oracle, s.u_star, batches.eval);
    r.model_only = open_loop_report(model, s.u_star, batches.eval);
    r.true_min_norm = open_loop_report([&](const State& x) { return s.u_star.act(x); }, s.u_star, batches.eval);
    r.wall_seconds = since(t0);
    return r;
  });
}

PendulumExperimentConfig pendulum_config_of(const PendulumControllerFile& file,
                                            const PendulumExperimentConfig& evaluation) {
  PendulumExperimentConfig cfg = evaluation;
  cfg.basis = file.basis, cfg.centres = static_cast<int>(file.centres.rows()), cfg.width = file.width_spacings;
  cfg.dt = file.dt, cfg.lambda = file.lambda, cfg.torque_limit = file.torque_limit, cfg.substeps = file.substeps;
  cfg.theta_ridge = file.theta_ridge;
  cfg.learner = file.learner, cfg.seed = file.seed;
  cfg.eval_states = file.eval_states, cfg.stabilize_states = file.stabilize_states;  // so the saved metrics reproduce
  return cfg;
}

PendulumResult evaluate_pendulum_controller(const PendulumControllerFile& file, const PendulumExperimentConfig& base) {
  const PendulumExperimentConfig cfg = pendulum_config_of(file, base);
  const Setup s = make_setup(cfg, DoublePendulum(file.model), DoublePendulum(file.plant));
  MINNORM_REQUIRE(s.clf.P() == file.P && s.clf.S() == file.S && s.clf.level() == file.level,
                  "the controller file's CLF is not the double pendulum's (this build evaluates only that one)");
  return with_policy(cfg, s, &file, [&](const auto& policy) {
    MINNORM_REQUIRE(policy.num_params() == file.theta.size(), "the controller file's theta has ", file.theta.size(),
                    " entries, its basis ", policy.num_params());
    PendulumResult res;
    res.num_params = policy.num_params();
    res.trained = false;
    res.theta = file.theta;
    res.env_steps = file.env_steps;
    res.data_seconds = file.env_steps * file.dt;
    const Batches batches = sample_batches(cfg, s.region);
    const double L = cfg.torque_limit;
    const auto t0 = Clock::now();
    if (file.controller == "clf_terms") {
      const auto ctrl = terms_controller(file, s.u_m);
      res.num_params = ctrl.terms().num_params();
      evaluate(cfg, s, policy, batches, [&](const State& x) { return clip_to(L, ctrl(x)); }, res);
    } else {
      evaluate(cfg, s, policy, batches,
               [&](const State& x) { return clip_to(L, policy.act(x, file.theta)); }, res);
    }
    res.eval_seconds = since(t0);
    return res;
  });
}

double pendulum_memory_bytes(const PendulumExperimentConfig& cfg) {
  using Fit = LocalModelFit<PendulumRbfProblem>;
  const double P = (cfg.basis == "structured" ? 8.0 : 2.0) * cfg.centres;
  // The oracle solves as the fit learner does, on oracle_states states (one epoch of that many rollouts).
  double bytes = Fit::estimated_bytes(P, 1, 3.0 * cfg.oracle_states);
  if (cfg.learner == "fit") bytes += Fit::estimated_bytes(P, cfg.epochs, cfg.rollouts);
  if (cfg.learner == "pg") bytes += PolicyGradient<PendulumRbfProblem>::estimated_bytes(P, cfg.epochs);
  // The batches with their inputs and next states, a few copies of 4 doubles each; then the program itself.
  bytes += 8.0 * 4 * 6 * (cfg.test_states + cfg.eval_states + cfg.oracle_states + cfg.stabilize_states);
  return bytes + 1e8;
}

}  // namespace minnorm
