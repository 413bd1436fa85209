// Walks from many perturbed starts, reported as a distribution: every controller walks from every
// start of a list of perturbed_start seeds on the Bullet plant, up to a step cap, and each controller's walks
// are summarized as how many reach each milestone (e.g. 100 and 1,000 steps), the median steps walked, and
// why the falls happen (walk.hpp's FallCause). The walks are independent and run on threads with
// core/parallel.hpp, one block per walk, each with its own plant and controller: every thread count gives
// the same numbers, bit for bit. Used by train_rabbit's final evaluation, its model selection and
// apps/walk_study.cpp (the long walks).
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "minnorm/io/json.hpp"
#include "minnorm/rabbit/hybrid_sim.hpp"
#include "minnorm_bullet/perturbed_start.hpp"
#include "minnorm_bullet/rabbit_env.hpp"
#include "minnorm_bullet/walk.hpp"

namespace minnorm::bullet {

// Seeds of the starts, kept apart so that training, model selection and evaluation never share a start: training
// episodes draw 64-bit seeds with the top bit set (RabbitEnv::reset); model selection during training uses
// selection_start_seed + i; the final evaluation and the study use evaluation_start_seed + i; the screening that
// picks the best of several training runs (train_rabbit --restarts) uses screening_start_seed + i.
inline constexpr std::uint64_t selection_start_seed = 100;
inline constexpr std::uint64_t evaluation_start_seed = 1000;
inline constexpr std::uint64_t screening_start_seed = 2000;
std::vector<std::uint64_t> start_seed_range(std::uint64_t first, int count);

// A controller of the study: its name and a factory that gives each walk its own instance.
struct StudyController {
  std::string name;
  std::function<rabbit::TorqueLaw()> make;
};

// The nominal (law (a) on the x1 model) and true-model (law (a) on the plant's model) references, and a
// learned residual policy, as study controllers on the environment's plant and torque box.
StudyController nominal_study_controller(const RabbitEnvConfig& ec);
StudyController true_model_study_controller(const RabbitEnvConfig& ec);
// The two references by name: "nominal" or "true" (anything else is refused).
StudyController reference_study_controller(const std::string& name, const RabbitEnvConfig& ec);
StudyController learned_study_controller(std::string name, const SquashedGaussianPolicy<float>& actor,
                                         const RabbitEnvConfig& ec);

// The milestones a study of walks capped at max_steps reports: 100 steps and the cap (one of them if equal).
std::vector<int> walk_milestones(int max_steps);

struct WalkStudyConfig {
  std::vector<std::uint64_t> start_seeds = start_seed_range(evaluation_start_seed, 20);
  StartPerturbation perturbation{};  // 0.025 rad, 0.1 rad/s (perturbed_start.hpp); the swing toe lifted onto the ground
  int max_steps = 1000;
  std::vector<int> milestones = {100, 1000};  // reported: walks reaching at least this many steps
  int threads = 1;
  int record_starts = 0;  // keep the 1 ms samples of the walks from the first this many starts (about 0.3 kB a period)
  RabbitEnvConfig env{};  // plant mass scale and settings, torque box
  // Sensor and actuator noise of every walk (walk.hpp's noisy_controller; none by default). The walk from
  // start seed s draws with derive_seed(noise_seed, s): every controller sees the same noise from the same
  // start, and the numbers do not depend on the thread count.
  NoiseLevel noise{};
  std::uint64_t noise_seed = 0;
  // A low-pass filter on what every controller sees, after the sensor noise (walk.hpp's filtered_controller),
  // Hz; 0: none.
  double obs_filter_hz = 0;
  // Robots that are not the model: with link_mass_max > 0 the walk from start seed s is on a plant whose links'
  // masses are drawn (draw_link_mass_factors, rabbit_env.hpp) in [link_mass_min, link_mass_max] x the model's
  // with derive_seed(mass_seed, s): one robot per start, the same for every controller. 0: env's plant.
  double link_mass_min = 0, link_mass_max = 0;
  std::uint64_t mass_seed = 0;
};

struct StudyWalk {
  int controller = 0, start = 0;  // indices into the controllers and WalkStudyConfig::start_seeds
  std::uint64_t start_seed = 0;
  PerturbedStart start_state{};
  WalkResult result;  // samples only for the first WalkStudyConfig::record_starts starts
};

struct WalkDistribution {
  std::string name;
  int walks = 0;
  std::vector<int> milestones, reached;  // reached[i]: walks with steps_walked >= milestones[i]
  double median_steps = 0;
  int min_steps = 0, max_steps = 0, fell = 0;
  std::array<int, fall_cause_count> causes{};  // falls by FallCause
  // Torque rms and speed: medians over the walks that reached the first milestone (walking, not falling).
  double torque_rms_median = 0, speed_median = 0, tracking_error_rms_median = 0;
  // Gait metrics (walk_report.hpp's gait_metrics_json), medians over the same walks: the speed against the
  // design's, each walk's mean step time and length, its Poincare changes to the steps k-1 and k-2, its
  // torque smoothness; and the walks of each period class (core/periodicity.hpp), over all walks.
  rabbit::GaitDesign design{};
  double speed_ratio_median = 0, step_time_mean_median = 0, step_length_mean_median = 0;
  double pre_impact_change_median = 0, pre_impact_change2_median = 0;
  double torque_change_mean_median = 0, torque_power_above_median = 0, torque_cut_hz = 50;
  std::array<int, 4> periods{};  // by Period: unknown, one, two, neither
  double sim_seconds = 0;        // total simulated time
  std::vector<int> steps;        // per start, in start order
};

// Every (controller, start) walk, in the order controller-major; progress(done, total) is called (serialized)
// after each walk.
std::vector<StudyWalk> run_walk_study(const WalkStudyConfig& cfg, const std::vector<StudyController>& controllers,
                                      const std::function<void(long done, long total)>& progress = {});

std::vector<WalkDistribution> summarize_walk_study(const WalkStudyConfig& cfg,
                                                   const std::vector<StudyController>& controllers,
                                                   const std::vector<StudyWalk>& walks);

// JSON of one distribution: walks, reached_<m> for every milestone, median/min/max steps, falls by cause,
// torque rms / speed / tracking medians, steps per start; then the gait metrics: design_speed,
// speed_ratio_median, step_time_mean_median, step_length_mean_median, pre_impact_change_median,
// pre_impact_change2_median, torque_change_mean_median, torque_power_above_<cut>hz_median and "periods"
// (walks per class: one, two, neither, unknown).
io::Json distribution_json(const WalkDistribution& d);
// One line: "learned: 1000 steps from 18/20 (100: 19/20), median 1000; falls: 1 torso angle, 1 stance toe lifted".
std::string distribution_line(const WalkDistribution& d);
// walks.csv: one row per walk (controller, start seed, start's swing toe, steps, fall cause, metrics, and its periodicity:
// the median Poincare change after step 20, the largest of the last 5 changes, the period as core/periodicity.hpp's code
// 0 unknown, 1 one, 2 two, 3 neither).
void write_study_walks_csv(const std::string& path, const std::vector<StudyController>& controllers,
                           const std::vector<StudyWalk>& walks);
// Steps walked from each start, one row of marks per controller (log axis), as a self-contained SVG.
void write_study_svg(const std::string& path, const std::string& title, const std::vector<WalkDistribution>& d,
                     int max_steps);

// A learning curve from policy snapshots (train_rabbit --snapshots): for each run and env step, how many of the
// study's starts the snapshot walked to the cap, and its median steps.
struct StudyCurvePoint {
  std::string run;
  long long env_step = 0;
  int reached = 0, walks = 0;
  double median_steps = 0;
};
// "…/policy_5000.ckpt" -> 5000; -1 if the name does not have that form.
long long snapshot_env_step(const std::string& path);
// Short, distinct names for policy files, one per path, for reports keyed by name: a train_rabbit run's
// "<run>/policy.ckpt" (or "<run>/snapshots/policy_<step>.ckpt") is named by its run folder, any other file by its
// name without ".ckpt"; where two paths would share a name, both are named by their whole path (so policies kept
// side by side in one folder, or runs of one name in two places, are never merged). The same path twice is refused.
std::vector<std::string> policy_names(const std::vector<std::string>& paths);
void write_study_curve(const std::string& csv_path, const std::string& svg_path, const std::string& title,
                       const std::vector<StudyCurvePoint>& points, int max_steps);

}  // namespace minnorm::bullet
