// The designed gait's phase rate (minnorm_bullet/phase_rate_reference.hpp).
#include "minnorm_bullet/phase_rate_reference.hpp"

#include <algorithm>
#include <cmath>

#include "minnorm/core/require.hpp"
#include "minnorm/rabbit/controllers.hpp"
#include "minnorm_bullet/walk.hpp"

namespace minnorm::bullet {

double PhaseRateReference::operator()(double tau) const {
  const int n = static_cast<int>(tau_dot.size());
  const double w = (tau_hi - tau_lo) / n;
  const double s = (tau - tau_lo) / w - 0.5;  // in bin-centre units
  if (s <= 0) return tau_dot.front();
  if (s >= n - 1) return tau_dot.back();
  const int i = static_cast<int>(s);
  const double f = s - i;
  return (1 - f) * tau_dot[static_cast<size_t>(i)] + f * tau_dot[static_cast<size_t>(i) + 1];
}

PhaseRateReference phase_rate_reference(const rabbit::Model& model, const RabbitPlantConfig& plant_config,
                                        const rabbit::ControllerConfig& law_config, int steps, int bins) {
  MINNORM_REQUIRE(steps >= 4 && bins >= 2 && law_config.torque_limit > 0, "phase_rate_reference: steps ", steps,
                  ", bins ", bins, ", torque_limit ", law_config.torque_limit);
  const rabbit::Gait& gait = plant_config.gait;
  const auto law = std::make_shared<const rabbit::RabbitController>(model, gait, law_config);
  RabbitPlant plant(model, plant_config);
  plant.set_state(gait.q0, gait.dq0);
  WalkConfig wc;
  wc.max_steps = steps;
  wc.torque_limit = law_config.torque_limit;
  wc.record = false;
  const int first_kept = steps / 2;
  std::vector<std::pair<double, double>> samples;  // (tau, tau_dot) over the kept steps
  double x0 = 0, t0 = 0, x1 = 0, t1 = 0;
  bool started = false;
  const WalkResult r = walk(plant, as_torque_law(law), gait, law->clf(), wc, [&](const WalkSample& s) {
    if (s.step < first_kept) return;
    if (!started) x0 = s.x_world, t0 = s.t, started = true;
    x1 = s.x_world, t1 = s.t;
    samples.emplace_back(s.tau, rabbit::phase_tau_dot(gait, s.qdot));
  });
  MINNORM_REQUIRE(!r.fell && r.steps_walked == steps && !samples.empty(),
                  "phase_rate_reference: the nominal controller on its own model walked ", r.steps_walked, " of ",
                  steps, " steps (", r.fall_reason, "): no designed gait to take the phase rate from");
  PhaseRateReference ref;
  ref.tau_lo = 1e300, ref.tau_hi = -1e300;
  for (const auto& [tau, rate] : samples)
    ref.tau_lo = std::min(ref.tau_lo, tau), ref.tau_hi = std::max(ref.tau_hi, tau);
  std::vector<double> sum(static_cast<size_t>(bins), 0.0), count(static_cast<size_t>(bins), 0.0);
  const double w = (ref.tau_hi - ref.tau_lo) / bins;
  for (const auto& [tau, rate] : samples) {
    const auto b = static_cast<size_t>(std::clamp(static_cast<int>((tau - ref.tau_lo) / w), 0, bins - 1));
    sum[b] += rate, count[b] += 1;
  }
  ref.tau_dot.assign(static_cast<size_t>(bins), std::nan(""));
  for (size_t b = 0; b < sum.size(); ++b)
    if (count[b] > 0) ref.tau_dot[b] = sum[b] / count[b];
  // Empty bins (a fast part of the step, fewer than one sample per bin): the nearest filled bin's value.
  for (size_t b = 0; b < ref.tau_dot.size(); ++b) {
    if (!std::isnan(ref.tau_dot[b])) continue;
    for (size_t d = 1; d < ref.tau_dot.size(); ++d) {
      if (b >= d && count[b - d] > 0) {
        ref.tau_dot[b] = sum[b - d] / count[b - d];
        break;
      }
      if (b + d < count.size() && count[b + d] > 0) {
        ref.tau_dot[b] = sum[b + d] / count[b + d];
        break;
      }
    }
  }
  const double kept_time = r.step_times.back() - r.step_times[static_cast<size_t>(first_kept) - 1];
  ref.step_time = kept_time / (steps - first_kept);
  ref.speed = t1 > t0 ? (x1 - x0) / (t1 - t0) : 0;
  return ref;
}

}  // namespace minnorm::bullet
