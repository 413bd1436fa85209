// The RABBIT learning environment (paper section IV-B) on the Bullet plant at mass scale 2: one walking
// step per episode, u = u_m + S a with u_m the nominal min-norm law (a) on the x1 model and a in [-1, 1]^4,
// reward -(||u||^2 + lambda max(0, Delta~)) scaled, Delta~ = (V(x_{k+1}) - V(x_k)) / dt + rate V(x_k)
// measured from the plant at 1 ms (Westenbroek et al., CDC 2020). The learner sees transitions only, never the
// masses. "Feasibility experiment" below: one made for this project in Python before this code (SAC on the
// pinned-toe hybrid model that rabbit/hybrid_sim.hpp simulates, mass x2, 1 ms, one walking step per episode).
#pragma once

#include <Eigen/Core>
#include <array>
#include <memory>
#include <utility>
#include <vector>

#include "minnorm/core/concepts.hpp"
#include "minnorm/core/random.hpp"
#include "minnorm/policy/residual_mlp_policy.hpp"
#include "minnorm/rabbit/controllers.hpp"
#include "minnorm/rabbit/model_files.hpp"
#include "minnorm_bullet/perturbed_start.hpp"
#include "minnorm_bullet/phase_rate_reference.hpp"
#include "minnorm_bullet/walk.hpp"

