// Files describing one walk (minnorm_experiments/walk_report.hpp).
#include "minnorm_experiments/walk_report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <utility>
#include <vector>

#include "minnorm/core/random.hpp"
#include "minnorm/core/require.hpp"
#include "minnorm/io/csv.hpp"
#include "minnorm/io/format.hpp"
#include "minnorm/io/svg.hpp"
#include "minnorm/rabbit/planar_dynamics.hpp"

namespace minnorm::experiments {

io::Json walk_outcome(const bullet::WalkResult& r, const rabbit::GaitDesign& design) {
  io::Json j;
  j.set("steps_walked", r.steps_walked)
      .set("fell", r.fell)
      .set("fall_time", r.fall_time)
      .set("fall_reason", r.fall_reason)
      .set("fall_cause", fall_cause_name(r.fall_cause))
      .set("mean_speed", r.mean_speed)
      .set("tracking_error_rms", r.tracking_error_rms)
      .set("torque_rms", r.torque_rms)
      .set("torque_peak", r.torque_peak)
      .set("sim_seconds", r.sim_seconds);
  gait_metrics_json(j, r, design);
  return j;
}

void gait_metrics_json(io::Json& j, const bullet::WalkResult& r, const rabbit::GaitDesign& design) {
  j.set("design_speed", design.speed)
      .set("design_step_length", design.step_length)
      .set("design_step_time", design.step_time)
      .set("speed_ratio", r.mean_speed / design.speed);
  for (const auto& [name, s] :
       {std::pair{"step_time", r.step_time_spread()}, std::pair{"step_length", r.step_length_spread()}}) {
    const std::string n = name;
    j.set(n + "_mean", s.mean).set(n + "_min", s.min).set(n + "_q1", s.q1).set(n + "_median", s.median);
    j.set(n + "_q3", s.q3).set(n + "_max", s.max);
  }
  j.set("pre_impact_change_median", r.pre_impact_change_quantile(0.5))
      .set("pre_impact_change2_median", r.pre_impact_change_quantile(0.5, 20, 2))
      .set("period", period_name(r.period().period))
      .set("torque_change_mean", r.torque_change_mean)
      .set("torque_power_above_" + io::short_number(r.torque_cut_hz) + "hz", r.torque_power_above);
}

std::string gait_metrics_line(const bullet::WalkResult& r, const rabbit::GaitDesign& design) {
  const Spread st = r.step_time_spread(), sl = r.step_length_spread();
  const PeriodCheck p = r.period();
  char b[600];
  std::snprintf(b, sizeof b,
                "gait: speed %.3f m/s = %.3f x the design's %.3f m/s; step time %.3f s (%.3f to %.3f), length %.3f m "
                "(%.3f to %.3f)\nperiod %s (Poincare change after step 20, median: to step k-1 %.2g, to k-2 %.2g); "
                "torque change %.3g N m per 1 ms, %.3g%% of its power above %g Hz",
                r.mean_speed, r.mean_speed / design.speed, design.speed, st.mean, st.min, st.max, sl.mean, sl.min,
                sl.max, period_name(p.period), p.change1, p.change2, r.torque_change_mean, 100 * r.torque_power_above,
                r.torque_cut_hz);
  return b;
}

io::Json walk_summary(const bullet::WalkResult& r, double plant_total_mass, const rabbit::GaitDesign& design) {
  io::Json j = walk_outcome(r, design);
  j.set("plant_total_mass", plant_total_mass)
      .set("wall_seconds", r.wall_seconds)
      .set("distance", r.distance)
      .set("min_stance_fz", std::isfinite(r.min_stance_fz) ? r.min_stance_fz : std::nan(""))
      .set("max_friction_ratio", r.max_friction_ratio)
      .set("final_post_impact_change", r.final_post_impact_change())
      .set("final_pre_impact_change", r.final_pre_impact_change())
      .set("pre_impact_change_median", r.pre_impact_change_quantile(0.5))
      .set("pre_impact_change_p90", r.pre_impact_change_quantile(0.9))
      .set("pre_impact_change_max", r.pre_impact_change_quantile(1.0));
  return j;
}

void write_walk_log(const std::string& path, const bullet::WalkResult& r, int every) {
  std::vector<std::string> h = {"t", "x_world"};
  for (const char* n : {"x", "z", "thT", "q1R", "q2R", "q1L", "q2L"}) h.push_back(std::string("q_") + n);
  for (const char* n : {"x", "z", "thT", "q1R", "q2R", "q1L", "q2L"}) h.push_back(std::string("qdot_") + n);
  // (Literal names: "y" + std::to_string(i) here trips GCC 12's -Wrestrict false positive, bug 105329.)
  for (const char* n : {"y1", "y2", "y3", "y4", "u1", "u2", "u3", "u4", "V", "tau", "stance_fx", "stance_fz", "step"})
    h.push_back(n);
  io::CsvWriter csv(path, h);
  for (size_t k = 0; k < r.samples.size(); k += static_cast<size_t>(std::max(every, 1))) {
    const bullet::WalkSample& s = r.samples[k];
    std::vector<double> row = {s.t, s.x_world};
    for (int i = 0; i < 7; ++i) row.push_back(s.q(i));
    for (int i = 0; i < 7; ++i) row.push_back(s.qdot(i));
    for (int i = 0; i < 4; ++i) row.push_back(s.y(i));
    for (int i = 0; i < 4; ++i) row.push_back(s.u(i));
    for (double v : {s.V, s.tau, s.stance_fx, s.stance_fz, static_cast<double>(s.step)}) row.push_back(v);
    csv.row(row);
  }
  csv.close();
}

void write_walk_plots(const std::string& path, const bullet::WalkResult& r, const std::string& title, int every) {
  io::Series y{"||y||", {}, {}}, u{"||u||", {}, {}};
  for (size_t k = 0; k < r.samples.size(); k += static_cast<size_t>(std::max(every, 1))) {
    y.x.push_back(r.samples[k].t), y.y.push_back(r.samples[k].y.norm());
    u.x.push_back(r.samples[k].t), u.y.push_back(r.samples[k].u.norm());
  }
  io::Figure fig;
  fig.title = title;
  fig.panels.push_back({"tracking error", "t (s)", "||y|| (rad)", {y}});
  fig.panels.push_back({"control effort", "t (s)", "||u|| (N m)", {u}});
  io::write_svg(path, fig);
}

void write_stick_strip(const std::string& path, const rabbit::Model& m, const bullet::WalkResult& r, double period) {
  if (r.samples.empty()) return;
  const double x_lo = r.samples.front().x_world - 0.6, x_hi = r.samples.back().x_world + 0.6;
  const double scale = 120, width = std::min(12000.0, (x_hi - x_lo) * scale + 40), height = 1.5 * scale + 40;
  io::SvgCanvas c(width, height);
  const auto X = [&](double x) { return 20 + (x - x_lo) * scale; };
  const auto Y = [&](double z) { return height - 20 - z * scale; };
  c.line(0, Y(0), width, Y(0), "#888", 1);
  double next = r.samples.front().t;
  for (const bullet::WalkSample& s : r.samples) {
    if (s.t + 1e-9 < next) continue;
    next += period;
    rabbit::Q q = s.q;
    q(0) = s.x_world;  // draw in the world frame
    const rabbit::Vec2 hip(q(0), q(1)), top = rabbit::torso_top(m, q);
    c.line(X(hip(0)), Y(hip(1)), X(top(0)), Y(top(1)), "#333", 2);
    for (auto [leg, color] : {std::pair{rabbit::Leg::right, "#1f77b4"}, std::pair{rabbit::Leg::left, "#d62728"}}) {
      const rabbit::Vec2 knee = rabbit::knee_position(m, q, leg), toe = rabbit::toe_position(m, q, leg);
      c.line(X(hip(0)), Y(hip(1)), X(knee(0)), Y(knee(1)), color, 1.5);
      c.line(X(knee(0)), Y(knee(1)), X(toe(0)), Y(toe(1)), color, 1.5);
    }
  }
  c.text(10, 16, "stance leg blue, swing leg red; one figure every " + io::short_number(period) + " s", 12);
  c.write(path);
}

void write_walk_animation(const std::string& path, const rabbit::Model& m, const bullet::WalkResult& r,
                          const WalkAnimation& a) {
  MINNORM_REQUIRE(a.fps > 0 && a.seconds > 0 && a.t0 >= 0, "write_walk_animation: fps ", a.fps, ", seconds ", a.seconds,
                  ", t0 ", a.t0);
  MINNORM_REQUIRE(!r.samples.empty(), "write_walk_animation: the walk has no samples (record it)");
  // The frames: the first sample at or after each frame time.
  std::vector<const bullet::WalkSample*> frames;
  size_t k = 0;
  for (int f = 0;; ++f) {
    const double t = a.t0 + f / a.fps;
    if (t > a.t0 + a.seconds + 1e-9) break;
    while (k < r.samples.size() && r.samples[k].t + 1e-9 < t) ++k;
    if (k >= r.samples.size()) break;
    frames.push_back(&r.samples[k]);
  }
  MINNORM_REQUIRE(!frames.empty(), "write_walk_animation: no samples after t0 = ", a.t0);
  MINNORM_REQUIRE(a.still_frame < static_cast<int>(frames.size()), "write_walk_animation: still_frame ", a.still_frame,
                  " of ", frames.size(), " frames");
  const double scale = 200, width = 480, height = 400, ground_y = 350;
  char b[256];
  const auto fmt2 = [&](double v) {
    std::snprintf(b, sizeof b, "%.1f", v);
    return std::string(b);
  };
  std::string svg;
  std::snprintf(b, sizeof b,
                "<svg xmlns='http://www.w3.org/2000/svg' width='%.0f' height='%.0f' viewBox='0 0 %.0f %.0f'>\n"
                "<rect width='100%%' height='100%%' fill='white'/>\n",
                width, height, width, height);
  svg += b;
  const std::string title = a.title.empty() ? "RABBIT on the Bullet plant" : a.title;
  std::string esc;
  for (char c : title)
    esc += c == '<'   ? std::string("&lt;")
           : c == '>' ? std::string("&gt;")
           : c == '&' ? std::string("&amp;")
                      : std::string(1, c);
  svg += "<text x='10' y='20' font-size='14' font-family='sans-serif'>" + esc + "</text>\n";
  svg += "<line x1='0' y1='" + fmt2(ground_y) + "' x2='" + fmt2(width) + "' y2='" + fmt2(ground_y) +
         "' stroke='#888' stroke-width='1.5'/>\n";
  const double dur = static_cast<double>(frames.size()) / a.fps;
  for (size_t f = 0; f < frames.size(); ++f) {
    if (a.still_frame >= 0 && static_cast<int>(f) != a.still_frame) continue;
    const bullet::WalkSample& s = *frames[f];
    rabbit::Q q = s.q;
    q(0) = s.x_world;
    const double cx = s.x_world;  // the view follows the hip
    const auto X = [&](double x) { return fmt2(width / 2 + (x - cx) * scale); };
    const auto Y = [&](double z) { return fmt2(ground_y - z * scale); };
    if (a.still_frame >= 0)
      svg += "<g>\n";
    else {
      // Shown from f/N to (f+1)/N of the loop, hidden otherwise. Frame 0 is visible without animation, so a
      // renderer without SMIL shows the first frame.
      const double k0 = static_cast<double>(f) / static_cast<double>(frames.size());
      const double k1 = static_cast<double>(f + 1) / static_cast<double>(frames.size());
      const std::string values = f == 0 ? "1;0" : "0;1;0";
      const std::string times =
          f == 0 ? "0;" + io::short_number(k1) : "0;" + io::short_number(k0) + ";" + io::short_number(k1);
      svg += std::string("<g opacity='") + (f == 0 ? "1" : "0") +
             "'><animate attributeName='opacity' calcMode='discrete' repeatCount='indefinite' dur='" +
             io::short_number(dur) + "s' values='" + values + "' keyTimes='" + times + "'/>\n";
    }
    // Ground ticks every 0.25 m in the world.
    for (double x = std::floor((cx - width / 2 / scale) / 0.25) * 0.25; x < cx + width / 2 / scale; x += 0.25)
      svg += "<line x1='" + X(x) + "' y1='" + fmt2(ground_y) + "' x2='" + X(x - 0.04) + "' y2='" + fmt2(ground_y + 10) +
             "' stroke='#aaa' stroke-width='1'/>\n";
    const rabbit::Vec2 hip(q(0), q(1)), top = rabbit::torso_top(m, q);
    // Physical legs keep their colours: the walk starts with the physical right leg in stance, and the
    // labels swap at every touchdown.
    const bool right_is_stance = s.step % 2 == 0;
    for (auto [leg, physical_right] :
         {std::pair{rabbit::Leg::right, right_is_stance}, std::pair{rabbit::Leg::left, !right_is_stance}}) {
      const rabbit::Vec2 knee = rabbit::knee_position(m, q, leg), toe = rabbit::toe_position(m, q, leg);
      svg += "<polyline fill='none' stroke='" + std::string(physical_right ? "#1f77b4" : "#d62728") +
             "' stroke-width='5' stroke-linecap='round' stroke-linejoin='round' points='" + X(hip(0)) + "," +
             Y(hip(1)) + " " + X(knee(0)) + "," + Y(knee(1)) + " " + X(toe(0)) + "," + Y(toe(1)) + "'/>\n";
    }
    svg += "<line x1='" + X(hip(0)) + "' y1='" + Y(hip(1)) + "' x2='" + X(top(0)) + "' y2='" + Y(top(1)) +
           "' stroke='#333' stroke-width='7' stroke-linecap='round'/>\n";
    std::snprintf(b, sizeof b, "t = %.2f s, step %d, hip x = %.2f m", s.t, s.step, s.x_world);
    svg += "<text x='10' y='40' font-size='12' font-family='sans-serif'>" + std::string(b) + "</text>\n</g>\n";
  }
  svg += "<text x='10' y='" + fmt2(height - 12) +
         "' font-size='12' font-family='sans-serif'>legs: blue and red (each keeps its colour); ticks every 0.25 "
         "m</text>\n";
  svg += "</svg>\n";
  std::ofstream out(path);
  MINNORM_REQUIRE(static_cast<bool>(out), "write_walk_animation: cannot write '", path, "'");
  out << svg;
}

}  // namespace minnorm::experiments
