// The RABBIT learning environment on the Bullet plant and the learned controller
// (minnorm_bullet/rabbit_env.hpp).
#include "minnorm_bullet/rabbit_env.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <utility>

#include "minnorm/core/random.hpp"
#include "minnorm/core/require.hpp"
#include "minnorm/loss/penalty_loss.hpp"

namespace minnorm::bullet {

RabbitObservation rabbit_observation(const Q& q, const Q& qdot, const U& u_m, double tau, double limit) {
  RabbitObservation o;
  o << q, qdot, u_m / limit, tau;
  return o;
}

std::array<double, 5> draw_link_mass_factors(double lo, double hi, double plant_mass_scale, Rng& rng) {
  MINNORM_REQUIRE(valid_link_mass_range(lo, hi) && hi > 0 && plant_mass_scale > 0, "draw_link_mass_factors: [", lo,
                  ", ", hi, "] x at plant scale ", plant_mass_scale, ": expected 0 < lo <= hi");
  std::array<double, 5> f{};
  for (double& x : f) x = uniform(rng, lo, hi) / plant_mass_scale;
  return f;
}

RabbitEnv::RabbitEnv(const RabbitEnvConfig& config)
    : config_(config),
      gait_(config.plant.gait),
      plant_model_(config.base_model.scaled(config.plant_mass_scale)),
      nominal_(config.base_model, gait_, nominal_config(config)),
      plant_(plant_model_, config.plant),
      bound_(4, config.residual_limit, config.torque_limit),
      noise_rng_(config.noise_seed) {
  const auto prob = [](double p) { return p >= 0 && p <= 1; };
  MINNORM_REQUIRE(
      config.residual_limit > 0 && config.lambda >= 0 && config.reward_scale > 0 && config.max_episode_time > 0 &&
          prob(config.published_start_prob) && prob(config.buffer_start_prob) && prob(config.chain_prob) &&
          config.published_start_prob + config.buffer_start_prob <= 1 && config.start_buffer_capacity >= 1 &&
          config.end_on_stance_lift >= 0 && valid_link_mass_range(config.link_mass_min, config.link_mass_max) &&
          config.noise.sigma_q >= 0 && config.noise.sigma_qdot >= 0 && config.noise.sigma_u >= 0 &&
          config.phase_rate_weight >= 0 && std::isfinite(config.phase_rate_weight) &&
          config.phase_rate_grace_periods >= 0,
      "RabbitEnv: residual_limit ", config.residual_limit, ", lambda ", config.lambda, ", reward_scale ",
      config.reward_scale, ", max_episode_time ", config.max_episode_time, ", published_start_prob ",
      config.published_start_prob, ", buffer_start_prob ", config.buffer_start_prob, ", chain_prob ", config.chain_prob,
      ", start_buffer_capacity ", config.start_buffer_capacity, ", end_on_stance_lift ", config.end_on_stance_lift,
      ", link masses [", config.link_mass_min, ", ", config.link_mass_max, "] x, noise ", config.noise.sigma_q,
      " rad, ", config.noise.sigma_qdot, " rad/s, ", config.noise.sigma_u, " N m, phase_rate_weight ",
      config.phase_rate_weight, ", phase_rate_grace_periods ", config.phase_rate_grace_periods);
  if (config.phase_rate_weight > 0) {
    RabbitPlantConfig model_plant = config.plant;  // the designer's model: every link as the model's
    model_plant.link_mass_factors = {1, 1, 1, 1, 1};
    phase_ref_ = bullet::phase_rate_reference(config.base_model, model_plant, nominal_config(config));
  }
}

rabbit::ControllerConfig RabbitEnv::nominal_config(const RabbitEnvConfig& c) {
  rabbit::ControllerConfig cc;
  cc.law = rabbit::Law::min_norm_u;
  cc.torque_limit = c.torque_limit;
  return cc;
}

RabbitEnv::Observation RabbitEnv::reset(Rng& rng) {
  // Every branch draws the same numbers from rng whatever is chosen, so the choice does not shift the
  // generator's later draws.
  const double u_chain = uniform(rng, 0.0, 1.0), u_start = uniform(rng, 0.0, 1.0);
  const std::uint64_t seed = rng() | (std::uint64_t{1} << 63);
  std::array<double, 5> factors{1, 1, 1, 1, 1};
  if (random_masses())  // drawn only then, so the default draws stay as they were
    factors = draw_link_mass_factors(config_.link_mass_min, config_.link_mass_max, config_.plant_mass_scale, rng);
  if (last_stepped_ && u_chain < config_.chain_prob && !plant_.fallen()) {
    // Go on from the plant's state: only the episode clock restarts.
    t_ = 0;
    since_reset_periods_ = 0, off_run_ = 0;
    last_stepped_ = false;
    start_kind_ = RabbitStart::chained;
    return observation();
  }
  if (random_masses()) {
    RabbitPlantConfig pc = config_.plant;
    pc.link_mass_factors = factors;
    plant_ = RabbitPlant(plant_model_, pc);
  }
  Q q = gait_.q0, v = gait_.dq0;
  RabbitStart kind = RabbitStart::published;
  if (u_start >= config_.published_start_prob) {
    if (!start_buffer_.empty() && u_start < config_.published_start_prob + config_.buffer_start_prob) {
      const auto& s = start_buffer_[static_cast<size_t>(seed % start_buffer_.size())];
      q = s.first, v = s.second;
      kind = RabbitStart::buffer;
    } else {
      perturbed_start(plant_model_, gait_, seed, config_.start_sq, config_.start_sv, q, v);
      kind = RabbitStart::perturbed;
    }
  }
  Observation o = reset_to(q, v);
  start_kind_ = kind;
  return o;
}

RabbitEnv::Observation RabbitEnv::reset_to(const Q& q, const Q& qdot) {
  plant_.set_state(q, qdot);
  t_ = 0;
  since_reset_periods_ = 0, off_run_ = 0;
  last_stepped_ = false;
  start_kind_ = RabbitStart::given;
  evaluate_nominal();
  return observation();
}

StepResult<RabbitEnv::Observation> RabbitEnv::step(const Action& a) {
  MINNORM_CHECK_FINITE(a, "RabbitEnv::step action");
  RabbitStepInfo& s = info_;
  s = RabbitStepInfo{};
  s.u_m = nominal_out_.u;
  s.V0 = V_;
  s.rate0 = rate_;
  s.u = bound_.compose(s.u_m, a);
  if (config_.noise.sigma_u > 0) {
    add_actuator_noise(config_.noise, s.u, noise_rng_);
    s.u = s.u.cwiseMax(-config_.torque_limit).cwiseMin(config_.torque_limit);
  }
  const auto t0 = std::chrono::steady_clock::now();
  const StepEvent ev = plant_.step(s.u);
  const auto t1 = std::chrono::steady_clock::now();
  plant_seconds_ += std::chrono::duration<double>(t1 - t0).count();
  t_ += RabbitPlant::dt;
  ++plant_steps_;
  evaluate_nominal();
  s.V1 = V_;
  s.stepped = ev.stepped;
  s.fell = ev.fell;
  // The early fall: the stance toe off the ground for end_on_stance_lift periods in a row (outside a grace
  // of 20 periods after the start or a touchdown, as walk.hpp's fall precursors).
  ++since_reset_periods_;
  if (ev.stepped)
    since_reset_periods_ = 0, off_run_ = 0;
  else if (since_reset_periods_ > 20)
    off_run_ = plant_.stance_force().touching ? 0 : off_run_ + 1;
  if (!s.fell && config_.end_on_stance_lift > 0 && off_run_ >= config_.end_on_stance_lift)
    s.fell = s.stance_lifted = true;
  if (ev.stepped && !s.fell) {
    // The start buffer: the post-impact state this policy reached.
    const std::pair<Q, Q> st(plant_.q(), plant_.qdot());
    if (static_cast<int>(start_buffer_.size()) < config_.start_buffer_capacity)
      start_buffer_.push_back(st);
    else
      start_buffer_[buffer_next_] = st;
    buffer_next_ = (buffer_next_ + 1) % static_cast<size_t>(config_.start_buffer_capacity);
  }
  // Across the step switch V jumps (impact and relabelling): no input explains it, so no penalty.
  s.delta = ev.stepped ? 0.0 : delta_tilde(s.V0, s.V1, s.rate0, RabbitPlant::dt);
  // Not in the first periods after a touchdown or a start: Bullet spreads an impact over one or two periods, and
  // tau_dot rings there (to -5 1/s against 2.4 on the gait) whatever the input does.
  double phase_cost = 0;
  if (config_.phase_rate_weight > 0 && since_reset_periods_ >= config_.phase_rate_grace_periods) {
    const Q& q = plant_.q();
    s.phase_rate_error = rabbit::phase_tau_dot(gait_, plant_.qdot()) - phase_ref_(rabbit::phase_tau(gait_, q));
    phase_cost = config_.phase_rate_weight * s.phase_rate_error * s.phase_rate_error;
  }
  s.reward =
      std::max(config_.reward_floor, penalty_reward(s.u, s.delta, config_.lambda, config_.reward_scale) - phase_cost);
  if (s.fell) s.reward -= config_.fall_penalty;
  s.time_limit = !s.fell && !s.stepped && t_ >= config_.max_episode_time - 0.5 * RabbitPlant::dt;
  last_stepped_ = s.stepped && !s.fell;
  StepResult<Observation> r;
  r.observation = observation();
  r.reward = s.reward;
  r.terminated = s.fell;
  // The walk goes on after a step switch: it ends the episode but bootstraps (a terminal there
  // would reward stepping early, since every reward is negative).
  r.truncated = !s.fell && (s.stepped || s.time_limit);
  return r;
}

RabbitEnv::Observation RabbitEnv::observation() const {
  return rabbit_observation(seen_q_, seen_qdot_, nominal_out_.u, nominal_out_.tau, config_.residual_limit);
}

void RabbitEnv::evaluate_nominal() {
  const auto t0 = std::chrono::steady_clock::now();
  seen_q_ = plant_.q(), seen_qdot_ = plant_.qdot();
  const NoiseLevel& n = config_.noise;
  if (n.sigma_q > 0 || n.sigma_qdot > 0) {
    add_sensor_noise(n, seen_q_, seen_qdot_, noise_rng_);
    nominal_out_ = nominal_.evaluate(seen_q_, seen_qdot_);
    V_ = nominal_.clf_value(plant_.q(), plant_.qdot());
    rate_ = nominal_.clf_rate(plant_.q(), plant_.qdot());
  } else {
    nominal_out_ = nominal_.evaluate(seen_q_, seen_qdot_);
    V_ = nominal_out_.V, rate_ = nominal_out_.rate;
  }
  controller_seconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

namespace {
rabbit::ControllerConfig learned_nominal_config(double torque_limit) {
  rabbit::ControllerConfig cc;
  cc.torque_limit = torque_limit;
  return cc;
}
}  // namespace

template <class Scalar>
LearnedRabbitController<Scalar>::LearnedRabbitController(SquashedGaussianPolicy<Scalar> actor, const rabbit::Gait& gait,
                                                         double residual_limit, double torque_limit,
                                                         const rabbit::Model& nominal_model)
    : residual_(std::move(actor), ResidualBound(4, residual_limit, torque_limit)),
      nominal_(nominal_model, gait, learned_nominal_config(torque_limit)) {
  MINNORM_REQUIRE(residual_.actor().obs_dim() == rabbit_obs_dim && residual_.actor().act_dim() == 4,
                  "LearnedRabbitController: actor has obs ", residual_.actor().obs_dim(), ", act ",
                  residual_.actor().act_dim(), "; expected ", rabbit_obs_dim, ", 4");
}

template <class Scalar>
U LearnedRabbitController<Scalar>::act(const Q& q, const Q& qdot, Workspace& ws) const {
  const rabbit::ControlOutput o = nominal_.evaluate(q, qdot);
  return residual_.act(rabbit_observation(q, qdot, o.u, o.tau, residual_.bound().scale(0)), o.u, ws);
}

template class LearnedRabbitController<float>;
template class LearnedRabbitController<double>;

}  // namespace minnorm::bullet
