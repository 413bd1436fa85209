// The one callback style (core/callbacks.hpp) in both training loops: every callback hears of each epoch or env
// step, a hook returning true stops training after it (the others still hear of that event), a void hook never
// stops, and a callback without the loop's hook is refused at compile time instead of being ignored.
#include <string_view>

#include "check.hpp"
#include "minnorm/core/callbacks.hpp"
#include "minnorm/learn/learner.hpp"
#include "minnorm/learn/sac_train.hpp"

using namespace minnorm;

namespace {

struct OneState {
  using State = Vector<1>;
  using Input = Vector<1>;
};
struct ZeroController {
  OneState::Input operator()(const OneState::State&) const { return OneState::Input::Zero(); }
};
struct CountingLearner {
  using Problem = OneState;
  struct Config {};
  static constexpr std::string_view name = "counting";
  CountingLearner(Problem, Config, Rng&) {}
  void epoch(Rng&) { ++epochs; }
  long env_steps() const { return epochs; }
  ZeroController controller() const { return {}; }
  long epochs = 0;
};
static_assert(Learner<CountingLearner>);

struct StopAt {
  int at;
  int heard = 0;
  bool end_epoch(CountingLearner&, int e) {
    ++heard;
    return e == at;
  }
};
struct Listen {
  int heard = 0;
  void end_epoch(CountingLearner&, int) { ++heard; }
};
struct NoHook {
  void end_step(CountingLearner&, int) {}
};
template <class Cb>
concept TrainsWith = requires(CountingLearner& l, Rng& rng, Cb& cb) {
  train_learner(l, 3, rng, cb);
};
static_assert(TrainsWith<StopAt> && TrainsWith<Listen>);
static_assert(!TrainsWith<NoHook> && !EndEpochCallback<NoHook, CountingLearner>);

// One-step episodes with a constant reward: the loop's counts are all there is to check.
struct Flat {
  using Observation = Vector<1>;
  using Action = Vector<1>;
  int observation_dim() const { return 1; }
  int action_dim() const { return 1; }
  Observation reset(Rng&) { return Observation::Zero(); }
  StepResult<Observation> step(const Action&) { return {Observation::Zero(), 1.0, true, false}; }
};
static_assert(Environment<Flat>);
template <class Cb>
concept SacTrainsWith = requires(Sac<double>& s, Flat& env, Rng& rng, Cb& cb) {
  train_sac(s, env, 5, rng, cb);
};
static_assert(!SacTrainsWith<Listen>);  // an epoch hook is not a step hook

void check_train_learner() {
  Rng rng(1);
  {
    CountingLearner l(OneState{}, {}, rng);
    StopAt stop{3};
    Listen listen;
    CHECK(train_learner(l, 10, rng, stop, listen) == 3);
    CHECK(l.epochs == 3 && stop.heard == 3 && listen.heard == 3);
  }
  {
    CountingLearner l(OneState{}, {}, rng);
    Listen listen;
    int lambda_heard = 0;
    CHECK(train_learner(l, 4, rng, listen, end_epoch_callback([&](CountingLearner&, int) { ++lambda_heard; })) == 4);
    CHECK(l.epochs == 4 && listen.heard == 4 && lambda_heard == 4);
  }
  {
    CountingLearner l(OneState{}, {}, rng);
    CHECK(train_learner(l, 2, rng) == 2 && l.epochs == 2);
  }
}

void check_train_sac() {
  SacConfig c;
  c.obs_dim = 1, c.act_dim = 1, c.hidden = {4}, c.batch_size = 4, c.warmup_steps = 8, c.replay_capacity = 100;
  c.seed = 2;
  Sac<double> sac(c);
  Flat env;
  Rng rng(3);
  long long seen = 0, last = 0;
  int episodes_heard = 0;
  const auto count = end_step_callback([&](Sac<double>&, const SacStepInfo& i) {
    ++seen;
    last = i.env_step;
    episodes_heard += i.episode_end;
  });
  const auto stop = end_step_callback([](Sac<double>&, const SacStepInfo& i) { return i.env_step == 12; });
  CHECK(train_sac(sac, env, 30, rng, count, stop) == 12);
  CHECK(seen == 12 && last == 12 && episodes_heard == 12 && sac.env_steps() == 12);
  // Training goes on from where it stopped.
  CHECK(train_sac(sac, env, 5, rng, count) == 5);
  CHECK(seen == 17 && last == 17 && sac.env_steps() == 17);
}

}  // namespace

int main() {
  check_train_learner();
  check_train_sac();
  return minnorm_test::report();
}
