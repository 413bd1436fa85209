// How a learned controller compares with the true min-norm controller u* (the paper's metrics):
// R = mean ||u_hat - u*|| / ||u*|| over states where u* != 0, R_total = sum ||u_hat - u*|| / sum ||u*||,
// the share of states violating the true CLF condition, and closed-loop stabilization from fine updates.
#pragma once

#include <algorithm>
#include <functional>
#include <vector>

#include "minnorm/core/parallel.hpp"
#include "minnorm/core/rk4.hpp"
#include "minnorm/core/types.hpp"

namespace minnorm {

struct ControllerErrors {
  double R = 0, R_total = 0;
  int active_states = 0;  // states where u* != 0
};

template <class State, class Hat, class Star>
ControllerErrors controller_errors(const Hat& u_hat, const Star& u_star, const std::vector<State>& states) {
  ControllerErrors e;
  double sum_err = 0, sum_star = 0, sum_ratio = 0;
  for (const auto& x : states) {
    const auto us = u_star(x);
    const double err = (u_hat(x) - us).norm(), ns = us.norm();
    sum_err += err, sum_star += ns;
    if (ns > 0) sum_ratio += err / ns, ++e.active_states;
  }
  e.R = e.active_states ? sum_ratio / e.active_states : 0.0;
  e.R_total = sum_star > 0 ? sum_err / sum_star : 0.0;
  return e;
}

// Share of states where delta(x, u(x)) = grad V (f_p + g_p u) + sigma > 0 (true plant, continuous time).
template <class State, class Ctrl, class Delta>
double violation_fraction(const Ctrl& u, const Delta& delta, const std::vector<State>& states, double tol = 1e-9) {
  int bad = 0;
  for (const auto& x : states) bad += delta(x, u(x)) > tol;
  return states.empty() ? 0.0 : static_cast<double>(bad) / static_cast<double>(states.size());
}

// Closed loop with the input held for control_dt (one RK4 step each); records every record_every steps.
template <class System, class Ctrl>
std::vector<std::pair<double, typename System::State>> simulate_closed_loop(const System& sys, const Ctrl& ctrl,
                                                                             typename System::State x, double T,
                                                                             double control_dt, int record_every) {
  std::vector<std::pair<double, typename System::State>> traj;
  const int steps = static_cast<int>(std::round(T / control_dt));
  for (int k = 0; k <= steps; ++k) {
    if (k % record_every == 0 || k == steps) traj.emplace_back(k * control_dt, x);
    if (k == steps || !x.allFinite()) break;
    const typename System::Input u = ctrl(x);
    x = rk4_step([&](const typename System::State& s) -> typename System::State { return sys.dynamics(s, u); }, x,
                 control_dt);
  }
  return traj;
}

// Share of initial states from which V(x(T)) < ratio * V(x0) under the controller.
template <class System, class Ctrl, class C>
double stabilized_fraction(const System& sys, const Ctrl& ctrl, const C& clf,
                           const std::vector<typename System::State>& starts, double T, double control_dt,
                           double ratio = 0.1, int threads = 1) {
  // One simulation per block; threads > 1 needs a ctrl that is safe to call concurrently.
  std::vector<char> ok(starts.size(), 0);
  parallel_for_blocks(static_cast<int>(starts.size()), threads, [&](int i) {
    const auto& x0 = starts[i];
    const auto traj = simulate_closed_loop(sys, ctrl, x0, T, control_dt, 1 << 30);
    const auto& xT = traj.back().second;
    ok[i] = xT.allFinite() && clf.value(xT) < ratio * clf.value(x0);
  });
  const long count = std::count(ok.begin(), ok.end(), 1);
  return starts.empty() ? 0.0 : static_cast<double>(count) / static_cast<double>(starts.size());
}

}  // namespace minnorm
