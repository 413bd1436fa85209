// The designed gait's phase rate, a reward term of the RABBIT environment: tau_dot as a function of tau along
// the gait the nominal controller walks on the designer's own model (x1 masses, simulated on the Bullet plant).
// The CLF term sees only the outputs y; the zero dynamics, and so the walking speed, are left free by it.
#pragma once

#include <vector>

#include "minnorm/rabbit/controllers.hpp"
#include "minnorm/rabbit/gait.hpp"
#include "minnorm/rabbit/model.hpp"
#include "minnorm_bullet/rabbit_plant.hpp"

namespace minnorm::bullet {

// tau_dot against tau, averaged in equal bins of tau over the steps the reference walk kept.
struct PhaseRateReference {
  double tau_lo = 0, tau_hi = 1;
  std::vector<double> tau_dot;  // one mean per bin; bins without samples take their neighbours' values
  double speed = 0;             // mean hip speed over the kept steps, m/s
  double step_time = 0;         // mean step time over the kept steps, s
  // Linear between bin centres, held beyond the first and last (a step starts and ends a little off the bins).
  double operator()(double tau) const;
};

// The controller `law` (the environment's nominal settings: law (a) and its torque box) on `model` (the controller's
// model, so nothing of the real plant) walks `steps` steps on the Bullet plant built from that model from the gait's
// published post-impact state; steps [steps / 2, steps) are kept (the first ones are the transient from the
// published state to the closed loop's own orbit). Refuses a reference walk that falls.
PhaseRateReference phase_rate_reference(const rabbit::Model& model, const RabbitPlantConfig& plant,
                                        const rabbit::ControllerConfig& law, int steps = 20, int bins = 50);

}  // namespace minnorm::bullet