namespace minnorm::bullet {

struct RabbitEnvConfig {
  double plant_mass_scale = 2.0;  // the paper's plant: every link twice the model
  // S, N m per joint. Feasibility experiment: the ideal residual is u_m itself (law (a) scales with the masses;
  // peak about 58 N m); clipped to 20 N m it walked 6 steps of 30, to 40 N m 24.
  double residual_limit = 40;
  // Above the CLF-QP multiplier 2 ||u*|| / ||b||, along the x2 gait 1.0e4 (median) to 1.5e4 (p99); with lambda
  // 1,000 every run of the feasibility experiment fell within 3 to 6 steps.
  double lambda = 1e4;
  // Rewards are multiplied by this: the true-model controller's ||u||^2 (about 4 x 43^2) gives -0.07
  // per 1 ms step, so returns over the gamma = 0.99 horizon stay of order 1 to 10.
  double reward_scale = 1e-5;
  // Per-step floor (after scaling, before the fall penalty): a fall's blow-up makes max(0, Delta~) reach
  // thousands and would dominate the critic's squared error (feasibility experiment: critic loss 300 to 1,500
  // in runs with falls, 0.02 to 1 without).
  double reward_floor = -5;
  double fall_penalty = 10;       // subtracted at a fall (terminated)
  double torque_limit = 150;      // the actuator box on the applied u (public code: 150 N m)
  double max_episode_time = 0.8;  // s without a touchdown (the gait's step takes 0.48 s): truncation
  // Starts (reset). With probability chain_prob, after an episode that ended with a step, the next one goes
  // on from the plant's state as it is (the policy's own post-impact state: "chaining"). Otherwise:
  // the published post-impact state with probability published_start_prob; a post-impact state stored from
  // an earlier training episode (the start buffer, filled at every step switch) with probability
  // buffer_start_prob once it holds any; else a perturbed start (perturbed_start.hpp: angles N(0, start_sq^2),
  // velocities N(0, start_sv^2), the swing toe lifted onto the ground) with a 64-bit seed whose top bit is
  // set, so training never draws the small seeds of model selection and evaluation (walk_study.hpp).
  double chain_prob = 0.0;
  double published_start_prob = 0.2;
  double buffer_start_prob = 0.0;
  int start_buffer_capacity = 256;  // oldest states are overwritten
  double start_sq = 0.0125, start_sv = 0.05;
  // End an episode as a fall (terminated, with the fall penalty) as soon as the stance toe has been off the
  // ground for this many 1 ms periods in a row, outside the first 20 periods after a start or a touchdown;
  // 0: only the plant's fall conditions. A point-foot walker whose stance toe lifts is falling (17 of 20 falls
  // of the nominal controller begin so, walk_study), and the blow-up after it is the part of a fall whose
  // large rewards dominate the critic (reward_floor).
  int end_on_stance_lift = 0;
  // A robot that is not the model (domain randomization): with link_mass_max > 0, every start that is not
  // chained draws each of the five links' mass and inertia independently and uniformly in [link_mass_min,
  // link_mass_max] x the model's (RabbitPlantConfig::link_mass_factors; the rotors stay at plant_mass_scale);
  // a chained start keeps its robot. 0 (default): every link at plant_mass_scale.
  double link_mass_min = 0, link_mass_max = 0;
  // Sensor and actuator noise while training (walk.hpp's NoiseLevel, as the walks apply it): the policy and
  // the nominal law see q + n_q, qdot + n_qdot; the plant gets u + n_u, then the torque box. The reward's V
  // is taken at the plant's exact state (in simulation the measurement of Delta~ need not be noisy; over
  // 1 ms, 1e-3 rad of noise on q would swamp it). Drawn from noise_seed; none by default.
  NoiseLevel noise{};
  std::uint64_t noise_seed = 0;
  // The designed gait's speed (phase_rate_reference.hpp): with phase_rate_weight > 0 every step's reward also
  // loses phase_rate_weight (tau_dot - tau_dot_ref(tau))^2 (after scaling, s^-2), tau_dot_ref the phase rate of
  // the nominal controller's own gait on the x1 model. The CLF term alone leaves the speed free: policies trained
  // without it walked 0.65 to 1.06 x the design speed from one snapshot to the next (one run, 8 starts x 30 steps).
  double phase_rate_weight = 0;
  int phase_rate_grace_periods = 3;  // no phase term in this many 1 ms periods after a touchdown or a start
  RabbitPlantConfig plant{};
  // The x1 model (default: the built-in one; the apps' --model reads a URDF): the nominal controller's
  // model, and the plant's scaled by plant_mass_scale.
  rabbit::Model base_model{};
};

// A link-mass range as RabbitEnvConfig and WalkStudyConfig take it: both ends 0 (off), or 0 < lo <= hi.
inline bool valid_link_mass_range(double lo, double hi) { return (lo == 0 && hi == 0) || (lo > 0 && lo <= hi); }

// A robot whose five links are each scaled alike in mass and inertia, drawn independently and uniformly in
// [lo, hi] x the model's, as RabbitPlantConfig::link_mass_factors on a plant built at plant_mass_scale.
std::array<double, 5> draw_link_mass_factors(double lo, double hi, double plant_mass_scale, Rng& rng);

// The model, gait and toe radius of the apps' --model / --gait files into an environment's configuration; its
// torque box is cut to the model's effort limit (call it after setting env.torque_limit).
inline void use_model_files(RabbitEnvConfig& env, const rabbit::RabbitModelFiles& files) {
  env.base_model = files.model();
  env.torque_limit = env.base_model.torque_box(env.torque_limit);
  env.plant.gait = files.gait;
  env.plant.toe_radius = files.description.toe_radius;
}

// Observation, 19 entries: q (7; x from the stance toe), qdot (7), u_m / S (4) and the phase tau.
// Feasibility experiment: u_m in the observation made 3 of 3 seeds walk against 2 of 3 with q, qdot alone.
inline constexpr int rabbit_obs_dim = 19;
// Fixed size, so the learned controller builds it on the stack every control period.
using RabbitObservation = Eigen::Matrix<double, rabbit_obs_dim, 1>;
RabbitObservation rabbit_observation(const Q& q, const Q& qdot, const U& u_m, double tau, double limit);

// What the last step saw (for tests, logs and the reward's hand check).
struct RabbitStepInfo {
  U u_m = U::Zero(), u = U::Zero();
  double V0 = 0, V1 = 0, rate0 = 0, delta = 0;  // delta = Delta~ (0 at a step switch: the impact jump)
  double phase_rate_error = 0;                  // tau_dot - tau_dot_ref(tau) after the step (0 when not charged)
  double reward = 0;
  bool stepped = false, fell = false, time_limit = false;
  bool stance_lifted = false;  // the fall was called early: the stance toe lifted (end_on_stance_lift)
};

// Where the current episode started (for the learning curve).
enum class RabbitStart { published, perturbed, buffer, chained, given };

class RabbitEnv {
 public:
  using Observation = Eigen::VectorXd;
  using Action = Eigen::Matrix<double, 4, 1>;

  explicit RabbitEnv(const RabbitEnvConfig& config = {});

