// Once sized (after the first update), SAC updates and acting never allocate: RABBIT shapes.
#undef NDEBUG  // Eigen reports a forbidden allocation through assert: keep it in Release builds
#define EIGEN_RUNTIME_NO_MALLOC
#include "check.hpp"
#include "minnorm/learn/sac.hpp"

template <class S>
void run() {
  using namespace minnorm;
  SacConfig c;
  c.obs_dim = 14, c.act_dim = 4, c.replay_capacity = 1000;
  Sac<S> sac(c);
  Rng rng(1);
  Eigen::VectorXd o(14), a(4), n(14);
  for (int i = 0; i < 300; ++i) {
    fill_normal(o, rng), fill_normal(n, rng), fill_normal(a, rng, 0.5);
    sac.add_transition(o, a, -1.0, n, false);
  }
  sac.update(rng);
  sac.act(o, rng);
  sac.act_deterministic(o);
  Eigen::internal::set_is_malloc_allowed(false);
  for (int i = 0; i < 3; ++i) sac.update(rng);
  sac.act(o, rng);
  sac.act_deterministic(o);
  sac.add_transition(o, a, -1.0, n, true);
  Eigen::internal::set_is_malloc_allowed(true);
  CHECK(sac.updates() == 4);
}

int main() {
  run<float>();
  run<double>();
  return minnorm_test::report();
}
