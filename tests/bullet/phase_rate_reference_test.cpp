// The designed gait's phase rate (minnorm_bullet/phase_rate_reference.hpp) and its reward term in the RABBIT
// environment: the reference agrees with an independent walk of the same controller; between bins it
// interpolates; the environment's reward loses exactly weight * (tau_dot - tau_dot_ref(tau))^2; the nominal law on
// its own model follows the reference closely while another gait does not; a reference walk that falls is refused.
#include "minnorm_bullet/phase_rate_reference.hpp"

#include <cmath>
#include <vector>

#include "check.hpp"
#include "minnorm/core/statistics.hpp"
#include "minnorm/loss/penalty_loss.hpp"
#include "minnorm_bullet/rabbit_env.hpp"
#include "minnorm_bullet/rabbit_training.hpp"

using namespace minnorm;
using rabbit::Q;

namespace {
void reference_matches_a_walk() {
  const bullet::RabbitEnvConfig ec;  // x1 model, 150 N m box
  const bullet::PhaseRateReference ref =
      bullet::phase_rate_reference(ec.base_model, ec.plant, bullet::RabbitEnv::nominal_config(ec));
  CHECK(ref.tau_dot.size() == 50);
  for (double r : ref.tau_dot) CHECK(std::isfinite(r) && r > 0);
  CHECK(ref.tau_lo < 0.1 && ref.tau_hi > 0.95);
  // The same law walked on the x1 plant by the walk code: its steps 10 to 19 take the reference's step time.
  bullet::RabbitEnvConfig x1 = ec;
  x1.plant_mass_scale = 1;
  const rabbit::ControllerConfig cc = bullet::RabbitEnv::nominal_config(x1);
  const auto law = std::make_shared<const rabbit::RabbitController>(x1.base_model, x1.plant.gait, cc);
  const bullet::WalkResult w =
      bullet::rabbit_walk(x1, bullet::as_torque_law(law), x1.plant.gait.q0, x1.plant.gait.dq0, 20, false);
  CHECK(w.steps_walked == 20);
  const std::vector<double> late(w.step_durations.begin() + 10, w.step_durations.end());
  double mean = 0;
  for (double d : late) mean += d / late.size();
  CHECK_NEAR(ref.step_time, mean, 1e-9);
  std::printf("reference: %.3f m/s, step %.4f s\n", ref.speed, ref.step_time);
  CHECK(ref.speed > 0.6 && ref.speed < 1.0);
  // Over a step tau runs about 1 in step_time seconds: the mean phase rate is near 1 / step_time.
  double rate_mean = 0;
  for (double r : ref.tau_dot) rate_mean += r / ref.tau_dot.size();
  CHECK_NEAR(rate_mean * ref.step_time, 1.0, 0.15);
}

void interpolation() {
  bullet::PhaseRateReference ref;
  ref.tau_lo = 0, ref.tau_hi = 1;
  ref.tau_dot = {1.0, 3.0};  // bin centres 0.25 and 0.75
  CHECK_NEAR(ref(-1.0), 1.0, 0);
  CHECK_NEAR(ref(0.25), 1.0, 1e-15);
  CHECK_NEAR(ref(0.5), 2.0, 1e-15);
  CHECK_NEAR(ref(0.75), 3.0, 1e-15);
  CHECK_NEAR(ref(2.0), 3.0, 0);
}

// Median |phase-rate error| over periods 5,000 to 10,000 with residual a on the x1 plant (the rms is set by a few
// periods that ring after an impact, which the grace periods leave uncharged).
double median_error(const bullet::RabbitEnv::Action& a) {
  bullet::RabbitEnvConfig ec;
  ec.plant_mass_scale = 1;
  ec.phase_rate_weight = 2.0;
  ec.max_episode_time = 20;
  bullet::RabbitEnv env(ec);
  env.reset_to(ec.plant.gait.q0, ec.plant.gait.dq0);
  std::vector<double> errors;
  int since = 0;  // periods since the start or the last touchdown
  for (int k = 0; k < 10000; ++k) {
    const auto r = env.step(a);
    if (r.terminated) return std::nan("");
    const auto& s = env.last_step();
    since = s.stepped ? 0 : since + 1;
    const Q q1 = env.plant().q(), v1 = env.plant().qdot();
    // The reward by hand: the CLF penalty, then the phase term on the state after the step, if charged.
    const bool charged = since >= ec.phase_rate_grace_periods;
    const double err = charged ? rabbit::phase_tau_dot(ec.plant.gait, v1) -
                                     env.phase_rate_reference()(rabbit::phase_tau(ec.plant.gait, q1))
                               : 0.0;
    CHECK_NEAR(s.phase_rate_error, err, 1e-12);
    const double expected =
        std::max(ec.reward_floor, penalty_reward(s.u, s.delta, ec.lambda, ec.reward_scale) - 2.0 * err * err);
    CHECK_NEAR(s.reward, expected, 1e-12);
    if (k >= 5000 && charged) errors.push_back(std::abs(err));
  }
  return median(errors);
}

void reward_term() {
  // Zero residual on the x1 plant: the reference's own closed loop, so the error is small.
  const bullet::RabbitEnv::Action zero = bullet::RabbitEnv::Action::Zero();
  const double own = median_error(zero);
  CHECK(std::isfinite(own) && own < 0.05);
  // A constant residual on the stance hip walks another gait: the error grows.
  bullet::RabbitEnv::Action push = zero;
  push(0) = 0.25;
  const double other = median_error(push);
  std::printf("median |phase-rate error|: own gait %.4f, pushed %.4f 1/s\n", own, other);
  CHECK(std::isfinite(other) && other > 3 * own);
  // Weight 0: no phase term, the error is not computed.
  bullet::RabbitEnvConfig ec;
  bullet::RabbitEnv env(ec);
  env.reset_to(ec.plant.gait.q0, ec.plant.gait.dq0);
  env.step(zero);
  CHECK(env.last_step().phase_rate_error == 0 && env.phase_rate_reference().tau_dot.empty());
  bullet::RabbitEnvConfig bad = ec;
  bad.phase_rate_weight = -1;
  CHECK_THROWS(bullet::RabbitEnv{bad});
}

void falling_reference_refused() {
  const bullet::RabbitEnvConfig ec;
  rabbit::ControllerConfig weak = bullet::RabbitEnv::nominal_config(ec);
  weak.torque_limit = 2.0;  // a 2 N m box cannot walk
  CHECK_THROWS(bullet::phase_rate_reference(ec.base_model, ec.plant, weak));
}
}  // namespace

int main() {
  interpolation();
  reference_matches_a_walk();
  reward_term();
  falling_reference_refused();
  return minnorm_test::report();
}
