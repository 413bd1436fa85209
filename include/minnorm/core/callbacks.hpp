// One callback style for every training loop, ensmallen's: a callback is an object with hooks, each called after
// its event and returning void, or bool (true: stop training after this event). Every callback handed to a loop
// must have that loop's hook, so a callback is never ignored silently:
//   end_epoch(learner, epoch)  after each epoch of train_learner (learn/learner.hpp)
//   end_step(learner, info)    after each env step of train_sac (learn/sac_train.hpp) and bullet::train_rabbit
// end_epoch_callback(f) and end_step_callback(f) make such an object from a lambda.
#pragma once

#include <concepts>
#include <type_traits>
#include <utility>

namespace minnorm {

template <class Cb, class L>
concept EndEpochCallback = requires(Cb& cb, L& l, int e) {
  cb.end_epoch(l, e);
};

template <class Cb, class L, class Info>
concept EndStepCallback = requires(Cb& cb, L& l, const Info& info) {
  cb.end_step(l, info);
};

// A lambda as a callback; usable as const when the lambda is (one that is not `mutable`).
template <class F>
struct EndEpochFunction {
  F f;
  template <class L>
  requires std::invocable<F&, L&, int>
  decltype(auto) end_epoch(L& l, int epoch) { return f(l, epoch); }
  template <class L>
  requires std::invocable<const F&, L&, int>
  decltype(auto) end_epoch(L& l, int epoch) const { return f(l, epoch); }
};
template <class F>
struct EndStepFunction {
  F f;
  template <class L, class Info>
  requires std::invocable<F&, L&, const Info&>
  decltype(auto) end_step(L& l, const Info& info) { return f(l, info); }
  template <class L, class Info>
  requires std::invocable<const F&, L&, const Info&>
  decltype(auto) end_step(L& l, const Info& info) const { return f(l, info); }
};
template <class F>
EndEpochFunction<std::decay_t<F>> end_epoch_callback(F&& f) {
  return {std::forward<F>(f)};
}
template <class F>
EndStepFunction<std::decay_t<F>> end_step_callback(F&& f) {
  return {std::forward<F>(f)};
}

namespace detail {
// Runs one hook call; true when it asks to stop.
template <class Call>
bool run_hook(Call&& call) {
  if constexpr (std::is_void_v<std::invoke_result_t<Call&>>) {
    call();
    return false;
  } else {
    return static_cast<bool>(call());
  }
}
}  // namespace detail

// Calls every callback's hook for one event; true when one of them asked to stop (the loops' one rule).
template <class L, class... Callbacks>
bool end_epoch_all([[maybe_unused]] L& learner, [[maybe_unused]] int epoch, Callbacks&... callbacks) {
  return (detail::run_hook([&] { return callbacks.end_epoch(learner, epoch); }) | ... | false);
}
template <class L, class Info, class... Callbacks>
bool end_step_all([[maybe_unused]] L& learner, [[maybe_unused]] const Info& info, Callbacks&... callbacks) {
  return (detail::run_hook([&] { return callbacks.end_step(learner, info); }) | ... | false);
}

}  // namespace minnorm
