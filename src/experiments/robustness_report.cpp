// The robustness study's summary, CSV, heat map and JSON (minnorm_experiments/robustness_report.hpp).
#include "minnorm_experiments/robustness_report.hpp"

#include <cstdio>

#include "minnorm/core/require.hpp"
#include "minnorm/io/csv.hpp"
#include "minnorm/io/format.hpp"

namespace minnorm::experiments {

std::string noise_level_label(const bullet::NoiseLevel& n) {
  char b[64];
  if (n.sigma_q > 0)
    std::snprintf(b, sizeof b, "q noise %g rad", n.sigma_q);
  else if (n.sigma_qdot > 0)
    std::snprintf(b, sizeof b, "qdot noise %g rad/s", n.sigma_qdot);
  else if (n.sigma_u > 0)
    std::snprintf(b, sizeof b, "u noise %g N m", n.sigma_u);
  else
    std::snprintf(b, sizeof b, "no noise");
  return b;
}

RobustnessSummary summarize_robustness(const RobustnessConfig& c, const std::vector<RobustnessWalk>& walks,
                                       const std::vector<std::string>& learned_titles) {
  const size_t nk = c.controllers.size(), nm = c.mass_scales.size(), nn = c.noises.size();
  MINNORM_REQUIRE(walks.size() == nk * nm * nn * static_cast<size_t>(c.seeds), "summarize_robustness: ", walks.size(),
                  " walks for a grid of ", nk * nm * nn * static_cast<size_t>(c.seeds));
  const size_t n_learned = robustness_learned_count(c);
  MINNORM_REQUIRE(learned_titles.size() == n_learned, "summarize_robustness: ", learned_titles.size(), " titles for ",
                  n_learned, " learned controllers");
  RobustnessSummary s;
  for (size_t k = 0, l = 0; k < nk; ++k) {
    const RobustController kind = c.controllers[k];
    if (kind == RobustController::learned) {
      s.keys.push_back(n_learned == 1 ? std::string("learned") : "learned_" + std::to_string(l + 1));
      s.titles.push_back(learned_titles[l++]);
    } else {
      s.keys.push_back(robust_controller_name(kind));
      s.titles.push_back(kind == RobustController::nominal ? "nominal (x1 model)" : "true model (x mass)");
    }
  }
  s.mean_steps.assign(nk, std::vector<std::vector<double>>(nn, std::vector<double>(nm, 0)));
  s.overall_mean_steps.assign(nk, 0);
  s.fraction_at_cap.assign(nk, 0);
  const double cells = static_cast<double>(walks.size() / nk);
  // Walks come in the order (mass, noise, seed, controller), controllers innermost.
  for (size_t i = 0; i < walks.size(); ++i) {
    const RobustnessWalk& w = walks[i];
    const size_t k = i % nk;
    s.mean_steps[k][static_cast<size_t>(w.noise_index)][static_cast<size_t>(w.mass_index)] +=
        w.steps_walked / static_cast<double>(c.seeds);
    s.overall_mean_steps[k] += w.steps_walked / cells;
    s.fraction_at_cap[k] += (w.steps_walked >= c.max_steps) / cells;
  }
  return s;
}

void write_robustness_csv(io::OutputSet& out, const std::string& name, const RobustnessConfig& c,
                          const std::vector<RobustnessWalk>& walks, const RobustnessSummary& s) {
  const size_t nk = c.controllers.size();
  std::vector<std::string> header = {"mass_scale", "sigma_q", "sigma_qdot", "sigma_u", "seed"};
  for (const std::string& k : s.keys) header.push_back("steps_" + k);
  for (const std::string& k : s.keys) header.push_back("torque_rms_" + k);
  io::CsvWriter csv(out.path(name), header);
  for (size_t i = 0; i + nk <= walks.size(); i += nk) {
    const RobustnessWalk& w = walks[i];
    std::vector<double> row = {w.mass_scale, w.noise.sigma_q, w.noise.sigma_qdot, w.noise.sigma_u,
                               static_cast<double>(w.seed_index)};
    for (size_t k = 0; k < nk; ++k) row.push_back(walks[i + k].steps_walked);
    for (size_t k = 0; k < nk; ++k) row.push_back(walks[i + k].torque_rms);
    csv.row(row);
  }
  csv.close();
}

io::Heatmap robustness_heatmap(const RobustnessConfig& c, const RobustnessSummary& s, std::vector<std::string> notes) {
  io::Heatmap hm;
  hm.title = "RABBIT on Bullet: steps walked (mean of " + std::to_string(c.seeds) + " seeds, cap " +
             std::to_string(c.max_steps) +
             (c.obs_filter_hz > 0 ? "; " + io::short_number(c.obs_filter_hz) + " Hz filter on what they see)" : ")");
  hm.xlabel = "plant mass scale";
  hm.colorbar_label = "steps";
  hm.vmin = 0, hm.vmax = c.max_steps;
  for (double m : c.mass_scales) hm.col_labels.push_back(io::short_number(m));
  for (const auto& n : c.noises) hm.row_labels.push_back(noise_level_label(n));
  for (size_t k = 0; k < s.titles.size(); ++k) hm.panels.push_back({s.titles[k], s.mean_steps[k]});
  hm.panels_per_row = 2;  // four panels in one row are a strip too thin to read at page width
  hm.notes = std::move(notes);
  if (c.obs_filter_hz > 0)
    hm.notes.push_back("Every controller sees q and qdot through a first-order low-pass at " +
                       io::short_number(c.obs_filter_hz) + " Hz, after the sensor noise.");
  return hm;
}

void set_robustness_json(io::Json& j, const RobustnessConfig& c, const RobustnessSummary& s) {
  j.set("mass_scales", c.mass_scales);
  std::vector<double> sq, sv, su;
  for (const auto& n : c.noises) sq.push_back(n.sigma_q), sv.push_back(n.sigma_qdot), su.push_back(n.sigma_u);
  j.set("sigma_q", sq).set("sigma_qdot", sv).set("sigma_u", su);
  for (size_t k = 0; k < s.keys.size(); ++k) {
    io::Json m;
    m.set("mean_steps", s.overall_mean_steps[k]).set("fraction_at_cap", s.fraction_at_cap[k]);
    m.set("title", s.titles[k]);
    for (size_t n = 0; n < c.noises.size(); ++n) m.set(noise_level_label(c.noises[n]), s.mean_steps[k][n]);
    j.set(s.keys[k], m);
  }
}

}  // namespace minnorm::experiments
