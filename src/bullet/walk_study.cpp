// Walks from many perturbed starts, as distributions (minnorm_bullet/walk_study.hpp).
#include "minnorm_bullet/walk_study.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <mutex>

#include "minnorm/core/parallel.hpp"
#include "minnorm/core/random.hpp"
#include "minnorm/core/require.hpp"
#include "minnorm/core/statistics.hpp"
#include "minnorm/io/csv.hpp"
#include "minnorm/io/format.hpp"
#include "minnorm/io/svg.hpp"
#include "minnorm_bullet/rabbit_training.hpp"

namespace minnorm::bullet {

std::vector<std::uint64_t> start_seed_range(std::uint64_t first, int count) {
  MINNORM_REQUIRE(count >= 0, "start_seed_range: count ", count);
  std::vector<std::uint64_t> v;
  for (int i = 0; i < count; ++i) v.push_back(first + static_cast<std::uint64_t>(i));
  return v;
}

namespace {
StudyController model_controller(std::string name, const RabbitEnvConfig& ec, double model_scale) {
  const rabbit::ControllerConfig cc = RabbitEnv::nominal_config(ec);
  const rabbit::Gait gait = ec.plant.gait;
  return {std::move(name), [cc, gait, model = ec.base_model.scaled(model_scale)] {
            return as_torque_law(std::make_shared<const rabbit::RabbitController>(model, gait, cc));
          }};
}
}  // namespace

std::vector<int> walk_milestones(int max_steps) {
  MINNORM_REQUIRE(max_steps >= 1, "walk_milestones: max_steps ", max_steps, ", expected >= 1");
  if (max_steps <= 100) return {max_steps};
  return {100, max_steps};
}

StudyController nominal_study_controller(const RabbitEnvConfig& ec) { return model_controller("nominal", ec, 1.0); }
StudyController true_model_study_controller(const RabbitEnvConfig& ec) {
  return model_controller("true", ec, ec.plant_mass_scale);
}
StudyController reference_study_controller(const std::string& name, const RabbitEnvConfig& ec) {
  MINNORM_REQUIRE(name == "nominal" || name == "true", "reference_study_controller: '", name,
                  "' is not nominal or true");
  return name == "nominal" ? nominal_study_controller(ec) : true_model_study_controller(ec);
}
StudyController learned_study_controller(std::string name, const SquashedGaussianPolicy<float>& actor,
                                         const RabbitEnvConfig& ec) {
  return {std::move(name),
          [actor, gait = ec.plant.gait, S = ec.residual_limit, box = ec.torque_limit, model = ec.base_model] {
            return as_torque_law(std::make_shared<const LearnedRabbitController<float>>(actor, gait, S, box, model));
          }};
}

std::vector<StudyWalk> run_walk_study(const WalkStudyConfig& cfg, const std::vector<StudyController>& controllers,
                                      const std::function<void(long, long)>& progress) {
  MINNORM_REQUIRE(!cfg.start_seeds.empty() && !controllers.empty() && cfg.max_steps >= 1 && cfg.threads >= 1,
                  "run_walk_study: ", cfg.start_seeds.size(), " starts, ", controllers.size(),
                  " controllers, max_steps ", cfg.max_steps, ", threads ", cfg.threads);
  MINNORM_REQUIRE(cfg.obs_filter_hz >= 0 && std::isfinite(cfg.obs_filter_hz), "run_walk_study: obs_filter_hz ",
                  cfg.obs_filter_hz, ", expected >= 0 (0: no filter)");
  const int ns = static_cast<int>(cfg.start_seeds.size()), nc = static_cast<int>(controllers.size());
  const rabbit::Model plant_model = cfg.env.base_model.scaled(cfg.env.plant_mass_scale);
  std::vector<PerturbedStart> starts;
  for (std::uint64_t s : cfg.start_seeds)
    starts.push_back(make_perturbed_start(plant_model, cfg.env.plant.gait, s, cfg.perturbation));
  std::vector<StudyWalk> walks(static_cast<size_t>(ns) * nc);
  std::mutex mu;
  long done = 0;
  // Long walks first would balance the threads better, but the order of blocks does not change any number.
  parallel_for_blocks(ns * nc, cfg.threads, [&](int b) {
    StudyWalk& w = walks[static_cast<size_t>(b)];
    w.controller = b / ns, w.start = b % ns;
    w.start_seed = cfg.start_seeds[static_cast<size_t>(w.start)];
    w.start_state = starts[static_cast<size_t>(w.start)];
    const rabbit::TorqueLaw c =
        noisy_controller(filtered_controller(controllers[static_cast<size_t>(w.controller)].make(), cfg.obs_filter_hz),
                         cfg.noise, derive_seed(cfg.noise_seed, w.start_seed));
    RabbitEnvConfig ec = cfg.env;
    if (cfg.link_mass_max > 0) {
      Rng rng(derive_seed(cfg.mass_seed, w.start_seed));
      ec.plant.link_mass_factors =
          draw_link_mass_factors(cfg.link_mass_min, cfg.link_mass_max, cfg.env.plant_mass_scale, rng);
    }
    w.result = rabbit_walk(ec, c, w.start_state.q, w.start_state.qdot, cfg.max_steps, w.start < cfg.record_starts);
    if (progress) {
      const std::lock_guard<std::mutex> lock(mu);
      progress(++done, static_cast<long>(walks.size()));
    }
  });
  return walks;
}

namespace {
// The median of the finite values (NaN if none).
double finite_median(const std::vector<double>& v) {
  std::vector<double> f;
  for (double x : v)
    if (std::isfinite(x)) f.push_back(x);
  return f.empty() ? std::nan("") : median(f);
}
double finite_or_nan(double x) { return std::isfinite(x) ? x : std::nan(""); }
}  // namespace

std::vector<WalkDistribution> summarize_walk_study(const WalkStudyConfig& cfg,
                                                   const std::vector<StudyController>& controllers,
                                                   const std::vector<StudyWalk>& walks) {
  const rabbit::GaitDesign design = rabbit::gait_design(cfg.env.base_model, cfg.env.plant.gait);
  std::vector<WalkDistribution> out;
  for (size_t k = 0; k < controllers.size(); ++k) {
    WalkDistribution d;
    d.name = controllers[k].name;
    d.milestones = cfg.milestones;
    d.reached.assign(cfg.milestones.size(), 0);
    std::vector<double> steps, torque, speed, track;
    std::vector<double> ratio, step_time, step_length, change1, change2, du, above;
    d.design = design;
    for (const StudyWalk& w : walks) {
      if (w.controller != static_cast<int>(k)) continue;
      const WalkResult& r = w.result;
      ++d.walks;
      d.steps.push_back(r.steps_walked);
      steps.push_back(r.steps_walked);
      for (size_t m = 0; m < cfg.milestones.size(); ++m)
        if (r.steps_walked >= cfg.milestones[m]) ++d.reached[m];
      if (r.fell) ++d.fell, ++d.causes[static_cast<size_t>(r.fall_cause)];
      const int walking = cfg.milestones.empty() ? 1 : cfg.milestones.front();
      if (r.steps_walked >= walking) {
        torque.push_back(r.torque_rms), speed.push_back(r.mean_speed), track.push_back(r.tracking_error_rms);
        ratio.push_back(r.mean_speed / design.speed);
        step_time.push_back(r.step_time_spread().mean), step_length.push_back(r.step_length_spread().mean);
        change1.push_back(r.pre_impact_change_quantile(0.5));
        change2.push_back(r.pre_impact_change_quantile(0.5, 20, 2));
        du.push_back(r.torque_change_mean), above.push_back(r.torque_power_above);
      }
      ++d.periods[static_cast<size_t>(r.period().period)];
      d.torque_cut_hz = r.torque_cut_hz;
      d.sim_seconds += r.sim_seconds;
    }
    if (!steps.empty()) {
      d.median_steps = median(steps);
      d.min_steps = static_cast<int>(*std::min_element(steps.begin(), steps.end()));
      d.max_steps = static_cast<int>(*std::max_element(steps.begin(), steps.end()));
    }
    const double nan = std::nan("");
    d.torque_rms_median = torque.empty() ? nan : median(torque);
    d.speed_median = speed.empty() ? nan : median(speed);
    d.tracking_error_rms_median = track.empty() ? nan : median(track);
    d.speed_ratio_median = finite_median(ratio);
    d.step_time_mean_median = finite_median(step_time), d.step_length_mean_median = finite_median(step_length);
    d.pre_impact_change_median = finite_median(change1), d.pre_impact_change2_median = finite_median(change2);
    d.torque_change_mean_median = finite_median(du), d.torque_power_above_median = finite_median(above);
    out.push_back(d);
  }
  return out;
}

io::Json distribution_json(const WalkDistribution& d) {
  io::Json j;
  j.set("walks", d.walks);
  for (size_t m = 0; m < d.milestones.size(); ++m) j.set("reached_" + std::to_string(d.milestones[m]), d.reached[m]);
  j.set("median_steps", d.median_steps).set("min_steps", d.min_steps).set("max_steps", d.max_steps).set("fell", d.fell);
  io::Json causes;
  for (int c = 1; c < fall_cause_count; ++c)
    causes.set(fall_cause_name(static_cast<FallCause>(c)), d.causes[static_cast<size_t>(c)]);
  j.set("fall_causes", causes);
  j.set("torque_rms_median", d.torque_rms_median).set("speed_median", d.speed_median);
  j.set("tracking_error_rms_median", d.tracking_error_rms_median).set("sim_seconds", d.sim_seconds);
  std::vector<double> s(d.steps.begin(), d.steps.end());
  j.set("steps_per_start", s);
  j.set("design_speed", d.design.speed).set("speed_ratio_median", d.speed_ratio_median);
  j.set("step_time_mean_median", d.step_time_mean_median).set("step_length_mean_median", d.step_length_mean_median);
  j.set("pre_impact_change_median", d.pre_impact_change_median);
  j.set("pre_impact_change2_median", d.pre_impact_change2_median);
  j.set("torque_change_mean_median", d.torque_change_mean_median);
  j.set("torque_power_above_" + io::short_number(d.torque_cut_hz) + "hz_median", d.torque_power_above_median);
  io::Json periods;
  for (Period p : {Period::one, Period::two, Period::neither, Period::unknown})
    periods.set(period_name(p), d.periods[static_cast<size_t>(p)]);
  j.set("periods", periods);
  return j;
}

std::string distribution_line(const WalkDistribution& d) {
  // (snprintf, not operator+ chains on std::to_string: those trip GCC 12's -Wrestrict false positive, bug 105329.)
  std::string s = d.name + ":";
  char b[96];
  for (size_t m = d.milestones.size(); m-- > 0;) {
    std::snprintf(b, sizeof b, " %d steps from %d/%d%s", d.milestones[m], d.reached[m], d.walks, m > 0 ? "," : "");
    s += b;
  }
  std::snprintf(b, sizeof b, "; median %g", d.median_steps);
  s += b;
  if (d.fell > 0) {
    s += "; falls:";
    const char* sep = " ";
    for (int c = 1; c < fall_cause_count; ++c) {
      const int n = d.causes[static_cast<size_t>(c)];
      if (n == 0) continue;
      std::snprintf(b, sizeof b, "%s%d %s", sep, n, fall_cause_name(static_cast<FallCause>(c)));
      s += b;
      sep = ", ";
    }
  }
  if (std::isfinite(d.torque_rms_median)) {
    std::snprintf(b, sizeof b, "; torque rms %.1f N m", d.torque_rms_median);
    s += b;
  }
  if (std::isfinite(d.speed_ratio_median)) {
    std::snprintf(b, sizeof b, "; speed %.2f x design", d.speed_ratio_median);
    s += b;
  }
  std::snprintf(b, sizeof b, "; period one %d, two %d, neither %d, unknown %d", d.periods[1], d.periods[2],
                d.periods[3], d.periods[0]);
  s += b;
  return s;
}

void write_study_walks_csv(const std::string& path, const std::vector<StudyController>& controllers,
                           const std::vector<StudyWalk>& walks) {
  io::CsvWriter csv(
      path, {"controller", "start_seed", "raw_swing_toe_z", "swing_lift_angle", "swing_toe_vz", "steps_walked", "fell",
             "fall_cause", "fall_time", "sim_seconds", "torque_rms", "torque_peak", "tracking_error_rms", "mean_speed",
             "first_stance_lift", "first_scuff", "pre_impact_change_median", "pre_impact_change_last5", "period"});
  (void)controllers;
  for (const StudyWalk& w : walks) {
    const WalkResult& r = w.result;
    const double nan = std::nan("");
    csv.row({static_cast<double>(w.controller), static_cast<double>(w.start_seed), w.start_state.raw_swing_toe_z,
             w.start_state.swing_lift_angle, w.start_state.swing_toe_vz, static_cast<double>(r.steps_walked),
             r.fell ? 1.0 : 0.0, static_cast<double>(r.fall_cause), r.fall_time, r.sim_seconds, r.torque_rms,
             r.torque_peak, r.tracking_error_rms, r.mean_speed,
             r.stance_lift_times.empty() ? nan : r.stance_lift_times.front(),
             r.scuff_times.empty() ? nan : r.scuff_times.front(), finite_or_nan(r.pre_impact_change_quantile(0.5)),
             finite_or_nan(r.final_pre_impact_change(5)), static_cast<double>(r.period().period)});
  }
  csv.close();
}

void write_study_svg(const std::string& path, const std::string& title, const std::vector<WalkDistribution>& d,
                     int max_steps) {
  const int n_starts = d.empty() ? 0 : static_cast<int>(d.front().steps.size());
  const double left = 170, right = 30, top = 50, row = 34, bottom = 60;
  const double width = std::max(640.0, left + right + 26.0 * n_starts);
  const double height = top + row * static_cast<double>(d.size()) + bottom;
  io::SvgCanvas c(width, height);
  c.text(width / 2, 22, title, 14, "middle");
  // x: start index; marker radius and colour: steps walked on a log scale from 1 to max_steps.
  const double x0 = left, dx = n_starts > 0 ? (width - left - right) / n_starts : 1;
  const double lmax = std::log10(std::max(2, max_steps));
  for (size_t k = 0; k < d.size(); ++k) {
    const double y = top + row * (static_cast<double>(k) + 0.5);
    c.text(left - 10, y + 4, d[k].name, 12, "end");
    for (int i = 0; i < static_cast<int>(d[k].steps.size()); ++i) {
      const int s = d[k].steps[static_cast<size_t>(i)];
      const double f = std::log10(std::max(1, s)) / lmax;  // 0 (1 step or none) .. 1 (the cap)
      const double xc = x0 + dx * (i + 0.5);
      c.rect(xc - dx * 0.4, y - row * 0.4, dx * 0.8, row * 0.8, "#f0f0f0");
      const double h = row * 0.8 * std::clamp(f, 0.0, 1.0);
      c.rect(xc - dx * 0.4, y + row * 0.4 - h, dx * 0.8, h, s >= max_steps ? "#2ca02c" : "#d62728");
    }
  }
  const double yb = top + row * static_cast<double>(d.size());
  for (int i = 0; i < n_starts; i += std::max(1, n_starts / 10))
    c.text(x0 + dx * (i + 0.5), yb + 14, std::to_string(i), 10, "middle");
  c.text(x0 + (width - left - right) / 2, yb + 30,
         "start index (bar height: steps walked, log scale 1 to " + std::to_string(max_steps) + ")", 12, "middle");
  c.text(x0 + (width - left - right) / 2, yb + 48, "green: reached the cap; red: fell", 12, "middle");
  c.write(path);
}

long long snapshot_env_step(const std::string& path) {
  const std::string name = std::filesystem::path(path).filename().string();
  const std::string pre = "policy_", post = ".ckpt";
  if (name.size() <= pre.size() + post.size() || name.compare(0, pre.size(), pre) != 0 ||
      name.compare(name.size() - post.size(), post.size(), post) != 0)
    return -1;
  const std::string digits = name.substr(pre.size(), name.size() - pre.size() - post.size());
  if (digits.empty() || digits.find_first_not_of("0123456789") != std::string::npos || digits.size() > 15) return -1;
  return std::stoll(digits);
}

std::vector<std::string> policy_names(const std::vector<std::string>& paths) {
  std::vector<std::string> names;
  for (const std::string& p : paths) {
    MINNORM_REQUIRE(std::count(paths.begin(), paths.end(), p) == 1, "policy_names: '", p, "' is given twice");
    const std::filesystem::path path(p);
    std::filesystem::path parent = path.parent_path();
    const bool run_file = path.filename() == "policy.ckpt" || snapshot_env_step(p) >= 0;
    if (run_file && parent.filename() == "snapshots") parent = parent.parent_path();
    std::string name = run_file ? parent.filename().string() : path.stem().string();
    names.push_back(name.empty() ? p : name);
  }
  std::vector<std::string> out = names;
  for (size_t i = 0; i < names.size(); ++i)
    if (std::count(names.begin(), names.end(), names[i]) > 1) out[i] = paths[i];
  return out;
}

void write_study_curve(const std::string& csv_path, const std::string& svg_path, const std::string& title,
                       const std::vector<StudyCurvePoint>& points, int max_steps) {
  io::CsvWriter csv(csv_path, {"run", "env_step", "reached_cap", "walks", "median_steps"});
  std::vector<std::string> runs;
  for (const StudyCurvePoint& p : points)
    if (std::find(runs.begin(), runs.end(), p.run) == runs.end()) runs.push_back(p.run);
  io::Panel reached{"starts walked to the cap (" + std::to_string(max_steps) + " steps)", "env steps", "starts", {}};
  io::Panel med{"median steps walked", "env steps", "steps", {}};
  for (size_t r = 0; r < runs.size(); ++r) {
    io::Series a{runs[r], {}, {}}, b{runs[r], {}, {}};
    a.markers = b.markers = true;
    for (const StudyCurvePoint& p : points) {
      if (p.run != runs[r]) continue;
      csv.row({static_cast<double>(r), static_cast<double>(p.env_step), static_cast<double>(p.reached),
               static_cast<double>(p.walks), p.median_steps});
      a.x.push_back(static_cast<double>(p.env_step)), a.y.push_back(p.reached);
      b.x.push_back(static_cast<double>(p.env_step)), b.y.push_back(p.median_steps);
    }
    reached.series.push_back(a), med.series.push_back(b);
  }
  csv.close();
  io::Figure fig;
  fig.title = title;
  fig.panels = {reached, med};
  io::write_svg(svg_path, fig);
}

}  // namespace minnorm::bullet
