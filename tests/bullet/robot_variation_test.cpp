// Robots that are not the model (rabbit_plant.hpp's link_mass_factors, rabbit_env.hpp's link-mass draws and
// training noise, walk_study.hpp's per-start robots): factors scale each body as the model's scaling does; the
// draws stay in range, are seeded, and leave the default environment as it was; the training noise reaches
// what the policy sees but not the reward's V.
#include <cmath>
#include <cstdio>

#include "check.hpp"
#include "minnorm/core/random.hpp"
#include "minnorm_bullet/rabbit_env.hpp"
#include "minnorm_bullet/walk_study.hpp"

using namespace minnorm;
using rabbit::Q;
using rabbit::U;

namespace {
// 300 periods of law (a) on the x1 model from the published start; the plant's final state.
std::pair<Q, Q> run(bullet::RabbitPlant& plant) {
  const rabbit::Gait g = rabbit::published_gait();
  const rabbit::RabbitController c(rabbit::default_model(1.0), g);
  plant.set_state(g.q0, g.dq0);
  for (int k = 0; k < 300; ++k) plant.step(c.act(plant.q(), plant.qdot()));
  return {plant.q(), plant.qdot()};
}

void factors_scale_the_bodies() {
  // Factors of 2 on every body of the x1 model are the x2 model with the x1 rotors, bit for bit.
  rabbit::Model twice = rabbit::default_model(2.0);
  twice.rotor_inertia = rabbit::default_model(1.0).rotor_inertia;
  bullet::RabbitPlant a(twice);
  bullet::RabbitPlantConfig pc;
  pc.link_mass_factors = {2, 2, 2, 2, 2};
  bullet::RabbitPlant b(rabbit::default_model(1.0), pc);
  const auto [qa, va] = run(a);
  const auto [qb, vb] = run(b);
  CHECK_MATRIX_NEAR(qa, qb, 0.0);
  CHECK_MATRIX_NEAR(va, vb, 0.0);
  // One heavier femur changes the motion; a factor of 1 changes nothing.
  pc.link_mass_factors = {1, 1, 1, 1, 1};
  bullet::RabbitPlant one(rabbit::default_model(1.0), pc), plain(rabbit::default_model(1.0));
  CHECK_MATRIX_NEAR(run(one).second, run(plain).second, 0.0);
  pc.link_mass_factors = {1, 1.5, 1, 1, 1};
  bullet::RabbitPlant heavy(rabbit::default_model(1.0), pc);
  const double diff = (run(heavy).second - run(plain).second).norm();
  std::printf("one femur x1.5: qdot after 0.3 s differs by %.3g\n", diff);
  CHECK(diff > 1e-3);
  pc.link_mass_factors = {1, 0, 1, 1, 1};
  CHECK_THROWS(bullet::RabbitPlant(rabbit::default_model(1.0), pc));
  pc.link_mass_factors = {1, 1, std::nan(""), 1, 1};
  CHECK_THROWS(bullet::RabbitPlant(rabbit::default_model(1.0), pc));
}

void draws_in_range_and_seeded() {
  Rng r1(7), r2(7);
  for (int k = 0; k < 100; ++k) {
    const auto f = bullet::draw_link_mass_factors(1.5, 2.5, 2.0, r1);
    CHECK(f == bullet::draw_link_mass_factors(1.5, 2.5, 2.0, r2));
    for (double x : f) CHECK(x >= 0.75 && x <= 1.25);  // [1.5, 2.5] x the model on a x2 plant
  }
  CHECK_THROWS(bullet::draw_link_mass_factors(0.0, 2.5, 2.0, r1));
  CHECK_THROWS(bullet::draw_link_mass_factors(2.5, 1.5, 2.0, r1));
}

// Rewards of 600 steps with a fixed small residual, resetting at every episode end.
std::vector<double> rewards(const bullet::RabbitEnvConfig& ec, std::uint64_t seed) {
  bullet::RabbitEnv env(ec);
  Rng rng(seed);
  env.reset(rng);
  std::vector<double> r;
  const bullet::RabbitEnv::Action a = bullet::RabbitEnv::Action::Constant(0.05);
  for (int k = 0; k < 600; ++k) {
    const auto s = env.step(a);
    r.push_back(s.reward);
    if (s.terminated || s.truncated) env.reset(rng);
  }
  return r;
}

void environment_draws_robots() {
  bullet::RabbitEnvConfig fixed;
  fixed.start_sq = 0.0125, fixed.start_sv = 0.05;
  bullet::RabbitEnvConfig varied = fixed;
  varied.link_mass_min = 1.5, varied.link_mass_max = 2.5;
  CHECK(rewards(varied, 3) == rewards(varied, 3));  // seeded
  CHECK(rewards(varied, 3) != rewards(fixed, 3));   // other robots
  varied.link_mass_min = 0;                         // max without min
  CHECK_THROWS(bullet::RabbitEnv{varied});
}

void noise_reaches_the_policy_not_the_reward() {
  bullet::RabbitEnvConfig ec;
  ec.noise = {1e-3, 2e-2, 0};
  bullet::RabbitEnv env(ec);
  const rabbit::Gait g = rabbit::published_gait();
  env.reset_to(g.q0, g.dq0);
  double sq = 0, sv = 0;
  const int n = 300;
  for (int k = 0; k < n; ++k) {
    env.step(bullet::RabbitEnv::Action::Zero());
    const auto o = env.observation();
    sq += (o.head<7>() - env.plant().q()).squaredNorm();
    sv += (o.segment<7>(7) - env.plant().qdot()).squaredNorm();
    // The reward's V is the exact state's.
    CHECK_NEAR(env.last_step().V1, env.nominal().clf_value(env.plant().q(), env.plant().qdot()), 0.0);
  }
  const double std_q = std::sqrt(sq / (7.0 * n)), std_v = std::sqrt(sv / (7.0 * n));
  std::printf("seen - exact: std %.3g rad (1e-3), %.3g rad/s (2e-2)\n", std_q, std_v);
  CHECK(std::abs(std_q - 1e-3) < 1e-4 && std::abs(std_v - 2e-2) < 2e-3);
  // Actuator noise: the applied torque leaves the composed one by about sigma_u, inside the box.
  bullet::RabbitEnvConfig eu;
  eu.noise.sigma_u = 10;
  bullet::RabbitEnv env_u(eu), env_0{bullet::RabbitEnvConfig{}};
  env_u.reset_to(g.q0, g.dq0), env_0.reset_to(g.q0, g.dq0);
  env_u.step(bullet::RabbitEnv::Action::Zero()), env_0.step(bullet::RabbitEnv::Action::Zero());
  const U du = env_u.last_step().u - env_0.last_step().u;
  std::printf("actuator noise on the first period: %.3g N m\n", du.norm());
  CHECK(du.norm() > 0.5 && du.norm() < 80 && env_u.last_step().u.cwiseAbs().maxCoeff() <= 150);
  bullet::RabbitEnvConfig bad;
  bad.noise.sigma_q = -1;
  CHECK_THROWS(bullet::RabbitEnv{bad});
}

void study_walks_other_robots() {
  bullet::WalkStudyConfig sc;
  sc.start_seeds = {1000, 1001};
  sc.max_steps = 3;
  sc.threads = 1;
  const std::vector<bullet::StudyController> cs = {bullet::true_model_study_controller(sc.env)};
  const auto same = bullet::run_walk_study(sc, cs);
  sc.link_mass_min = 1.5, sc.link_mass_max = 2.5, sc.mass_seed = 4;
  const auto a = bullet::run_walk_study(sc, cs), b = bullet::run_walk_study(sc, cs);
  for (size_t i = 0; i < a.size(); ++i) {
    CHECK(a[i].result.sim_seconds == b[i].result.sim_seconds);  // seeded per start
    CHECK(a[i].result.sim_seconds != same[i].result.sim_seconds);
  }
}
}  // namespace

int main() {
  factors_scale_the_bodies();
  draws_in_range_and_seeded();
  environment_draws_robots();
  noise_reaches_the_policy_not_the_reward();
  study_walks_other_robots();
  return minnorm_test::report();
}