  // The nominal controller's settings: law (a) on the x1 model, the actuator box of `c`.
  static rabbit::ControllerConfig nominal_config(const RabbitEnvConfig& c);

  int observation_dim() const { return rabbit_obs_dim; }
  int action_dim() const { return 4; }

  // A start drawn from rng (see RabbitEnvConfig), then the episode from there.
  Observation reset(Rng& rng);
  Observation reset_to(const Q& q, const Q& qdot);
  RabbitStart last_start() const { return start_kind_; }
  int start_buffer_size() const { return static_cast<int>(start_buffer_.size()); }

  StepResult<Observation> step(const Action& a);

  const RabbitStepInfo& last_step() const { return info_; }
  const rabbit::ControlOutput& nominal_output() const { return nominal_out_; }
  Observation observation() const;
  RabbitPlant& plant() { return plant_; }
  const rabbit::Model& plant_model() const { return plant_model_; }
  const rabbit::RabbitController& nominal() const { return nominal_; }
  const rabbit::Gait& gait() const { return gait_; }
  const RabbitEnvConfig& config() const { return config_; }
  // The designed gait's phase rate (computed only with phase_rate_weight > 0; else empty).
  const PhaseRateReference& phase_rate_reference() const { return phase_ref_; }
  // Time spent in the plant and in the nominal controller (for the report), and plant steps taken.
  double plant_seconds() const { return plant_seconds_; }
  double controller_seconds() const { return controller_seconds_; }
  long long plant_steps() const { return plant_steps_; }

 private:
  void evaluate_nominal();
  bool random_masses() const { return config_.link_mass_max > 0; }

  RabbitEnvConfig config_;
  rabbit::Gait gait_;
  rabbit::Model plant_model_;
  rabbit::RabbitController nominal_;
  RabbitPlant plant_;
  ResidualBound bound_;  // u = clip(u_m + S a) in the actuator box
  PhaseRateReference phase_ref_;
  rabbit::ControlOutput nominal_out_{};
  RabbitStepInfo info_{};
  double t_ = 0, plant_seconds_ = 0, controller_seconds_ = 0;
  long long plant_steps_ = 0;
  int since_reset_periods_ = 0, off_run_ = 0;  // periods since the start or the last touchdown; stance toe off
  bool last_stepped_ = false;                  // the previous episode ended with a step (chaining)
  RabbitStart start_kind_ = RabbitStart::given;
  // What the controller saw (the plant's state plus the sensor noise) and the exact state's V and rate.
  Q seen_q_ = Q::Zero(), seen_qdot_ = Q::Zero();
  double V_ = 0, rate_ = 0;
  Rng noise_rng_;
  std::vector<std::pair<Q, Q>> start_buffer_;
  size_t buffer_next_ = 0;
};
static_assert(Environment<RabbitEnv>);

// The learned controller u = clip(u_m + S tanh(mu(obs))) (deterministic, policy/residual_mlp_policy.hpp), clipped
// to the actuator box: what the evaluation walks, train_rabbit's final evaluation and simulate_rabbit --controller
// learned run. Compiled for Scalar = float (train_rabbit's SAC) and double (src/bullet/rabbit_env.cpp). act only
// reads the controller: each caller brings its own Workspace, so one controller serves several threads at once.
template <class Scalar>
class LearnedRabbitController {
 public:
  using Workspace = typename ResidualMlpPolicy<Scalar>::Workspace;
  LearnedRabbitController(SquashedGaussianPolicy<Scalar> actor, const rabbit::Gait& gait, double residual_limit,
                          double torque_limit = 150, const rabbit::Model& nominal_model = rabbit::default_model());
  // In the caller's workspace (reused across calls, no allocation once sized).
  U act(const Q& q, const Q& qdot, Workspace& ws) const;
  // With a workspace of this call (a few small allocations): for one-off calls.
  U act(const Q& q, const Q& qdot) const {
    Workspace ws;
    return act(q, qdot, ws);
  }
  const SquashedGaussianPolicy<Scalar>& actor() const { return residual_.actor(); }

 private:
  ResidualMlpPolicy<Scalar> residual_;
  rabbit::RabbitController nominal_;
};

static_assert(rabbit::WalkingController<LearnedRabbitController<float>>);

}  // namespace minnorm::bullet
