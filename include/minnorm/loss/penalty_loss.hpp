// The paper's penalty loss, pointwise and over a batch:
//   H(x, u) = ||u||^2 + lambda * max(0, Delta~),  Delta~ = (V(x_{k+1}) - V(x_k)) / dt + sigma(x_k),
// where x_{k+1} is the measured state one control period after applying u at x_k (Westenbroek et al. eq. 7-9).
#pragma once

#include <algorithm>
#include <vector>

#include "minnorm/core/concepts.hpp"
#include "minnorm/core/parallel.hpp"
#include "minnorm/core/require.hpp"

namespace minnorm {

// Finite-difference estimate of dV/dt + sigma over one control period, from V(x_k), V(x_{k+1}) and sigma(x_k)
// (for a CLF evaluated elsewhere, as RABBIT's output CLF is) ...
inline double delta_tilde(double v, double v_next, double sigma, double dt) { return (v_next - v) / dt + sigma; }

// ... and from the CLF itself.
template <int N, class C>
requires Clf<C, N>
double delta_tilde(const C& clf, const Vector<N>& x, const Vector<N>& x_next, double dt) {
  return delta_tilde(clf.value(x), clf.value(x_next), clf.sigma(x), dt);
}

template <class U>
double penalty_loss(const U& u, double delta, double lambda) {
  return u.squaredNorm() + lambda * std::max(0.0, delta);
}

// The reward a reinforcement learner maximizes for the same loss: -reward_scale * H(x, u).
template <class U>
double penalty_reward(const U& u, double delta, double lambda, double reward_scale) {
  return -reward_scale * penalty_loss(u, delta, lambda);
}

// One measured transition and its loss terms.
template <int N, int NU>
struct Transition {
  Vector<N> x, x_next;
  Vector<NU> u;
};

// Mean data loss of policy parameters theta over fixed states, by querying the plant once per state.
template <class P, TransitionPlant Plant, class C>
requires LinearInParameters<P, typename Plant::State> && Clf<C, Plant::State::RowsAtCompileTime>
double data_loss(const P& policy, const VectorX& theta, const Plant& plant, const C& clf,
                 const std::vector<typename Plant::State>& states, double lambda, int threads = 1) {
  MINNORM_REQUIRE(!states.empty(), "data_loss: no states");
  constexpr int N = Plant::State::RowsAtCompileTime;
  const double sum = parallel_sum(static_cast<int>(states.size()), threads, [&](int i) {
    const auto& x = states[i];
    const auto u = policy.act(x, theta);
    return penalty_loss(u, delta_tilde<N>(clf, x, plant.transition(x, u), plant.dt()), lambda);
  });
  MINNORM_CHECK_FINITE(sum, "data_loss: the loss over ", states.size(), " states");
  return sum / static_cast<double>(states.size());
}

// The same for any controller u = ctrl(x) (for learners whose policy is not linear in parameters).
// threads > 1 needs a ctrl that is safe to call concurrently.
template <class Ctrl, TransitionPlant Plant, class C>
requires Controller<Ctrl, typename Plant::State, typename Plant::Input> && Clf<C, Plant::State::RowsAtCompileTime>
double controller_data_loss(const Ctrl& ctrl, const Plant& plant, const C& clf,
                            const std::vector<typename Plant::State>& states, double lambda, int threads = 1) {
  MINNORM_REQUIRE(!states.empty(), "controller_data_loss: no states");
  constexpr int N = Plant::State::RowsAtCompileTime;
  const double sum = parallel_sum(static_cast<int>(states.size()), threads, [&](int i) {
    const auto& x = states[i];
    const typename Plant::Input u = ctrl(x);
    return penalty_loss(u, delta_tilde<N>(clf, x, plant.transition(x, u), plant.dt()), lambda);
  });
  MINNORM_CHECK_FINITE(sum, "controller_data_loss: the loss over ", states.size(), " states");
  return sum / static_cast<double>(states.size());
}

}  // namespace minnorm
