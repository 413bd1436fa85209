// When a swing-toe contact is a step of RABBIT (the legs swap roles): late in the gait's phase and with the
// swing toe ahead of the stance toe. One rule for the model-based hybrid simulation (hybrid_sim.hpp) and the
// Bullet plant (minnorm_bullet/rabbit_plant.hpp), which differ only in what counts as a contact.
#pragma once

namespace minnorm::rabbit {

struct TouchdownRule {
  double min_tau = 0.9;  // a contact counts only past this phase tau
  // ... and only with the swing toe this far ahead of the stance toe (m; the gait's step is about 0.35 m).
  // Our choice, beyond the usual rule (the swing toe down through z = 0 past tau 0.9): without it a falling
  // robot scissors its legs and "steps" every few ms with its toes millimetres apart (Zeno-like chatter); with
  // it the fall is caught by the hip height instead.
  double min_step_length = 0.1;

  // tau: the phase at the contact; step_length: swing toe x minus stance toe x.
  bool accepts(double tau, double step_length) const { return tau > min_tau && step_length > min_step_length; }
};

}  // namespace minnorm::rabbit
