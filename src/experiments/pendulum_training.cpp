// The pendulum experiment's driver (run_pendulum_experiment): trains the named learner on either basis, with its
// learning curve, then evaluates it. Every learner of PendulumLearners, and the oracle's solve, is compiled here only.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <type_traits>

#include "minnorm/eval/controller_metrics.hpp"
#include "minnorm/io/progress.hpp"
#include "minnorm_experiments/pendulum_experiment.hpp"
#include "pendulum_controller_conversion.hpp"
#include "pendulum_evaluation.hpp"
#include "pendulum_learners.hpp"
#include "pendulum_setup.hpp"

namespace minnorm::experiments {

namespace pendulum_detail {
template PenaltySolution solve_oracle(const PendulumExperimentConfig&, const Setup&, const RbfResidual&,
                                      const Batches&);
template PenaltySolution solve_oracle(const PendulumExperimentConfig&, const Setup&, const StructuredResidual&,
                                      const Batches&);
}  // namespace pendulum_detail

using namespace pendulum_detail;

namespace {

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
  const auto curve = end_epoch_callback([&](L& l, int e) {
    if (cfg.evaluation != PendulumEvaluation::none && on_curve(e)) {
      const auto ctrl = l.controller();  // training work (the fit learner solves here), not evaluation
      const auto te = Clock::now();
      const auto clipped = [&](const State& x) { return clip(ctrl(x)); };
      const double loss = controller_data_loss(clipped, s.plant, s.clf, batches.test, cfg.lambda, cfg.threads);
      const auto err = controller_errors(
          clipped, [&](const State& x) { return s.u_star.act(x); }, batches.eval);
      CurvePoint point{e, l.env_steps() * cfg.dt, loss, err.R, err.R_total};
      for (const auto& x : batches.eval) point.mean_u2 += clipped(x).squaredNorm() / batches.eval.size();
      if (cfg.curve_closed_loop_starts > 0) {
        const auto n = std::min<size_t>(batches.stabilize.size(), cfg.curve_closed_loop_starts);
        ControllerReport cl;
        closed_loop_report(cfg, s, clipped, {batches.stabilize.begin(), batches.stabilize.begin() + n}, true, cl);
        point.stabilized_fraction = cl.stabilized_fraction, point.converged_fraction = cl.converged_fraction;
      }
      res.curve.push_back(point);
      eval_time += io::seconds_since(te);
      char info[96];
      std::snprintf(info, sizeof info, "loss %.3f  R_total %.3f", loss, err.R_total);
      bar.update(e, info);
    } else if (e % std::max(1, cfg.epochs / 100) == 0) {
      bar.update(e);
    }
  });
  train_learner(learner, cfg.epochs, rng, curve);
  const auto final_ctrl = learner.controller();
  bar.finish();
  res.wall_seconds = io::seconds_since(t0) - eval_time;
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
  evaluate(
      cfg, s, policy, batches, [&](const State& x) { return clip(final_ctrl(x)); }, res);
  res.eval_seconds = eval_time + io::seconds_since(te);
  if (res.controller) res.controller->metrics = res.learned;
  return res;
}

}  // namespace

PendulumResult run_pendulum_experiment(const PendulumExperimentConfig& cfg) {
  MINNORM_REQUIRE(cfg.epochs >= 1 && cfg.rollouts >= 1, "epochs ", cfg.epochs, " and rollouts ", cfg.rollouts,
                  " must be >= 1");
  MINNORM_REQUIRE(cfg.threads >= 1, "threads is ", cfg.threads, ", expected >= 1");
  const Setup s = make_setup(cfg);
  return with_policy(cfg, s, nullptr, [&](const auto& policy) {
    using Problem = PenaltyProblem<std::remove_cvref_t<decltype(policy)>, Plant, QuadraticClf<4>>;
    PendulumResult out;
    const bool found = dispatch<Problem>(PendulumLearners{}, cfg.learner,
                                         [&]<class L>() { out = train_and_evaluate<L>(cfg, s, policy); });
    if (!found) {
      std::string known;
      for (const auto& n : pendulum_learner_names()) known += (known.empty() ? "" : ", ") + n;
      MINNORM_REQUIRE(false, "unknown learner '", cfg.learner, "' (expected one of ", known, ")");
    }
    return out;
  });
}

}  // namespace minnorm::experiments
