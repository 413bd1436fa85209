// Pendulum-v1: one step by hand (semi-implicit Euler, reward on the pre-step state), clipping of
// torque and speed, angle wrapping, 200-step truncation (never termination), seeded resets, and
// physics: without torque the hanging pendulum stays put and the upright one falls.
#include "minnorm/systems/pendulum_swingup.hpp"
#include "check.hpp"

using minnorm::PendulumSwingup;

int main() {
  PendulumSwingup env;
  env.reset_to(0.3, -0.5);
  const auto r = env.step(PendulumSwingup::Action(0.25));
  const double u = 0.5, thd = -0.5 + (15.0 * std::sin(0.3) + 3.0 * u) * 0.05;
  CHECK_NEAR(r.observation(2), thd, 1e-14);
  CHECK_NEAR(env.theta(), 0.3 + thd * 0.05, 1e-14);
  CHECK_NEAR(r.observation(0), std::cos(0.3 + thd * 0.05), 1e-14);
  CHECK_NEAR(r.reward, -(0.09 + 0.1 * 0.25 + 0.001 * 0.25), 1e-14);
  CHECK(!r.terminated && !r.truncated);

  // Torque clipped at 2, speed at 8; the cost uses the clipped torque and the wrapped angle.
  env.reset_to(3 * std::numbers::pi + 0.1, 7.9);
  const auto r2 = env.step(PendulumSwingup::Action(5.0));
  CHECK_NEAR(r2.observation(2), 8.0, 1e-14);
  CHECK_NEAR(r2.reward, -(std::pow(-std::numbers::pi + 0.1, 2) + 0.1 * 7.9 * 7.9 + 0.001 * 4), 1e-12);
  CHECK_NEAR(PendulumSwingup::angle_normalize(std::numbers::pi), -std::numbers::pi, 1e-15);
  CHECK_NEAR(PendulumSwingup::angle_normalize(-0.5), -0.5, 1e-15);

  // 200 steps then truncated.
  minnorm::Rng rng(3);
  env.reset(rng);
  int steps = 0;
  bool truncated = false, terminated = false;
  while (!truncated) {
    const auto s = env.step(PendulumSwingup::Action(0.0));
    ++steps, truncated = s.truncated, terminated = terminated || s.terminated;
  }
  CHECK(steps == 200 && !terminated);

  // Resets: same seed, same start; inside the published ranges.
  minnorm::Rng a(5), b(5);
  PendulumSwingup e1, e2;
  CHECK(e1.reset(a) == e2.reset(b));
  for (int i = 0; i < 100; ++i) {
    e1.reset(a);
    CHECK(std::abs(e1.theta()) <= std::numbers::pi && std::abs(e1.theta_dot()) <= 1.0);
  }

  // Hanging down at rest is an equilibrium; upright with a small offset falls away.
  env.reset_to(std::numbers::pi, 0.0);
  for (int i = 0; i < 100; ++i) env.step(PendulumSwingup::Action(0.0));
  CHECK_NEAR(env.theta(), std::numbers::pi, 1e-9);
  env.reset_to(0.01, 0.0);
  for (int i = 0; i < 40; ++i) env.step(PendulumSwingup::Action(0.0));
  CHECK(std::abs(PendulumSwingup::angle_normalize(env.theta())) > 1.0);
  CHECK_THROWS(env.step(PendulumSwingup::Action(std::nan(""))));
  return minnorm_test::report();
}
