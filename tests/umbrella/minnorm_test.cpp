// The umbrella header include/minnorm/minnorm.hpp alone is enough to use every learner it lists: each one
// models Learner (compile time), runs an epoch on a small double-pendulum problem, and gives a controller whose
// output is finite; the CLF helper for fully actuated systems comes with it too.
#include <minnorm/minnorm.hpp>

#include "check.hpp"

using namespace minnorm;

namespace {
using ModelCtrl = MinNormController<DoublePendulum, QuadraticClf<4>>;
using Policy = ResidualPolicy<ModelCtrl, RbfPolicy<4, 2>>;
using Problem = PenaltyProblem<Policy, SimulatedPlant<DoublePendulum>, QuadraticClf<4>>;

Problem problem() {
  const QuadraticClf<4> clf = double_pendulum_clf();
  const EllipsoidSampler<4> region(clf.P(), clf.level());
  const ModelCtrl u_m(DoublePendulum::half_model(), clf);
  return make_penalty_problem(Policy(u_m, RbfPolicy<4, 2>(RbfBasis<4>(region, 8, 1.5, 1))),
                              SimulatedPlant<DoublePendulum>(DoublePendulum::truth(), 0.001, 2), clf, region, 1e3);
}

template <class L>
void one_epoch(typename L::Config cfg) {
  static_assert(Learner<L>);
  Rng rng(3);
  L learner(problem(), cfg, rng);
  learner.epoch(rng);
  CHECK_MSG(learner.env_steps() > 0, L::name << ": no transitions after an epoch");
  const Vector<2> u = learner.controller()(Vector<4>(0.3, -0.2, 0.1, 0.0));
  CHECK_MSG(u.allFinite(), L::name << ": u = " << u.transpose());
}
}  // namespace

int main() {
  LocalModelFitConfig fit;
  fit.quad_states = 200;
  one_epoch<LocalModelFit<Problem>>(fit);
  one_epoch<PolicyGradient<Problem>>({});
  one_epoch<Ars<Problem>>({});
  one_epoch<SacLearner<Problem>>({});
  // clf/pd_lyapunov_clf.hpp: the double pendulum's P from PD gains (Kp 1, Kd 2, Q = I).
  CHECK_MATRIX_NEAR(pd_lyapunov_clf<2>(1.0, 2.0).P(), double_pendulum_clf().P(), 1e-12);
  return minnorm_test::report();
}
