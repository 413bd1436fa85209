// Files describing one walk and perturbed starts near the gait (minnorm_bullet/walk_report.hpp).
#include "minnorm_bullet/walk_report.hpp"

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include "minnorm/core/random.hpp"
#include "minnorm/io/csv.hpp"
#include "minnorm/io/svg.hpp"
#include "minnorm/rabbit/planar_dynamics.hpp"

namespace minnorm::bullet {

void perturbed_start(const rabbit::Model& m, const rabbit::Gait& g, std::uint64_t seed, double sq, double sv, Q& q,
                     Q& qdot) {
  Rng rng(seed);
  q = g.q0;
  qdot = g.dq0;
  for (int i = 2; i < 7; ++i) q(i) += sq * standard_normal(rng);
  for (int i = 2; i < 7; ++i) qdot(i) += sv * standard_normal(rng);
  q.head<2>() -= rabbit::toe_position(m, q, rabbit::Leg::right);
  qdot.head<2>() -= rabbit::toe_jacobian(m, q, rabbit::Leg::right) * qdot;
}

io::Json walk_summary(const WalkResult& r, double plant_total_mass) {
  io::Json j;
  j.set("steps_walked", r.steps_walked)
      .set("fell", r.fell)
      .set("fall_time", r.fall_time)
      .set("fall_reason", r.fall_reason)
      .set("mean_speed", r.mean_speed)
      .set("tracking_error_rms", r.tracking_error_rms)
      .set("torque_rms", r.torque_rms)
      .set("torque_peak", r.torque_peak)
      .set("plant_total_mass", plant_total_mass)
      .set("sim_seconds", r.sim_seconds)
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

void write_walk_log(const std::string& path, const WalkResult& r, int every) {
  std::vector<std::string> h = {"t", "x_world"};
  for (const char* n : {"x", "z", "thT", "q1R", "q2R", "q1L", "q2L"}) h.push_back(std::string("q_") + n);
  for (const char* n : {"x", "z", "thT", "q1R", "q2R", "q1L", "q2L"}) h.push_back(std::string("qdot_") + n);
  // (Literal names: "y" + std::to_string(i) here trips GCC 12's -Wrestrict false positive, bug 105329.)
  for (const char* n : {"y1", "y2", "y3", "y4", "u1", "u2", "u3", "u4", "V", "tau", "stance_fx", "stance_fz", "step"})
    h.push_back(n);
  io::CsvWriter csv(path, h);
  for (size_t k = 0; k < r.samples.size(); k += static_cast<size_t>(std::max(every, 1))) {
    const WalkSample& s = r.samples[k];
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

void write_walk_plots(const std::string& path, const WalkResult& r, const std::string& title, int every) {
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

void write_stick_strip(const std::string& path, const rabbit::Model& m, const WalkResult& r, double period) {
  if (r.samples.empty()) return;
  const double x_lo = r.samples.front().x_world - 0.6, x_hi = r.samples.back().x_world + 0.6;
  const double scale = 120, width = std::min(12000.0, (x_hi - x_lo) * scale + 40), height = 1.5 * scale + 40;
  io::SvgCanvas c(width, height);
  const auto X = [&](double x) { return 20 + (x - x_lo) * scale; };
  const auto Y = [&](double z) { return height - 20 - z * scale; };
  c.line(0, Y(0), width, Y(0), "#888", 1);
  double next = r.samples.front().t;
  for (const WalkSample& s : r.samples) {
    if (s.t + 1e-9 < next) continue;
    next += period;
    Q q = s.q;
    q(0) = s.x_world;  // draw in the world frame
    const rabbit::Vec2 hip(q(0), q(1)), top = rabbit::torso_top(m, q);
    c.line(X(hip(0)), Y(hip(1)), X(top(0)), Y(top(1)), "#333", 2);
    for (auto [leg, color] : {std::pair{rabbit::Leg::right, "#1f77b4"}, std::pair{rabbit::Leg::left, "#d62728"}}) {
      const rabbit::Vec2 knee = rabbit::knee_position(m, q, leg), toe = rabbit::toe_position(m, q, leg);
      c.line(X(hip(0)), Y(hip(1)), X(knee(0)), Y(knee(1)), color, 1.5);
      c.line(X(knee(0)), Y(knee(1)), X(toe(0)), Y(toe(1)), color, 1.5);
    }
  }
  c.text(10, 16, "stance leg blue, swing leg red; one figure every " + io::detail::fmt(period) + " s", 12);
  c.write(path);
}

}  // namespace minnorm::bullet
