// A learned pendulum controller as a controller file's contents (controller_file, terms_record): private to
// src/experiments, for the training driver; the way back from a file is in pendulum_controller_conversion.cpp.
#pragma once

#include <memory>

#include "minnorm/control/clf_terms_controller.hpp"
#include "minnorm_experiments/pendulum_experiment.hpp"
#include "pendulum_setup.hpp"

namespace minnorm::experiments::pendulum_detail {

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

// The terms controller's parameters as a file's record (terms_controller in the .cpp is the way back).
PendulumControllerFile::Terms terms_record(const ClfTermsController<ModelCtrl>& c);

}  // namespace minnorm::experiments::pendulum_detail
