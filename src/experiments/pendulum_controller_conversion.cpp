// A pendulum controller file back into the experiment: its settings (pendulum_config_of), its terms controller
// and its re-evaluation (evaluate_pendulum_controller); the way into a file is in pendulum_controller_conversion.hpp.
#include "pendulum_controller_conversion.hpp"

#include <memory>
#include <utility>

#include "minnorm/clf/mechanical_clf_terms.hpp"
#include "pendulum_evaluation.hpp"
#include "pendulum_setup.hpp"

namespace minnorm::experiments {

namespace pendulum_detail {

PendulumControllerFile::Terms terms_record(const ClfTermsController<ModelCtrl>& c) {
  PendulumControllerFile::Terms t;
  t.centres = c.terms().q_rbf().centres(), t.width = c.terms().q_rbf().width();
  t.theta = c.theta(), t.margin = c.margin();
  return t;
}

}  // namespace pendulum_detail

using namespace pendulum_detail;

namespace {

ClfTermsController<ModelCtrl> terms_controller(const PendulumControllerFile& f, const ModelCtrl& u_m) {
  const auto& t = f.terms;
  auto terms = std::make_shared<const MechanicalClfTerms<4>>(RbfBasis<2>(Matrix<2, 2>::Identity(), t.centres, t.width));
  return {u_m, std::move(terms), t.theta, f.torque_limit, t.margin};
}

}  // namespace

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
      evaluate(
          cfg, s, policy, batches, [&](const State& x) { return clip_to(L, ctrl(x)); }, res);
    } else {
      evaluate(
          cfg, s, policy, batches, [&](const State& x) { return clip_to(L, policy.act(x, file.theta)); }, res);
    }
    res.eval_seconds = io::seconds_since(t0);
    return res;
  });
}

}  // namespace minnorm::experiments
