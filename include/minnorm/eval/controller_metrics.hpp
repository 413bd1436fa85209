// How a learned controller compares with the true min-norm controller u* (the paper's metrics):
// R = mean ||u_hat - u*|| / ||u*|| over states where u* != 0, R_total = sum ||u_hat - u*|| / sum ||u*||,
// the share of states violating the true CLF condition, and closed-loop stabilization from fine updates.
#pragma once

#include <algorithm>
#include <cmath>
#include <concepts>
#include <functional>
#include <vector>

#include "minnorm/core/concepts.hpp"
#include "minnorm/core/parallel.hpp"
#include "minnorm/core/rk4.hpp"
#include "minnorm/core/types.hpp"

namespace minnorm {

struct ControllerErrors {
  double R = 0, R_total = 0;
  int active_states = 0;  // states where u* != 0
};

template <class State, class Hat, class Star>
requires std::invocable<const Hat&, const State&> && std::invocable<const Star&, const State&> ControllerErrors
controller_errors(const Hat& u_hat, const Star& u_star, const std::vector<State>& states) {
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
requires std::invocable<const Ctrl&, const State&> &&
    std::invocable<const Delta&, const State&, std::invoke_result_t<const Ctrl&, const State&>>
double violation_fraction(const Ctrl& u, const Delta& delta, const std::vector<State>& states, double tol = 1e-9) {
  int bad = 0;
  for (const auto& x : states) bad += delta(x, u(x)) > tol;
  return states.empty() ? 0.0 : static_cast<double>(bad) / static_cast<double>(states.size());
}

// A closed loop has diverged once the state is not finite or absurdly large: past |x_i| = 1e12 the terms of V and of
// the dynamics overflow soon, and a controller would be asked for its input at an infinite a or b.
template <class State>
bool diverged(const State& x) {
  return !(x.cwiseAbs().maxCoeff() <= 1e12);  // false for NaN too
}

// Closed loop with the input held for control_dt (one RK4 step each); records every record_every steps.
template <ControlAffineSystem System, class Ctrl>
requires Controller<Ctrl, typename System::State, typename System::Input>
    std::vector<std::pair<double, typename System::State>> simulate_closed_loop(const System& sys, const Ctrl& ctrl,
                                                                                typename System::State x, double T,
                                                                                double control_dt, int record_every) {
  std::vector<std::pair<double, typename System::State>> traj;
  const int steps = static_cast<int>(std::round(T / control_dt));
  for (int k = 0; k <= steps; ++k) {
    if (k % record_every == 0 || k == steps) traj.emplace_back(k * control_dt, x);
    if (k == steps || diverged(x)) break;
    const typename System::Input u = ctrl(x);
    x = rk4_step([&](const typename System::State& s) -> typename System::State { return sys.dynamics(s, u); }, x,
                 control_dt);
  }
  return traj;
}

// V(x(t_k)) / V(x0) at each of the times t_k (ascending) from each start, one simulation per start (NaN once the
// loop has diverged). threads > 1 needs a ctrl that is safe to call concurrently.
template <ControlAffineSystem System, class Ctrl, class C>
requires Controller<Ctrl, typename System::State, typename System::Input> && Clf<C, System::nx>
    std::vector<std::vector<double>> closed_loop_ratios(const System& sys, const Ctrl& ctrl, const C& clf,
                                                        const std::vector<typename System::State>& starts,
                                                        const std::vector<double>& times, double control_dt,
                                                        int threads = 1) {
  MINNORM_REQUIRE(!times.empty() && std::is_sorted(times.begin(), times.end()) && times.front() >= 0,
                  "closed_loop_ratios: times must be ascending and >= 0");
  MINNORM_REQUIRE(control_dt > 0, "closed_loop_ratios: control_dt is ", control_dt, ", expected > 0");
  std::vector<std::vector<double>> out(starts.size(), std::vector<double>(times.size(), std::nan("")));
  parallel_for_blocks(static_cast<int>(starts.size()), threads, [&](int i) {
    typename System::State x = starts[i];
    const double V0 = clf.value(x);
    long k = 0;
    for (size_t j = 0; j < times.size(); ++j) {
      const long until = std::lround(times[j] / control_dt);
      for (; k < until && !diverged(x); ++k) {
        const typename System::Input u = ctrl(x);
        x = rk4_step([&](const typename System::State& s) -> typename System::State { return sys.dynamics(s, u); }, x,
                     control_dt);
      }
      if (!diverged(x)) out[i][j] = clf.value(x) / V0;
    }
  });
  return out;
}

// Share of the ratios in column j below `threshold` (NaN counts as not below).
inline double share_below(const std::vector<std::vector<double>>& ratios, size_t j, double threshold) {
  if (ratios.empty()) return 0.0;
  long n = 0;
  for (const auto& r : ratios) n += r.at(j) < threshold;
  return static_cast<double>(n) / static_cast<double>(ratios.size());
}

// Share of initial states from which V(x(T)) < ratio * V(x0) under the controller.
template <ControlAffineSystem System, class Ctrl, class C>
requires Controller<Ctrl, typename System::State, typename System::Input> && Clf<C, System::nx>
double stabilized_fraction(const System& sys, const Ctrl& ctrl, const C& clf,
                           const std::vector<typename System::State>& starts, double T, double control_dt,
                           double ratio = 0.1, int threads = 1) {
  return share_below(closed_loop_ratios(sys, ctrl, clf, starts, {T}, control_dt, threads), 0, ratio);
}

}  // namespace minnorm
