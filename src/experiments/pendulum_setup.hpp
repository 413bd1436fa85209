// The pendulum experiment's fixed batches, its setup (CLF, region, u_m, u*, plant), the torque clip and the
// residual policy of either basis: private to src/experiments, shared by the training, evaluation and file drivers.
#pragma once

#include <cmath>
#include <string>
#include <vector>

#include "minnorm/control/min_norm_controller.hpp"
#include "minnorm/core/random.hpp"
#include "minnorm/core/require.hpp"
#include "minnorm/policy/rbf_policy.hpp"
#include "minnorm/policy/residual_policy.hpp"
#include "minnorm/policy/structured_basis.hpp"
#include "minnorm/systems/double_pendulum.hpp"
#include "minnorm/systems/double_pendulum_clf.hpp"
#include "minnorm/systems/simulated_plant.hpp"
#include "minnorm_experiments/pendulum_experiment.hpp"

namespace minnorm::experiments::pendulum_detail {

using State = Vector<4>;
using Input = Vector<2>;
using ModelCtrl = MinNormController<DoublePendulum, QuadraticClf<4>>;
using Plant = SimulatedPlant<DoublePendulum>;

// The actuator box |u_j| <= L (L = infinity: none): every learned or reference input is clipped by this one map.
inline Input clip_to(double L, const Input& u) { return u.cwiseMax(-L).cwiseMin(L); }

// Fixed evaluation sets, independent of the training seed.
struct Batches {
  std::vector<State> eval, stabilize, oracle, test;
};
inline Batches sample_batches(const PendulumExperimentConfig& cfg, const EllipsoidSampler<4>& region) {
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
inline Setup make_setup(const PendulumExperimentConfig& cfg, const DoublePendulum& model = DoublePendulum::half_model(),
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
  return {clf,
          EllipsoidSampler<4>(clf.P(), clf.level()),
          min_norm(model),
          min_norm(truth),
          Plant(truth, cfg.dt, cfg.substeps, cfg.torque_limit),
          truth};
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

}  // namespace minnorm::experiments::pendulum_detail
