// ARS lowers the loss of the toy problem from rewards alone, and is deterministic for a seed.
#include "minnorm/learn/ars.hpp"
#include "check.hpp"
#include "learn/toy_problem.hpp"

using namespace minnorm;

int main() {
  const toy::Plant plant;
  const toy::LinearV V;
  const toy::Policy policy;
  const EllipsoidSampler<1> region(Matrix<1, 1>::Ones(), 1.0);
  ArsConfig cfg;
  const double lambda = 3;
  cfg.nu = 0.05, cfg.step = 0.02, cfg.rollouts = 40, cfg.states_per_direction = 4;
  auto loss = [&](const VectorX& th) {
    double s = 0;
    for (int i = 0; i < 2000; ++i) {
      const Vector<1> x(-1 + 2 * (i + 0.5) / 2000);
      const auto u = policy.act(x, th);
      s += penalty_loss(u, delta_tilde<1>(V, x, plant.transition(x, u), plant.dt()), lambda);
    }
    return s / 2000;
  };
  Rng rng(3);
  const auto problem = make_penalty_problem(policy, plant, V, region, lambda);
  Ars ars(problem, cfg, rng);
  static_assert(LinearLearner<decltype(ars)>);
  const double l0 = loss(ars.theta());
  for (int e = 0; e < 300; ++e) ars.epoch(rng);
  const double l1 = loss(ars.theta());
  CHECK_MSG(l1 < 0.7 * l0, "loss " << l0 << " -> " << l1);
  Rng rng2(3);
  Ars ars2(problem, cfg, rng2);
  for (int e = 0; e < 300; ++e) ars2.epoch(rng2);
  CHECK(ars2.theta() == ars.theta());
  CHECK(ars.env_steps() == 300L * cfg.rollouts);
  ArsConfig bad = cfg;
  bad.rollouts = 41;
  CHECK_THROWS(Ars(problem, bad, rng));
  return minnorm_test::report();
}
