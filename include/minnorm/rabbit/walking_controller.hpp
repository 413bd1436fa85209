// What a RABBIT walking controller is: a call u = act(q, qdot) from the 7 generalized coordinates and their
// velocities to the 4 joint torques. The walk loop (minnorm_bullet/walk.hpp), the benchmarks and the learned
// controllers meet through it; every shipped controller is checked against it next to its definition. TorqueLaw
// is such a controller type-erased into a function.
#pragma once

#include <concepts>
#include <functional>

#include "minnorm/rabbit/model.hpp"

namespace minnorm::rabbit {

template <class C>
concept WalkingController = requires(C& c, const Q& q, const Q& qdot) {
  { c.act(q, qdot) } -> std::convertible_to<U>;
};

// A controller as a copyable function u = law(q, qdot), what the simulations run (a WalkingController becomes one
// through bullet::as_torque_law; the study and noise wrappers compose them).
using TorqueLaw = std::function<U(const Q& q, const Q& qdot)>;

}  // namespace minnorm::rabbit
