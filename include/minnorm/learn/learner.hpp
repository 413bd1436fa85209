// What every learner of the penalty loss is given, the one shape all learners share, and the loop that trains one.
// A learner owns its PenaltyProblem (policy, plant, CLF, region W^c, lambda): it sees the plant only through
// transitions. Constructed as L(problem, config, rng); epoch(rng) gathers one batch of transitions and updates;
// controller() is the current controller, a value safe to call from several threads at once. train_learner calls each
// callback's end_epoch(learner, epoch) (core/callbacks.hpp: returning true stops training).
#pragma once

#include <concepts>
#include <memory>
#include <string_view>
#include <type_traits>

#include "minnorm/core/callbacks.hpp"
#include "minnorm/core/concepts.hpp"
#include "minnorm/core/ellipsoid_sampling.hpp"
#include "minnorm/core/require.hpp"

namespace minnorm {

// The learning problem: minimize E_{x ~ U(W^c)} [ ||u(x)||^2 + lambda max(0, Delta~(x, u(x))) ] from transitions.
template <class PolicyT, TransitionPlant PlantT, class ClfT>
requires Clf<ClfT, PlantT::State::RowsAtCompileTime>
struct PenaltyProblem {
  using Policy = PolicyT;
  using Plant = PlantT;
  using ClfType = ClfT;
  using State = typename PlantT::State;
  using Input = typename PlantT::Input;
  static constexpr int N = State::RowsAtCompileTime;
  static constexpr int NU = Input::RowsAtCompileTime;

  Policy policy;  // linear learners learn its theta; others use its base u_m (policy.base())
  Plant plant;
  ClfT clf;
  EllipsoidSampler<N> region;
  double lambda;
};

// The problem's type deduced from its parts (aggregate deduction is not in every compiler we build with).
template <class Policy, TransitionPlant Plant, class C>
PenaltyProblem<Policy, Plant, C> make_penalty_problem(Policy policy, Plant plant, C clf,
                                                      EllipsoidSampler<Plant::State::RowsAtCompileTime> region,
                                                      double lambda) {
  return {std::move(policy), std::move(plant), std::move(clf), std::move(region), lambda};
}

// A policy linear in its parameters at fixed theta, as a controller (shares the problem, copies theta).
template <class Problem>
requires LinearInParameters<typename Problem::Policy, typename Problem::State>
class PolicyController {
 public:
  PolicyController(std::shared_ptr<const Problem> problem, VectorX theta)
      : problem_(std::move(problem)), theta_(std::move(theta)) {}
  typename Problem::Input operator()(const typename Problem::State& x) const { return problem_->policy.act(x, theta_); }
  const VectorX& theta() const { return theta_; }

 private:
  std::shared_ptr<const Problem> problem_;
  VectorX theta_;
};

namespace detail {
// An optional learner trait is absent, or a static constexpr bool.
template <class T>
concept BoolTrait = std::same_as < std::remove_cvref_t<T>,
bool > ;
template <class L>
concept OptionalBoolTraits = (
                                 !requires { L::solves_on_demand; } ||
                                 requires { requires BoolTrait<decltype(L::solves_on_demand)>; }) &&
                             (
                                 !requires { L::uses_basis; } ||
                                 requires { requires BoolTrait<decltype(L::uses_basis)>; });
}  // namespace detail

// The contract of a learner. One constructor shape, L(problem, config, rng); name is what apps call it.
// Two optional traits, each a `static constexpr bool` when present (read by value through LearnerTraits):
// solves_on_demand (controller() costs a solve when the data changed; default false) and uses_basis (the
// answer depends on the problem's basis; default true).
template <class L>
concept Learner = requires(L& l, const L& cl, Rng& rng) {
  typename L::Problem;
  typename L::Config;
  requires std::constructible_from<L, typename L::Problem, typename L::Config, Rng&>;
  { L::name } -> std::convertible_to<std::string_view>;
  l.epoch(rng);
  { cl.env_steps() } -> std::convertible_to<long>;
  { l.controller() } -> Controller<typename L::Problem::State, typename L::Problem::Input>;
  requires detail::OptionalBoolTraits<L>;
};

// What the drivers read of a learner beyond its members, by value, with the defaults above.
template <Learner L>
struct LearnerTraits {
  static constexpr bool solves_on_demand = [] {
    if constexpr (requires { L::solves_on_demand; })
      return L::solves_on_demand;
    else
      return false;
  }();
  static constexpr bool uses_basis = [] {
    if constexpr (requires { L::uses_basis; })
      return L::uses_basis;
    else
      return true;
  }();
};

// A learner whose answer is the theta of the problem's linear policy.
template <class L>
concept LinearLearner = Learner<L> && LinearInParameters<typename L::Problem::Policy, typename L::Problem::State> &&
    requires(L& l) {
  { l.theta() } -> std::convertible_to<VectorX>;
};

// Runs `epochs` epochs; returns the number run (fewer if a callback's end_epoch returned true: core/callbacks.hpp).
template <Learner L, class... Callbacks>
requires(EndEpochCallback<std::remove_reference_t<Callbacks>, L>&&...) int train_learner(L& learner, int epochs,
                                                                                         Rng& rng,
                                                                                         Callbacks&&... callbacks) {
  MINNORM_REQUIRE(epochs >= 0, "train_learner: epochs is ", epochs, ", expected >= 0");
  for (int e = 1; e <= epochs; ++e) {
    learner.epoch(rng);
    if (end_epoch_all(learner, e, callbacks...)) return e;
  }
  return epochs;
}

}  // namespace minnorm
