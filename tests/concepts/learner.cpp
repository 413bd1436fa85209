// A learner with every member the Learner concept names is trained by train_learner; built with MISSING_MEMBER
// it has no env_steps() and must NOT compile, refused naming Learner (expect_compile_fail.cmake).
#include "minnorm/learn/learner.hpp"

struct Problem {
  using State = minnorm::Vector<1>;
  using Input = minnorm::Vector<1>;
};
struct ZeroController {
  Problem::Input operator()(const Problem::State&) const { return Problem::Input::Zero(); }
};
struct CountingLearner {
  using Problem = ::Problem;
  struct Config {};
  static constexpr std::string_view name = "counting";
  CountingLearner(Problem, Config, minnorm::Rng&) {}
  void epoch(minnorm::Rng&) { ++steps; }
#ifndef MISSING_MEMBER
  long env_steps() const { return steps; }
#endif
  ZeroController controller() const { return {}; }
  long steps = 0;
};

// The optional traits are read by value: false means false, absent means the default; a trait that is not a
// bool is refused by the concept.
struct OnDemandOff : CountingLearner {
  using CountingLearner::CountingLearner;
  static constexpr bool solves_on_demand = false;
  static constexpr bool uses_basis = false;
};
struct OnDemandOn : CountingLearner {
  using CountingLearner::CountingLearner;
  static constexpr bool solves_on_demand = true;
};
struct OnDemandInt : CountingLearner {
  using CountingLearner::CountingLearner;
  static constexpr int solves_on_demand = 1;
};
#ifndef MISSING_MEMBER
static_assert(!minnorm::LearnerTraits<OnDemandOff>::solves_on_demand);
static_assert(!minnorm::LearnerTraits<OnDemandOff>::uses_basis);
static_assert(minnorm::LearnerTraits<OnDemandOn>::solves_on_demand && minnorm::LearnerTraits<OnDemandOn>::uses_basis);
static_assert(!minnorm::LearnerTraits<CountingLearner>::solves_on_demand);
static_assert(!minnorm::Learner<OnDemandInt>);
#endif

int main() {
  minnorm::Rng rng(1);
  CountingLearner l(Problem{}, {}, rng);
  return minnorm::train_learner(l, 3, rng) == 3 && l.steps == 3 ? 0 : 1;
}
