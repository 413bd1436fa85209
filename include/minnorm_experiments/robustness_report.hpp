// The robustness study's results as people read them (robustness.hpp gives the walks): mean steps per
// (controller, noise level, mass scale) cell over the noise seeds and the share of walks at the cap, then the
// study's CSV (one row per cell and seed), heat map (one panel per controller) and summary.json entries.
#pragma once

#include <string>
#include <vector>

#include "minnorm/io/heatmap_svg.hpp"
#include "minnorm/io/json.hpp"
#include "minnorm_experiments/robustness.hpp"

namespace minnorm::experiments {

struct RobustnessSummary {
  // Per controller entry of RobustnessConfig::controllers: its key in the CSV and JSON ("nominal", "true",
  // "learned"; learned_1, learned_2, ... when there are several) and its panel title.
  std::vector<std::string> keys, titles;
  std::vector<std::vector<std::vector<double>>> mean_steps;  // [controller][noise][mass], mean over seeds
  std::vector<double> overall_mean_steps, fraction_at_cap;   // per controller, over every walk
};

// "no noise", "q noise 0.001 rad", "qdot noise 0.02 rad/s", "u noise 10 N m" (one kind at a time).
std::string noise_level_label(const bullet::NoiseLevel& n);

// learned_titles: a panel title per learned policy, in order.
RobustnessSummary summarize_robustness(const RobustnessConfig& c, const std::vector<RobustnessWalk>& walks,
                                       const std::vector<std::string>& learned_titles);

// robustness.csv: mass_scale, sigma_q, sigma_qdot, sigma_u, seed, then steps_<key> and torque_rms_<key>.
void write_robustness_csv(io::OutputSet& out, const std::string& name, const RobustnessConfig& c,
                          const std::vector<RobustnessWalk>& walks, const RobustnessSummary& s);

// The heat map: one panel per controller, rows the noise levels, columns the mass scales, 0 to the cap; `notes`
// under it, and a filter on what the controllers see (c.obs_filter_hz) named in the title and a last note.
io::Heatmap robustness_heatmap(const RobustnessConfig& c, const RobustnessSummary& s, std::vector<std::string> notes);

// The grid and, under each controller's key, mean_steps, fraction_at_cap and the mean per noise level.
void set_robustness_json(io::Json& j, const RobustnessConfig& c, const RobustnessSummary& s);

}  // namespace minnorm::experiments
