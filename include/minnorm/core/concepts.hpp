// The small compile-time interfaces where systems, CLFs, policies, plants and learners meet.
// A system is control affine, xdot = f(x) + g(x) u; a CLF gives V, grad V and the rate sigma;
// a plant only answers "from x, hold u for one control period dt: where do we land?".
#pragma once

#include <concepts>

#include "minnorm/core/random.hpp"
#include "minnorm/core/types.hpp"

namespace minnorm {

// xdot = f(x) + g(x) u with fixed sizes; dynamics(x, u) is xdot itself (what SimulatedPlant integrates; it may be
// cheaper than f + g u). Example: systems/double_pendulum.hpp.
//   struct S { static constexpr int nx = 4, nu = 2; using State = Vector<4>; using Input = Vector<2>;
//              State f(const State&) const; Matrix<4, 2> g(const State&) const;
//              State dynamics(const State&, const Input&) const; };
template <class S>
concept ControlAffineSystem = requires(const S& s, const typename S::State& x, const typename S::Input& u) {
  requires std::same_as < std::remove_cv_t<decltype(S::nx)>,
  int > ;
  requires std::same_as < std::remove_cv_t<decltype(S::nu)>,
  int > ;
  typename S::State;
  typename S::Input;
  { s.f(x) } -> std::convertible_to<Vector<S::nx>>;
  { s.g(x) } -> std::convertible_to<Matrix<S::nx, S::nu>>;
  { s.dynamics(x, u) } -> std::convertible_to<typename S::State>;
};

// A control Lyapunov function over states of size N: V(x), grad V(x) as a row, and the required
// decrease rate sigma(x) (we ask dV/dt <= -sigma(x)).
template <class C, int N>
concept Clf = requires(const C& c, const Vector<N>& x) {
  { c.value(x) } -> std::convertible_to<double>;
  { c.gradient(x) } -> std::convertible_to<Matrix<1, N>>;
  { c.sigma(x) } -> std::convertible_to<double>;
};

// A quadratic CLF, V = x' P x: the exact penalty solver (learn/penalty_solver.hpp) needs P to write Delta~ as a
// quadratic in u from a linearized one-step map.
template <class C, int N>
concept QuadraticClfLike = Clf<C, N> && requires(const C& c) {
  { c.P() } -> std::convertible_to<Matrix<N, N>>;
};

// A state-feedback policy: u = act(x) for a state x.
template <class P, class State>
concept Policy = requires(const P& p, const State& x) {
  {p.act(x)};
};

// A policy linear in its parameters: u(x, theta) = u0(x) + Phi(x) theta, Phi nu x num_params, with the current
// theta (a learner's start). It names its State and Input (the learners and the exact solver size their data by
// them). The penalty loss of such a policy is convex in theta (the paper's lemma).
template <class P, class State>
concept LinearInParameters = Policy<P, State> && requires(const P& p, const State& x, const VectorX& theta) {
  typename P::State;
  typename P::Input;
  requires std::same_as<typename P::State, State>;
  { p.num_params() } -> std::convertible_to<int>;
  { p.features(x) } -> std::convertible_to<MatrixX>;
  { p.offset(x) } -> std::convertible_to<typename P::Input>;
  { p.act(x, theta) } -> std::convertible_to<typename P::Input>;
  { p.theta() } -> std::convertible_to<VectorX>;
};

// A controller as a value: copyable, u = c(x), safe to call from several threads at once (what learners hand out
// and what the evaluation in eval/controller_metrics.hpp runs).
template <class C, class State, class Input>
concept Controller = std::copy_constructible<C> && requires(const C& c, const State& x) {
  { c(x) } -> std::convertible_to<Input>;
};

// What a learner may see of a plant: from state x, hold input u for one control period dt,
// observe the next state. Learners never call f or g.
template <class P>
concept TransitionPlant = requires(const P& p, const typename P::State& x, const typename P::Input& u) {
  typename P::State;
  typename P::Input;
  { p.dt() } -> std::convertible_to<double>;
  { p.transition(x, u) } -> std::convertible_to<typename P::State>;
};

// One step of an episodic environment, as reinforcement learners see it. "terminated" is a true
// end (a fall, a goal): no bootstrap; "truncated" is a time limit: bootstrap from the next value.
template <class Observation>
struct StepResult {
  Observation observation;
  double reward = 0.0;
  bool terminated = false;
  bool truncated = false;
};

// Environment: actions are normalized to [-1, 1]^action_dim; the environment scales them.
template <class E>
concept Environment = requires(E& e, Rng& rng, const typename E::Action& a) {
  typename E::Observation;
  typename E::Action;
  { e.observation_dim() } -> std::convertible_to<int>;
  { e.action_dim() } -> std::convertible_to<int>;
  { e.reset(rng) } -> std::convertible_to<typename E::Observation>;
  { e.step(a) } -> std::convertible_to<StepResult<typename E::Observation>>;
};

// The smallest model of each concept, in one state and one input: what the static_asserts next to the generic
// definitions (SimulatedPlant, MinNormController, OneStepResidualEnv, ...) instantiate them with.
namespace detail {
struct Integrator1 {  // xdot = u
  static constexpr int nx = 1, nu = 1;
  using State = Vector<1>;
  using Input = Vector<1>;
  State f(const State&) const { return State::Zero(); }
  Matrix<1, 1> g(const State&) const { return Matrix<1, 1>::Identity(); }
  State dynamics(const State&, const Input& u) const { return u; }
};
struct Hold1 {  // x_{k+1} = x_k + dt u
  using State = Vector<1>;
  using Input = Vector<1>;
  double dt() const { return 1e-3; }
  State transition(const State& x, const Input& u) const { return x + dt() * u; }
};
struct Bowl1 {  // V = x^2, sigma = x^2
  double value(const Vector<1>& x) const { return x.squaredNorm(); }
  Matrix<1, 1> gradient(const Vector<1>& x) const { return 2.0 * x.transpose(); }
  double sigma(const Vector<1>& x) const { return x.squaredNorm(); }
};
struct Zero1 {  // u = 0
  Vector<1> act(const Vector<1>&) const { return Vector<1>::Zero(); }
};
}  // namespace detail
static_assert(ControlAffineSystem<detail::Integrator1>);
static_assert(TransitionPlant<detail::Hold1>);
static_assert(Clf<detail::Bowl1, 1>);
static_assert(Policy<detail::Zero1, Vector<1>>);

}  // namespace minnorm
