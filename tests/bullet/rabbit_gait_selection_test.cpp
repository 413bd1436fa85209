// The gait term of train_rabbit's selection score (RabbitTrainConfig::gait_starts): on the x1 plant from the
// published state, the policy before any update (a residual near 0) is the nominal law on its own model, which walks
// to the cap, so with a change limit of 1 (the transient from the published state is larger than the gait's own
// 0.005) every gait walk counts; the score is the walks' steps plus those of the periodic gait walks. With a change
// limit of 0 no walk is periodic and the score is the walks alone. Bad gait settings are refused.
#include "check.hpp"
#include "minnorm_bullet/rabbit_training.hpp"
#include "minnorm_bullet/walk_study.hpp"

using namespace minnorm;

static bullet::RabbitTrainResult train(double change_limit, int gait_starts = 2) {
  bullet::RabbitTrainConfig tc = bullet::default_rabbit_train_config();
  tc.env_steps = 150, tc.eval_interval = 100, tc.eval_walk_steps = 8;
  tc.eval_perturbation = {0, 0, true};
  tc.eval_start_seeds = bullet::start_seed_range(bullet::selection_start_seed, 2);
  tc.env.plant_mass_scale = 1;
  tc.env.link_mass_min = tc.env.link_mass_max = 0;
  tc.env.noise = {};
  tc.gait_starts = gait_starts, tc.gait_skip = 3, tc.gait_change_limit = change_limit;
  SacConfig sc = bullet::rabbit_sac_config(0);
  sc.warmup_steps = 100;
  Sac<float> sac(sc);
  return bullet::train_rabbit(sac, tc);
}

int main() {
  const bullet::RabbitTrainResult on = train(1), off = train(0);
  CHECK(on.evals.size() == 2 && off.evals.size() == 2);  // at 100 (the end of warm-up) and at the end
  if (!on.evals.empty() && !off.evals.empty()) {         // the first selection, before any update
    const bullet::RabbitEvalPoint &a = on.evals.front(), &b = off.evals.front();
    int walked = 0, gait = 0;
    for (int s : a.steps_walked) walked += s;
    for (int s : a.gait_steps) gait += s;
    std::cout << "  env step " << a.env_step << ": walks " << walked << ", gait walks " << gait << ", periodic "
              << a.periodic_walks << ", score " << a.score << " (limit 0: " << b.score << ")\n";
    CHECK(a.gait_steps.size() == 2u && walked == 16 && gait == 16);  // the nominal law walks to the cap
    CHECK(a.periodic_walks == 2 && a.score == walked + gait);
    CHECK(b.periodic_walks == 0 && b.score == walked && b.gait_steps == a.gait_steps);
  }
  CHECK(train(1, 0).evals.front().gait_steps.empty());
  CHECK_THROWS(train(1, 3));  // more gait starts than selection starts
  CHECK_THROWS(train(-1));
  // The rule itself: selection walks must be long enough to judge the changes after gait_skip crossings.
  bullet::RabbitTrainConfig c = bullet::default_rabbit_train_config();
  CHECK(bullet::gait_selection_error(c).empty());
  c.eval_walk_steps = c.gait_skip + 1;
  CHECK(bullet::gait_selection_error(c).find("too short to judge a gait walk") != std::string::npos);
  c.gait_starts = 0;  // no gait walks: any length
  CHECK(bullet::gait_selection_error(c).empty());
  return minnorm_test::report();
}
