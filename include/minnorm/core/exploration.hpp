// Gaussian probing noise for exploration: u = u(x, theta) + w, w ~ N(0, s^2 I) (the paper's choice).
#pragma once

#include "minnorm/core/random.hpp"

namespace minnorm {

template <int NU>
Vector<NU> gaussian_exploration(const Vector<NU>& u, double s, Rng& rng) {
  return u + normal_vector<NU>(rng, static_cast<int>(u.size()), s);
}

}  // namespace minnorm
