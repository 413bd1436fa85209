// What a RABBIT walking controller is: a call u = act(q, qdot) from the 7 generalized coordinates and their
// velocities to the 4 joint torques. The walk loop (minnorm_bullet/walk.hpp), the benchmarks and the learned
// controllers meet through it; every shipped controller is checked against it next to its definition.
#pragma once

#include <concepts>

#include "minnorm/rabbit/model.hpp"

namespace minnorm::rabbit {

template <class C>
concept WalkingController = requires(C& c, const Q& q, const Q& qdot) {
  { c.act(q, qdot) } -> std::convertible_to<U>;
};

}  // namespace minnorm::rabbit
