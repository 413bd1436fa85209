// Acting with a shared SAC model (learn/sac_act.hpp): a briefly trained actor evaluated at 2000 observations
// on one thread and on two std::threads (each with its own SacActWorkspace, or its own workspace of the
// learner's SacResidualController) gives bitwise the same actions; acting never changes the model.
#include <thread>
#include <vector>

#include "check.hpp"
#include "minnorm/learn/sac.hpp"
#include "minnorm/learn/sac_learner.hpp"

using namespace minnorm;

namespace {
constexpr int kObs = 14, kAct = 4, kInputs = 2000;

// A trained (not initial) actor: 20 updates on random transitions, every seed fixed.
Sac<float> trained() {
  SacConfig c;
  c.obs_dim = kObs, c.act_dim = kAct, c.batch_size = 64, c.replay_capacity = 500, c.seed = 5;
  Sac<float> sac(c);
  Rng rng(6);
  Eigen::VectorXd o(kObs), a(kAct), n(kObs);
  for (int i = 0; i < 500; ++i) {
    fill_normal(o, rng), fill_normal(n, rng), fill_normal(a, rng, 0.5);
    sac.add_transition(o, a.cwiseMax(-1).cwiseMin(1), -o.squaredNorm(), n, i % 40 == 0);
  }
  for (int i = 0; i < 20; ++i) sac.update(rng);
  return sac;
}

struct ZeroBase {
  Vector<kAct> act(const Vector<kObs>&) const { return Vector<kAct>::Zero(); }
};

// out[i] = f(i, ws) for i in [0, kInputs), with `threads` threads taking every threads-th input, each with
// a workspace of its own.
template <class Ws, class F>
std::vector<Eigen::Vector4d> run(int threads, F f) {
  std::vector<Eigen::Vector4d> out(kInputs);
  std::vector<std::thread> pool;
  for (int t = 0; t < threads; ++t)
    pool.emplace_back([&, t] {
      Ws ws;
      for (int i = t; i < kInputs; i += threads) out[static_cast<size_t>(i)] = f(i, ws);
    });
  for (auto& th : pool) th.join();
  return out;
}
}  // namespace

int main() {
  const Sac<float> sac = trained();
  CHECK(sac.updates() == 20);
  const SacModel<float>& model = sac.model();
  const Eigen::VectorXf actor_before = model.actor.net().params();
  std::vector<Vector<kObs>> xs(kInputs);
  Rng rng(7);
  for (auto& x : xs) fill_normal(x, rng, 2.0);

  auto act = [&](int i, SacActWorkspace<float>& d) {
    return Eigen::Vector4d(sac_act_deterministic(model, d, xs[static_cast<size_t>(i)]).cast<double>());
  };
  const auto one = run<SacActWorkspace<float>>(1, act), two = run<SacActWorkspace<float>>(2, act);
  int differ = 0;
  for (int i = 0; i < kInputs; ++i) differ += one[static_cast<size_t>(i)] != two[static_cast<size_t>(i)];
  CHECK_MSG(differ == 0, differ << " of " << kInputs << " actions differ between 1 and 2 threads");
  // Not trivially equal: the actions vary with the input and lie strictly inside (-1, 1).
  CHECK(one[0] != one[1] && one[0].cwiseAbs().maxCoeff() < 1);

  // The learner's controller: one value called from both threads, each call in its caller's workspace, and
  // the convenience call (a workspace of its thread) agrees, also after that workspace served another actor.
  const SacResidualController<ZeroBase, kObs, kAct> ctrl(
      std::make_shared<const ResidualMlpPolicy<float>>(model.actor, ResidualBound(kAct, 1.0)), ZeroBase{});
  auto call = [&](int i, SquashedGaussianEvalWorkspace<float>& ws) { return ctrl(xs[static_cast<size_t>(i)], ws); };
  const auto c1 = run<SquashedGaussianEvalWorkspace<float>>(1, call),
             c2 = run<SquashedGaussianEvalWorkspace<float>>(2, call);
  differ = 0;
  for (int i = 0; i < kInputs; ++i)
    differ += c1[static_cast<size_t>(i)] != c2[static_cast<size_t>(i)] ||
              c1[static_cast<size_t>(i)] != one[static_cast<size_t>(i)];
  CHECK_MSG(differ == 0, differ << " controller outputs differ (threads or from sac_act_deterministic)");
  CHECK(ctrl(xs[3]) == c1[3]);
  {
    SquashedGaussianConfig small = model.actor.config();
    for (int& h : small.hidden) h = 7;  // same depth, other widths
    SquashedGaussianPolicy<float> other(small);
    Rng r2(3);
    other.init(r2);
    const SacResidualController<ZeroBase, kObs, kAct> ctrl2(
        std::make_shared<const ResidualMlpPolicy<float>>(other, ResidualBound(kAct, 1.0)), ZeroBase{});
    SquashedGaussianEvalWorkspace<float> fresh;
    CHECK(ctrl2(xs[3]) == ctrl2(xs[3], fresh));
    CHECK(ctrl(xs[3]) == c1[3]);
  }
  CHECK(model.actor.net().params() == actor_before);

  // The facade acts through the same functions: same action as a caller-owned SacActWorkspace.
  Sac<float> copy = sac;
  CHECK(Eigen::Vector4d(copy.act_deterministic(xs[9]).cast<double>()) == one[9]);
  return minnorm_test::report();
}
