// The RABBIT learning environment (minnorm_bullet/rabbit_env.hpp): its reward matches a hand computation
// on a recorded transition; a seeded tiny SAC run on it is deterministic; a saved policy reloads and gives
// the same deterministic actions; wrong-shape and corrupt checkpoints are refused.
#include "minnorm_bullet/rabbit_env.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <thread>
#include <vector>

#include "check.hpp"
#include "minnorm/io/svg.hpp"
#include "minnorm/learn/sac_train.hpp"
#include "minnorm/rabbit/planar_dynamics.hpp"
#include "minnorm_bullet/rabbit_training.hpp"

using namespace minnorm;
using rabbit::Q;
using rabbit::U;

namespace {
// pre_steps periods with residual a, then one recorded transition checked by hand.
void reward_by_hand(const bullet::RabbitEnv::Action& a, int pre_steps, bool expect_floor) {
  bullet::RabbitEnvConfig ec;
  bullet::RabbitEnv env(ec);
  const rabbit::Gait gait = rabbit::published_gait();
  const auto obs0 = env.reset_to(gait.q0, gait.dq0);
  CHECK(obs0.size() == bullet::rabbit_obs_dim);
  for (int k = 0; k < pre_steps; ++k) env.step(a);
  const Q q0 = env.plant().q(), v0 = env.plant().qdot();
  const auto r = env.step(a);
  const Q q1 = env.plant().q(), v1 = env.plant().qdot();
  CHECK(!r.terminated && !r.truncated);

  // By hand, from the recorded states, with the x1 controller (u_m) and its CLF (V, rate).
  const rabbit::ControllerConfig cc = bullet::RabbitEnv::nominal_config(ec);
  const rabbit::RabbitController nominal(rabbit::default_model(1.0), gait, cc);
  const U u_m = nominal.act(q0, v0);
  const U u = (u_m + ec.residual_limit * a).cwiseMax(-150.0).cwiseMin(150.0);
  const double V0 = nominal.clf_value(q0, v0), V1 = nominal.clf_value(q1, v1), rate0 = nominal.clf_rate(q0, v0);
  const double delta = (V1 - V0) / 0.001 + rate0;
  const double reward =
      std::max(ec.reward_floor, -ec.reward_scale * (u.squaredNorm() + ec.lambda * std::max(0.0, delta)));
  const auto& s = env.last_step();
  CHECK(expect_floor == (reward <= ec.reward_floor));
  CHECK_MATRIX_NEAR(s.u_m, u_m, 1e-9);
  CHECK_MATRIX_NEAR(s.u, u, 1e-9);
  CHECK_NEAR(s.delta, delta, 1e-6 * (1 + std::abs(delta)));
  CHECK_NEAR(r.reward, reward, 1e-9 * (1 + std::abs(reward)));
  std::printf("reward: u = %s, V %.4f -> %.4f, Delta~ %.3f, reward %.6f (hand %.6f)\n",
              io::short_number(u.norm()).c_str(), V0, V1, delta, r.reward, reward);
  // The observation carries q, qdot, u_m / S and tau, and no mass.
  const auto o = env.observation();
  CHECK_MATRIX_NEAR(o.head<7>(), q1, 0.0);
  CHECK_MATRIX_NEAR(o.segment<7>(7), v1, 0.0);
  CHECK_MATRIX_NEAR(o.segment<4>(14), nominal.act(q1, v1) / ec.residual_limit, 1e-12);
}

SacConfig tiny_config() {
  SacConfig c = bullet::rabbit_sac_config(3);
  c.warmup_steps = 100, c.batch_size = 32, c.hidden = {16, 16};
  return c;
}

void tiny_run(Sac<float>& sac, std::uint64_t seed) {
  bullet::RabbitEnv env;
  Rng rng(seed);
  train_sac(sac, env, 400, rng);
}

// One learned controller called from two std::threads at once, each with its own workspace (and through
// as_torque_law copies), acts bitwise as on one thread: act only reads the controller.
void shared_controller(const bullet::LearnedRabbitController<float>& c, const rabbit::Gait& gait) {
  constexpr int n = 600;
  std::vector<std::pair<Q, Q>> states(n);
  Rng rng(21);
  for (auto& [q, v] : states) {
    fill_normal(q, rng, 0.02), fill_normal(v, rng, 0.1);
    q += gait.q0, v += gait.dq0;
  }
  auto run = [&](int threads) {
    std::vector<U> out(n), walk_out(n);
    const auto shared = std::make_shared<const bullet::LearnedRabbitController<float>>(c);
    const rabbit::TorqueLaw walk = bullet::as_torque_law(shared);
    std::vector<std::thread> pool;
    for (int t = 0; t < threads; ++t)
      pool.emplace_back([&, t] {
        bullet::LearnedRabbitController<float>::Workspace ws;
        const rabbit::TorqueLaw mine = walk;  // a copy: its own workspace
        for (int i = t; i < n; i += threads) {
          out[static_cast<size_t>(i)] =
              c.act(states[static_cast<size_t>(i)].first, states[static_cast<size_t>(i)].second, ws);
          walk_out[static_cast<size_t>(i)] =
              mine(states[static_cast<size_t>(i)].first, states[static_cast<size_t>(i)].second);
        }
      });
    for (auto& th : pool) th.join();
    CHECK(out == walk_out);
    return out;
  };
  const std::vector<U> one = run(1), two = run(2);
  CHECK(one == two);
  CHECK(one[0] != one[1]);
  CHECK(c.act(states[5].first, states[5].second) == one[5]);
}

void deterministic_and_checkpoint() {
  Sac<float> a(tiny_config()), b(tiny_config());
  tiny_run(a, 11);
  tiny_run(b, 11);
  CHECK(a.updates() == b.updates() && a.updates() > 0);
  CHECK_MATRIX_NEAR(a.actor().net().params(), b.actor().net().params(), 0.0);
  CHECK_MATRIX_NEAR(a.q1().params(), b.q1().params(), 0.0);

  const std::string path = (std::filesystem::temp_directory_path() / "minnorm_rabbit_env_test.ckpt").string();
  save_sac_checkpoint(path, a, nullptr, false);
  Sac<float> c(tiny_config());
  load_sac_checkpoint(path, c, nullptr);
  const rabbit::Gait gait = rabbit::published_gait();
  bullet::RabbitEnv env;
  Eigen::VectorXd o = env.reset_to(gait.q0, gait.dq0);
  bullet::LearnedRabbitController<float> la(a.actor(), gait, 40), lc(c.actor(), gait, 40);
  for (int k = 0; k < 5; ++k) {
    CHECK_MATRIX_NEAR(a.act_deterministic(o), c.act_deterministic(o), 0.0);
    CHECK_MATRIX_NEAR(la.act(env.plant().q(), env.plant().qdot()), lc.act(env.plant().q(), env.plant().qdot()), 0.0);
    o = env.step(a.act_deterministic(o).cast<double>()).observation;
  }
  shared_controller(la, gait);
  // Other shapes and corrupt files are refused with an error.
  SacConfig other = tiny_config();
  other.hidden = {16, 8};
  Sac<float> d(other);
  CHECK_THROWS(load_sac_checkpoint(path, d, nullptr));
  {
    const auto n = std::filesystem::file_size(path);
    std::filesystem::resize_file(path, n / 2);
  }
  Sac<float> e(tiny_config());
  CHECK_THROWS(load_sac_checkpoint(path, e, nullptr));
  CHECK_THROWS(load_sac_checkpoint(path + ".missing", e, nullptr));
  std::filesystem::remove(path);
}
// Starts: chaining goes on from the plant's state after a step; the start buffer holds the post-impact states
// of steps and restarts from them; the early fall ends an episode when the stance toe lifts, before the
// plant's own fall conditions; training seeds have the top bit set.
void starts_and_early_fall() {
  const bullet::RabbitEnv::Action zero = bullet::RabbitEnv::Action::Zero();  // u = u_m: the nominal law, falls at x2
  const rabbit::Gait gait = rabbit::published_gait();
  // Run one episode with zero residual; returns the number of env steps.
  const auto episode = [&](bullet::RabbitEnv& env, bool& stepped, bool& fell) {
    int n = 0;
    for (;;) {
      const auto r = env.step(zero);
      ++n;
      if (r.terminated || r.truncated) {
        stepped = env.last_step().stepped, fell = r.terminated;
        return n;
      }
    }
  };
  bullet::RabbitEnvConfig ec;
  ec.chain_prob = 1.0, ec.published_start_prob = 1.0;
  bullet::RabbitEnv env(ec);
  Rng rng(5);
  env.reset(rng);
  CHECK(env.last_start() == bullet::RabbitStart::published);
  bool stepped = false, fell = false;
  episode(env, stepped, fell);
  CHECK(stepped && !fell);
  CHECK(env.start_buffer_size() == 1);
  const Q q_after = env.plant().q();
  const double t_after = env.plant().time();
  const auto o = env.reset(rng);
  CHECK(env.last_start() == bullet::RabbitStart::chained);
  CHECK_MATRIX_NEAR(env.plant().q(), q_after, 0.0);
  CHECK(env.plant().time() == t_after);
  CHECK_MATRIX_NEAR(o.head<7>(), q_after, 0.0);
  // The second step of the nominal law on the x2 plant fails: without the early fall the episode runs on (to a
  // scissoring touchdown or the plant's fall conditions), with it the stance toe's lift ends it sooner, as a fall.
  bool fell_late = false;
  const int late = episode(env, stepped, fell_late);
  bullet::RabbitEnvConfig early = ec;
  early.end_on_stance_lift = 2;
  bullet::RabbitEnv env2(early);
  Rng rng2(5);
  env2.reset(rng2);
  episode(env2, stepped, fell);
  env2.reset(rng2);
  bool fell_early = false;
  const int soon = episode(env2, stepped, fell_early);
  std::printf("second step of the nominal law at x2: fall after %d env steps, %d with the early fall (%s)\n", late,
              soon, env2.last_step().stance_lifted ? "stance toe lifted" : "plant condition");
  CHECK(fell_early && env2.last_step().stance_lifted && !env.last_step().stance_lifted);
  (void)fell_late;
  CHECK(soon < late);
  // The start buffer: restarts from the stored post-impact state.
  bullet::RabbitEnvConfig bc;
  bc.published_start_prob = 0.0, bc.buffer_start_prob = 1.0;
  bullet::RabbitEnv env3(bc);
  Rng rng3(7);
  env3.reset_to(gait.q0, gait.dq0);
  episode(env3, stepped, fell);
  CHECK(stepped && env3.start_buffer_size() == 1);
  const Q stored = env3.plant().q();
  env3.reset(rng3);
  CHECK(env3.last_start() == bullet::RabbitStart::buffer);
  CHECK_MATRIX_NEAR(env3.plant().q(), stored, 1e-12);
  // With an empty buffer, a perturbed start (the swing toe on or above the ground).
  bullet::RabbitEnv env4(bc);
  env4.reset(rng3);
  CHECK(env4.last_start() == bullet::RabbitStart::perturbed);
  CHECK(rabbit::toe_position(env4.plant_model(), env4.plant().q(), rabbit::Leg::left)(1) >= 0);
  bullet::RabbitEnvConfig bad;
  bad.published_start_prob = 0.7, bad.buffer_start_prob = 0.5;
  CHECK_THROWS(bullet::RabbitEnv{bad});
}
}  // namespace

int main() {
  starts_and_early_fall();
  bullet::RabbitEnv::Action small, large;
  small << 0.05, -0.02, 0.03, 0.01;
  large << 0.3, -0.5, 0.9, -1.0;
  reward_by_hand(small, 20, false);  // near the gait: ||u||^2 and the CLF term, unfloored
  reward_by_hand(large, 50, true);   // pushed off the gait for 50 ms: Delta~ ~ 120, the per-step floor
  deterministic_and_checkpoint();
  return minnorm_test::report();
}
