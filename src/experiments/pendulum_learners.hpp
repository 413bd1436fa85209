// The dispatch to a pendulum learner by name (dispatch) and each learner's settings from the experiment's
// (learner_config): private to src/experiments, for the training driver; the names are in pendulum_learners.cpp.
#pragma once

#include <algorithm>
#include <string>
#include <tuple>

#include "minnorm/core/random.hpp"
#include "minnorm_experiments/pendulum_experiment.hpp"

namespace minnorm::experiments::pendulum_detail {

// Calls f.template operator()<L<Problem>>() for the listed learner called `name`; false if none is.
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

}  // namespace minnorm::experiments::pendulum_detail
