// One-step residual environment: it owns what it is given (built from temporaries, it still works), reset draws
// from the region, step applies u = u_m + scale a through the residual bound, and its reward is
// -reward_scale (||u||^2 + lambda max(0, Delta~)) computed here by hand; actions outside [-1, 1] are refused.
#include "minnorm/learn/one_step_env.hpp"
#include "check.hpp"

using namespace minnorm;

namespace {
struct Gain {  // u_m = -2 x
  Vector<1> act(const Vector<1>& x) const { return -2.0 * x; }
};
OneStepResidualEnv<Gain, detail::Hold1, detail::Bowl1> make_env() {
  // Every argument a temporary that dies here: the environment must keep its own copies.
  return {Gain{},           detail::Hold1{}, detail::Bowl1{},     EllipsoidSampler<1>(Matrix<1, 1>::Identity(), 0.25),
          /*lambda*/ 100.0, /*scale*/ 3.0,   /*reward_scale*/ 0.5};
}
}  // namespace

int main() {
  auto env = make_env();
  static_assert(Environment<decltype(env)>);
  CHECK(env.observation_dim() == 1 && env.action_dim() == 1);
  Rng rng(4);
  for (int k = 0; k < 20; ++k) {
    const Vector<1> x = env.reset(rng);
    CHECK(x(0) * x(0) <= 0.25 + 1e-12);  // inside the level set x'Px <= c
    const Vector<1> a(k % 2 ? 0.7 : -1.0);
    const Vector<1> u = env.input(x, a);
    CHECK_NEAR(u(0), -2.0 * x(0) + 3.0 * a(0), 1e-15);
    const auto r = env.step(a);
    const double dt = 1e-3, next = x(0) + dt * u(0);
    CHECK_NEAR(r.observation(0), next, 1e-15);
    const double delta = (next * next - x(0) * x(0)) / dt + x(0) * x(0);
    // delta divides a difference of squares by dt = 1e-3: a rounding of 1e-16 in x^2 becomes about 1e-11 in the
    // reward's 50 delta, and where the compiler fuses multiply-adds decides which rounding.
    CHECK_NEAR(r.reward, -0.5 * (u(0) * u(0) + 100.0 * std::max(0.0, delta)), 1e-10);
    CHECK(r.terminated && !r.truncated);
  }
  CHECK(env.env_steps() == 20);
  CHECK_THROWS(env.step(Vector<1>(1.5)));
  CHECK_THROWS((OneStepResidualEnv<Gain, detail::Hold1, detail::Bowl1>(
      Gain{}, detail::Hold1{}, detail::Bowl1{}, EllipsoidSampler<1>(Matrix<1, 1>::Identity(), 1.0), 1.0, 0.0)));
  return minnorm_test::report();
}
