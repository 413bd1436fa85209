// Contact sanity and a short closed-loop walk on the Bullet plant: standing in double support carries
// the weight with no slip; the nominal min-norm law (law (a) of rabbit/controllers.hpp) walks at mass scale 1 with a
// positive stance force, relabelling the legs at each touchdown, at the reference's speed and torque.
// The gait metrics (step times and lengths, the k-2 section change, torque smoothness per physical joint)
// agree with the recorded samples. Noise (noisy_controller): zero noise is the noise-free walk bit for bit;
// a seed gives the same noisy walk every time, another seed another; the noise reaches what the controller
// sees and the applied torque, at the standard deviations asked for, never the recorded true state.
// The observation filter (filtered_controller): 0 Hz is the unfiltered walk, 30 Hz keeps sensor noise out of the
// torque.
#include "minnorm_bullet/walk.hpp"

#include <algorithm>
#include <cstdio>
#include <functional>
#include <vector>

#include "check.hpp"
#include "minnorm/core/spectrum.hpp"
#include "minnorm/core/statistics.hpp"
#include "minnorm/rabbit/controllers.hpp"
#include "minnorm/rabbit/planar_dynamics.hpp"

using namespace minnorm;
using rabbit::Q;
using rabbit::U;

namespace {
// The walks' controller: the nominal min-norm law (a) on the model, under the 150 N m box.
rabbit::RabbitController boxed_nominal(const rabbit::Model& model, const rabbit::Gait& gait) {
  rabbit::ControllerConfig cc;
  cc.torque_limit = 150;
  return rabbit::RabbitController(model, gait, cc);
}

// Both toes on the ground (the published pre-impact pose, hip lowered onto the lower toe), joints held
// by a stiff PD: the structure is then rigid and must stand still, carrying m g on the two toes.
void standing() {
  const auto model = rabbit::default_model(1.0);
  const rabbit::Gait gait = rabbit::published_gait();
  Q q = gait.q_minus;
  q.head<2>() -= rabbit::toe_position(model, q, rabbit::Leg::right);
  const double z_swing = rabbit::toe_position(model, q, rabbit::Leg::left)(1);
  CHECK_MSG(std::abs(z_swing) < 2e-3, "the second toe is " << z_swing << " m off the ground");
  bullet::RabbitPlantConfig cfg;
  cfg.touchdown.min_tau = 10;  // never relabel: we stand
  bullet::RabbitPlant plant(model, cfg);
  plant.set_state(q, Q::Zero());
  const Q q_ref = plant.q();
  for (int k = 0; k < 2000; ++k) {
    const U u = -2000.0 * (plant.q().tail<4>() - q_ref.tail<4>()) - 50.0 * plant.qdot().tail<4>();
    plant.step(u);
  }
  const auto fs = plant.stance_force(), fw = plant.swing_force();
  const double weight = model.total_mass() * model.gravity;
  CHECK(fs.touching);
  CHECK_MSG(std::abs(fs.force(1) + fw.force(1) - weight) < 0.01 * weight,
            "vertical forces " << fs.force(1) << " + " << fw.force(1) << " N, weight " << weight << " N");
  CHECK_MSG(std::abs(fs.force(0) + fw.force(0)) < 0.01 * weight, "net horizontal force " << fs.force(0) + fw.force(0));
  // The landing from the 1 mm drop rocks the structure; it settles to a jitter of about 1e-4 rad.
  CHECK_MSG(plant.qdot().norm() < 1e-2, "still moving after 2 s: |qdot| = " << plant.qdot().norm());
  // The toe spheres (r = 1.5 cm) roll while it settles: a few mm of x, no sinking.
  const auto toe = rabbit::toe_position(model, plant.q(), rabbit::Leg::right);
  CHECK_MSG(std::abs(toe(0)) < 1e-2 && std::abs(toe(1)) < 1e-4, "stance toe moved to " << toe.transpose());
  std::printf("standing: toe forces %.1f + %.1f N for a weight of %.1f N; stance toe at (%.2g, %.2g) m\n", fs.force(1),
              fw.force(1), weight, toe(0), toe(1));
}

void short_walk() {
  const auto model = rabbit::default_model(1.0);
  const rabbit::Gait gait = rabbit::published_gait();
  const rabbit::RabbitController ctrl = boxed_nominal(model, gait);
  bullet::RabbitPlant plant(model);
  plant.set_state(gait.q0, gait.dq0);
  bullet::WalkConfig wc;
  wc.max_steps = 12;
  bool physical_right = plant.stance_is_physical_right();
  int flips = 0, checked = 0;
  const auto r = bullet::walk(
      plant, [&](const Q& q, const Q& v) { return ctrl.act(q, v); }, gait, ctrl.clf(), wc,
      [&](const bullet::WalkSample&) {
        if (plant.stance_is_physical_right() != physical_right) {
          physical_right = !physical_right;
          ++flips;
          // Just after a touchdown: the new stance toe is the origin and behind the hip by half a step.
          const double x = plant.q()(0);
          CHECK_MSG(x > -0.25 && x < -0.08, "hip x from the new stance toe " << x);
          ++checked;
        }
      });
  CHECK_MSG(!r.fell, "fell at " << r.fall_time << " s: " << r.fall_reason);
  CHECK(r.steps_walked == 12);
  CHECK(flips == 12 && checked == 12);
  CHECK_MSG(r.min_stance_fz > 50, "stance force down to " << r.min_stance_fz << " N between impacts");
  CHECK_MSG(r.max_friction_ratio < 0.6, "|Fx/Fz| up to " << r.max_friction_ratio);
  CHECK_MSG(r.mean_speed > 0.7 && r.mean_speed < 0.9, "speed " << r.mean_speed);
  // Reference (an independent numpy simulation made for this project, pinned toe, RK4): 21.5 N m rms over 50
  // steps; 20% either side.
  CHECK_MSG(std::abs(r.torque_rms - 21.5) < 0.2 * 21.5, "torque rms " << r.torque_rms);
  CHECK_MSG(r.tracking_error_rms < 0.1, "||y|| rms " << r.tracking_error_rms);
  CHECK(static_cast<int>(r.samples.size()) == static_cast<int>(std::lround(r.sim_seconds / bullet::RabbitPlant::dt)));
  // The Poincare section (swing toe descending through 2 cm) is crossed once per step; recomputed from the
  // recorded 1 ms samples its states give the same step-to-step changes, and they lie on the section.
  CHECK_MSG(r.pre_impact_change.size() == 11, r.pre_impact_change.size() << " section changes for 12 steps");
  std::vector<Eigen::Matrix<double, 14, 1>> sec;
  double worst_z = 0;
  for (size_t k = 0; k + 1 < r.samples.size(); ++k) {
    const bullet::WalkSample &a = r.samples[k], &b = r.samples[k + 1];
    if (a.step != b.step) continue;
    const double za = rabbit::toe_position(model, a.q, rabbit::Leg::left)(1);
    const double zb = rabbit::toe_position(model, b.q, rabbit::Leg::left)(1);
    if (!(b.tau > 0.5 && za > wc.section_toe_height && zb <= wc.section_toe_height)) continue;
    const double w = (za - wc.section_toe_height) / (za - zb);
    Eigen::Matrix<double, 14, 1> x;
    x.head<7>() = (1 - w) * a.q + w * b.q;
    x.tail<7>() = (1 - w) * a.qdot + w * b.qdot;
    worst_z = std::max(
        worst_z, std::abs(rabbit::toe_position(model, x.head<7>(), rabbit::Leg::left)(1) - wc.section_toe_height));
    sec.push_back(x);
  }
  CHECK_MSG(sec.size() == r.pre_impact_change.size() + 1, sec.size() << " crossings in the samples");
  for (size_t k = 1; k < sec.size() && k <= r.pre_impact_change.size(); ++k)
    CHECK_NEAR((sec[k] - sec[k - 1]).norm(), r.pre_impact_change[k - 1], 1e-12);
  CHECK_MSG(worst_z < 1e-5, "interpolated section states are " << worst_z << " m off the section height");
  CHECK(r.pre_impact_change2.size() == 10);
  for (size_t k = 2; k < sec.size() && k - 2 < r.pre_impact_change2.size(); ++k)
    CHECK_NEAR((sec[k] - sec[k - 2]).norm(), r.pre_impact_change2[k - 2], 1e-12);
  // 12 steps leave none after the first 20 for the period; with no transient skipped, the medians are the
  // vectors' (the first k-2 entry belongs to the third crossing, the k-1 entries from the second on).
  CHECK(r.period().period == Period::unknown);
  CHECK(r.period(0).change2 == median(r.pre_impact_change2));
  CHECK(r.period(0).change1 == median(r.pre_impact_change));
  CHECK(r.period(1).change1 == median(std::vector<double>(r.pre_impact_change.begin() + 1, r.pre_impact_change.end())));

  // Steps: one time and length each, the times adding up to the last touchdown, lengths near the gait's.
  CHECK(r.step_durations.size() == 12 && r.step_lengths.size() == 12);
  double total = 0;
  for (double d : r.step_durations) total += d;
  CHECK_NEAR(total, r.step_times.back(), 1e-9);
  for (double l : r.step_lengths) CHECK_MSG(l > 0.33 && l < 0.37, "step length " << l);
  CHECK(r.step_time_spread().min > 0.38 && r.step_time_spread().max < 0.5);
  // Torque smoothness from the samples, per physical joint: the walk starts with the physical right leg in
  // stance and the labels swap at every touchdown.
  std::vector<std::vector<double>> phys(4);
  for (const bullet::WalkSample& s : r.samples) {
    const int right = s.step % 2 == 0 ? 0 : 2;
    for (int i = 0; i < 4; ++i) phys[static_cast<size_t>(i)].push_back(s.u((right + i) % 4));
  }
  double du = 0;
  for (const auto& v : phys)
    for (size_t k = 1; k < v.size(); ++k) du += std::abs(v[k] - v[k - 1]);
  CHECK_NEAR(r.torque_change_mean, du / (4.0 * static_cast<double>(r.samples.size() - 1)), 1e-9);
  CHECK_NEAR(r.torque_power_above, power_share_above(phys, bullet::RabbitPlant::dt, 50), 1e-12);
  CHECK_MSG(r.torque_change_mean > 0.05 && r.torque_change_mean < 5, "torque change " << r.torque_change_mean);
  CHECK_MSG(r.torque_power_above > 0 && r.torque_power_above < 0.05, "power above 50 Hz " << r.torque_power_above);
  std::printf("12 steps: %.3f m/s, torque rms %.2f N m, ||y|| rms %.4f, min stance Fz %.0f N, |Fx/Fz| <= %.2f\n",
              r.mean_speed, r.torque_rms, r.tracking_error_rms, r.min_stance_fz, r.max_friction_ratio);
}

// Noise: 4-step walks of the nominal law.
void noise() {
  const auto model = rabbit::default_model(1.0);
  const rabbit::Gait gait = rabbit::published_gait();
  const rabbit::RabbitController ctrl = boxed_nominal(model, gait);
  Q q_seen = Q::Zero(), v_seen = Q::Zero();
  U u_ctrl = U::Zero();
  const auto run = [&](const bullet::NoiseLevel& n, std::uint64_t seed,
                       const std::function<void(const bullet::WalkSample&)>& f = {}) {
    bullet::RabbitPlant plant(model);
    plant.set_state(gait.q0, gait.dq0);
    bullet::WalkConfig wc;
    wc.max_steps = 4;
    const rabbit::TorqueLaw c = bullet::noisy_controller(
        [&](const Q& q, const Q& v) {
          q_seen = q, v_seen = v;
          return u_ctrl = ctrl.act(q, v);
        },
        n, seed);
    return bullet::walk(plant, c, gait, ctrl.clf(), wc, f);
  };
  const auto same = [](const bullet::WalkResult& a, const bullet::WalkResult& b) {
    if (a.samples.size() != b.samples.size()) return false;
    for (size_t k = 0; k < a.samples.size(); ++k)
      if (a.samples[k].q != b.samples[k].q || a.samples[k].qdot != b.samples[k].qdot ||
          a.samples[k].u != b.samples[k].u)
        return false;
    return a.torque_rms == b.torque_rms && a.pre_impact_change == b.pre_impact_change;
  };
  const bullet::WalkResult clean = run({}, 0);
  CHECK(same(run({}, 123), clean));  // a seed alone draws nothing
  const bullet::NoiseLevel n{0.002, 0.02, 1.0};
  const bullet::WalkResult a = run(n, 5), b = run(n, 5);
  CHECK(a.steps_walked == 4 && !a.fell);
  CHECK(same(a, b));
  CHECK(!same(a, clean));
  CHECK(!same(run(n, 6), a));
  // What the noise reaches: the controller sees the recorded (true) state plus noise on every coordinate; the
  // applied torque is the controller's plus the actuator noise (the box never binds here).
  double sq = 0, sv = 0, su = 0;
  long m = 0;
  run(n, 5, [&](const bullet::WalkSample& s) {
    sq += (q_seen - s.q).squaredNorm(), sv += (v_seen - s.qdot).squaredNorm(), su += (s.u - u_ctrl).squaredNorm();
    ++m;
  });
  const double md = static_cast<double>(m);
  std::printf("noise over %ld periods: q %.4f, qdot %.4f, u %.3f N m (std 0.002, 0.02, 1)\n", m,
              std::sqrt(sq / (7 * md)), std::sqrt(sv / (7 * md)), std::sqrt(su / (4 * md)));
  CHECK_NEAR(std::sqrt(sq / (7 * md)), 0.002, 1e-4);
  CHECK_NEAR(std::sqrt(sv / (7 * md)), 0.02, 1e-3);
  CHECK_NEAR(std::sqrt(su / (4 * md)), 1.0, 0.05);
}

// The low-pass filter on what the controller sees (filtered_controller inside noisy_controller): 0 Hz is the
// unfiltered walk bit for bit; at 30 Hz under sensor noise the nominal law still walks, what it sees moves far less
// from one period to the next, and less of its torque's power is above 50 Hz.
void filtered_observation() {
  const auto model = rabbit::default_model(1.0);
  const rabbit::Gait gait = rabbit::published_gait();
  const rabbit::RabbitController ctrl = boxed_nominal(model, gait);
  const bullet::NoiseLevel n{0, 0.05, 0};
  Q v_seen = Q::Zero();
  const rabbit::TorqueLaw seeing = [&](const Q& q, const Q& v) {
    v_seen = v;
    return ctrl.act(q, v);
  };
  // Walks 4 steps with `c`; e: how far what the controller sees of qdot moved since the last period. (Its
  // distance to the true qdot is no smaller filtered: at 30 Hz the lag, about 5 ms, costs as much as it saves.)
  const auto run = [&](const rabbit::TorqueLaw& c, std::vector<double>* e) {
    Q last = Q::Zero();
    bullet::RabbitPlant plant(model);
    plant.set_state(gait.q0, gait.dq0);
    bullet::WalkConfig wc;
    wc.max_steps = 4;
    return bullet::walk(plant, c, gait, ctrl.clf(), wc, [&](const bullet::WalkSample& s) {
      if (e && s.t > 0) e->push_back((v_seen - last).norm());
      last = v_seen;
    });
  };
  std::vector<double> e0, e30;
  const bullet::WalkResult r0 = run(bullet::noisy_controller(seeing, n, 5), &e0);
  const bullet::WalkResult off = run(bullet::noisy_controller(bullet::filtered_controller(seeing, 0), n, 5), nullptr);
  CHECK(r0.samples.size() == off.samples.size());
  bool same = r0.samples.size() == off.samples.size();
  for (size_t k = 0; same && k < r0.samples.size(); ++k)
    same = r0.samples[k].q == off.samples[k].q && r0.samples[k].u == off.samples[k].u;
  CHECK(same);

  const bullet::WalkResult r30 = run(bullet::noisy_controller(bullet::filtered_controller(seeing, 30), n, 5), &e30);
  std::printf(
      "qdot noise 0.05 rad/s, 4 steps: median change of the qdot seen per period: raw %.4f, 30 Hz %.4f; "
      "torque power above 50 Hz raw %.4f, 30 Hz %.4f\n",
      median(e0), median(e30), r0.torque_power_above, r30.torque_power_above);
  CHECK(r0.steps_walked == 4 && r30.steps_walked == 4 && !r30.fell);
  CHECK_MSG(median(e30) < 0.3 * median(e0), "filtered " << median(e30) << " against raw " << median(e0));
  CHECK_MSG(r30.torque_power_above < 0.5 * r0.torque_power_above,
            "above 50 Hz: filtered " << r30.torque_power_above << ", raw " << r0.torque_power_above);
}

// A plant that is never stepped by a controller falls and is reported as fallen.
void falls_without_control() {
  const auto model = rabbit::default_model(1.0);
  const rabbit::Gait gait = rabbit::published_gait();
  bullet::RabbitPlant plant(model);
  plant.set_state(gait.q0, gait.dq0);
  bullet::WalkConfig wc;
  wc.max_steps = 5;
  const auto r = bullet::walk(
      plant, [](const Q&, const Q&) { return U::Zero(); }, gait, ResClf<4>{}, wc);
  CHECK(r.fell);
  CHECK(r.steps_walked < 2);
  CHECK(!r.fall_reason.empty());
}
}  // namespace

int main() {
  standing();
  short_walk();
  noise();
  filtered_observation();
  falls_without_control();
  return minnorm_test::report();
}
