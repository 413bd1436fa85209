// minnorm: learn min-norm stabilizing controllers for systems with unknown dynamics.
// Umbrella header for the core (Eigen only, no Bullet). Westenbroek et al., CDC 2020.
#pragma once

#include "minnorm/core/concepts.hpp"
#include "minnorm/core/ellipsoid_sampling.hpp"
#include "minnorm/core/exploration.hpp"
#include "minnorm/core/random.hpp"
#include "minnorm/core/require.hpp"
#include "minnorm/core/rk4.hpp"
#include "minnorm/core/types.hpp"

#include "minnorm/clf/mechanical_clf_terms.hpp"
#include "minnorm/clf/pd_lyapunov_clf.hpp"
#include "minnorm/clf/quadratic_clf.hpp"
#include "minnorm/control/clf_terms_controller.hpp"
#include "minnorm/control/min_norm.hpp"
#include "minnorm/control/min_norm_controller.hpp"
#include "minnorm/loss/penalty_loss.hpp"

#include "minnorm/policy/rbf_basis.hpp"
#include "minnorm/policy/rbf_policy.hpp"
#include "minnorm/policy/residual_policy.hpp"
#include "minnorm/policy/structured_basis.hpp"

#include "minnorm/learn/ars.hpp"
#include "minnorm/learn/clf_terms_fit.hpp"
#include "minnorm/learn/learner.hpp"
#include "minnorm/learn/local_model_fit.hpp"
#include "minnorm/learn/oracle.hpp"
#include "minnorm/learn/penalty_solver.hpp"
#include "minnorm/learn/policy_gradient.hpp"
#include "minnorm/learn/quadratic_part.hpp"
#include "minnorm/learn/sac_learner.hpp"

#include "minnorm/eval/controller_metrics.hpp"
#include "minnorm/systems/double_pendulum.hpp"
#include "minnorm/systems/double_pendulum_clf.hpp"
#include "minnorm/systems/simulated_plant.hpp"
