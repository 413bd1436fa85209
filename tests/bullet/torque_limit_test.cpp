// Actuator limits in learning (train_rabbit --torque-limit): no action the RABBIT environment applies and
// no output of the learned controller exceeds the box, whatever the policy says; and the same runs without
// the limit do exceed it (so the check is not vacuous).
#include <cstdio>

#include "check.hpp"
#include "minnorm/learn/sac.hpp"
#include "minnorm_bullet/rabbit_env.hpp"
#include "minnorm_bullet/rabbit_training.hpp"

using namespace minnorm;
using rabbit::Q;
using rabbit::U;

namespace {
// Largest |u_j| over `steps` environment steps with residual actions at the corners of [-1, 1]^4, and
// the largest output of an untrained (random) learned controller on the states visited.
struct Peaks {
  double env = 0, learned = 0;
};

Peaks run(double torque_limit, int steps) {
  bullet::RabbitEnvConfig ec;
  ec.torque_limit = torque_limit;
  bullet::RabbitEnv env(ec);
  Sac<float> sac(bullet::rabbit_sac_config(7));
  bullet::LearnedRabbitController<float> learned(sac.actor(), env.gait(), ec.residual_limit, torque_limit);
  Rng rng(11);
  env.reset(rng);
  Peaks p;
  for (int k = 0; k < steps; ++k) {
    bullet::RabbitEnv::Action a;
    for (int j = 0; j < 4; ++j) a(j) = uniform(rng, 0.0, 1.0) < 0.5 ? -1.0 : 1.0;
    const auto r = env.step(a);
    p.env = std::max(p.env, env.last_step().u.cwiseAbs().maxCoeff());
    p.learned = std::max(p.learned, learned.act(env.plant().q(), env.plant().qdot()).cwiseAbs().maxCoeff());
    if (r.terminated || r.truncated) env.reset(rng);
  }
  return p;
}
}  // namespace

int main() {
  const double limit = 25;
  const Peaks bounded = run(limit, 600), free = run(150, 600);
  std::printf("peak |u|: env %.2f, learned %.2f with limit %.0f; env %.2f, learned %.2f with 150\n", bounded.env,
              bounded.learned, limit, free.env, free.learned);
  CHECK(bounded.env <= limit);
  CHECK(bounded.learned <= limit);
  CHECK(free.env > limit);  // the residual at the corners (+-40 N m) and u_m do push past 25 N m
  CHECK(free.learned > 0);

  // A whole walk of the learned controller under the limit: the applied torque stays inside the box.
  bullet::RabbitEnvConfig ec;
  ec.torque_limit = limit;
  Sac<float> sac(bullet::rabbit_sac_config(7));
  const rabbit::Gait& gait = ec.plant.gait;
  const bullet::WalkResult w =
      bullet::rabbit_walk(ec, bullet::learned_walk_controller(sac, ec), gait.q0, gait.dq0, 2, false);
  std::printf("walk under the limit: %d steps, torque peak %.2f\n", w.steps_walked, w.torque_peak);
  CHECK(w.torque_peak <= limit);
  CHECK(w.torque_peak > 0);
  return minnorm_test::report();
}
