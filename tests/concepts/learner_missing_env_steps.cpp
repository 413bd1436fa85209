// Must NOT compile: a learner without env_steps() given to train_learner, which requires Learner.
// tests/concepts/expect_compile_fail.cmake checks that the compiler refuses it naming the concept.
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
  ZeroController controller() const { return {}; }
  long steps = 0;
};

int main() {
  minnorm::Rng rng(1);
  CountingLearner l(Problem{}, {}, rng);
  return minnorm::train_learner(l, 3, rng) == 3 ? 0 : 1;
}
