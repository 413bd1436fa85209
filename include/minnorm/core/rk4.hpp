// Classic fourth-order Runge-Kutta with a zero-order hold on the input:
// x_{k+1} = RK4(xdot = F(x), dt) where F already has u fixed. Error is O(dt^4) per unit time.
#pragma once

#include "minnorm/core/require.hpp"

namespace minnorm {

// F: x -> xdot. Returns the state after one step of length dt.
template <class State, class F>
State rk4_step(const F& xdot, const State& x, double dt) {
  const State k1 = xdot(x);
  const State k2 = xdot(State(x + 0.5 * dt * k1));
  const State k3 = xdot(State(x + 0.5 * dt * k2));
  const State k4 = xdot(State(x + dt * k3));
  return x + (dt / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
}

// Integrates over duration T with n_sub equal RK4 substeps (input held constant by the caller).
template <class State, class F>
State rk4_integrate(const F& xdot, State x, double T, int n_sub) {
  MINNORM_REQUIRE(n_sub >= 1, "rk4_integrate: n_sub is ", n_sub, ", expected >= 1");
  const double h = T / n_sub;
  for (int i = 0; i < n_sub; ++i) x = rk4_step(xdot, x, h);
  return x;
}

}  // namespace minnorm
