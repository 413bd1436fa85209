// SAC checkpoints (learn/sac_checkpoint.hpp): a facade saved mid-episode with a wrapped replay loads back
// equal record by record and saves back to the same bytes; a file written before the model/state split
// (data/sac_v2_pendulum.ckpt, by the Sac of commit 3df7303) loads, re-saves byte for byte and trains on.
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>

#include "check.hpp"
#include "minnorm/learn/sac_train.hpp"
#include "minnorm/systems/pendulum_swingup.hpp"

using namespace minnorm;
namespace fs = std::filesystem;

static std::string slurp(const std::string& p) {
  std::ifstream f(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(f), {});
}

// The fixture's learner: 150 pendulum steps (40 warm-up) from seeds 11 (networks) and 12 (training), so the
// 64-transition replay has wrapped (head 22) and the cursor is inside an episode.
static SacConfig fixture_config() {
  SacConfig c;
  c.obs_dim = 3, c.act_dim = 1, c.hidden = {8, 8}, c.batch_size = 16, c.replay_capacity = 64, c.warmup_steps = 40;
  c.seed = 11;
  return c;
}

template <class Scalar>
static void check_same(const Sac<Scalar>& a, const Sac<Scalar>& b) {
  const auto &ma = a.model(), &mb = b.model();
  CHECK(ma.actor.net().params() == mb.actor.net().params());
  CHECK(ma.q1.params() == mb.q1.params() && ma.q2.params() == mb.q2.params());
  CHECK(ma.q1_target.params() == mb.q1_target.params() && ma.q2_target.params() == mb.q2_target.params());
  CHECK(ma.log_alpha == mb.log_alpha);
  const auto &sa = a.state(), &sb = b.state();
  for (auto [x, y] : {std::pair{&sa.actor_opt, &sb.actor_opt},
                      {&sa.q1_opt, &sb.q1_opt},
                      {&sa.q2_opt, &sb.q2_opt},
                      {&sa.alpha_opt, &sb.alpha_opt}})
    CHECK(x->m() == y->m() && x->v() == y->v() && x->t() == y->t());
  CHECK(sa.updates == sb.updates && sa.env_steps == sb.env_steps);
  CHECK(sa.cursor.need_reset == sb.cursor.need_reset && sa.cursor.obs == sb.cursor.obs);
  CHECK(sa.cursor.episode_return == sb.cursor.episode_return && sa.cursor.episode_length == sb.cursor.episode_length);
  CHECK(sa.cursor.episodes == sb.cursor.episodes);
  const auto &ra = sa.replay, &rb = sb.replay;
  CHECK(ra.size() == rb.size() && ra.head() == rb.head());
  const Eigen::Index k = ra.size();
  CHECK(ra.obs_storage().leftCols(k) == rb.obs_storage().leftCols(k));
  CHECK(ra.action_storage().leftCols(k) == rb.action_storage().leftCols(k));
  CHECK(ra.next_obs_storage().leftCols(k) == rb.next_obs_storage().leftCols(k));
  CHECK(ra.reward_storage().leftCols(k) == rb.reward_storage().leftCols(k));
  CHECK(ra.terminated_storage().leftCols(k) == rb.terminated_storage().leftCols(k));
}

int main() {
  const fs::path dir = fs::temp_directory_path() / ("minnorm_sac_ckpt_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string ck = (dir / "a.ckpt").string(), ck2 = (dir / "b.ckpt").string();

  // Save with the facade, load into a fresh learner: every record equal, the generator restored, the
  // same bytes when saved again, and training goes on as it would have.
  for (bool with_replay : {true, false}) {
    Sac<float> a(fixture_config());
    PendulumSwingup env;
    Rng rng(12);
    train_sac(a, env, 150, rng);
    CHECK(!a.cursor().need_reset && a.replay().head() == 22);
    save_sac_checkpoint(ck, a, &rng, with_replay);
    Sac<float> b(fixture_config());
    Rng rng_b(999);
    load_sac_checkpoint(ck, b, &rng_b);
    if (with_replay) {
      check_same(a, b);
      save_sac_checkpoint(ck2, b, &rng_b, true);
      CHECK(slurp(ck) == slurp(ck2));
      PendulumSwingup env_b = env;
      Rng rng_a = rng;
      train_sac(a, env, 30, rng_a);
      train_sac(b, env_b, 30, rng_b);
      check_same(a, b);
    } else {
      CHECK(b.replay().size() == 0 && b.model().actor.net().params() == a.model().actor.net().params());
      CHECK(b.updates() == a.updates() && b.cursor().obs == a.cursor().obs);
    }
    CHECK(rng_b() != Rng(999)());
  }

  // The pre-split fixture: the same records in the same order, so it loads, and saving the loaded learner
  // gives the file back byte for byte. Its counters are those the writing program printed.
  {
    const std::string fixture = std::string(MINNORM_TEST_DATA) + "/sac_v2_pendulum.ckpt";
    Sac<float> s(fixture_config());
    Rng rng;
    load_sac_checkpoint(fixture, s, &rng);
    CHECK(s.updates() == 111 && s.env_steps() == 150);
    CHECK(s.replay().size() == 64 && s.replay().head() == 22 && !s.cursor().need_reset);
    CHECK_NEAR(s.alpha(), 0.96539307, 1e-7);
    save_sac_checkpoint(ck2, s, &rng, true);
    CHECK_MSG(slurp(ck2) == slurp(fixture), "re-saved fixture differs from " << fixture);
    PendulumSwingup env;
    env.reset(rng);
    train_sac(s, env, 20, rng);
    CHECK(s.updates() == 111 + 20 && s.env_steps() == 170);
  }
  // The actor alone (what a controller reads): the saved actor's parameters, with or without the replay;
  // a fresh one as SacModel initializes it; another shape or a non-SAC file refused.
  {
    Sac<float> a(fixture_config());
    PendulumSwingup env;
    Rng rng(12);
    train_sac(a, env, 150, rng);
    for (bool with_replay : {true, false}) {
      save_sac_checkpoint(ck, a, &rng, with_replay);
      const auto actor = load_sac_actor<float>(ck, fixture_config());
      CHECK(actor.net().params() == a.model().actor.net().params());
      CHECK(actor.obs_dim() == 3 && actor.act_dim() == 1);
    }
    CHECK(make_sac_actor<float>(fixture_config()).net().params() ==
          Sac<float>(fixture_config()).model().actor.net().params());
    SacConfig other = fixture_config();
    other.obs_dim = 4;
    CHECK_THROWS(load_sac_actor<float>(ck, other));
    io::CheckpointWriter w;
    w.text("learner", "ars");
    w.save(ck2);
    CHECK_THROWS(load_sac_actor<float>(ck2, fixture_config()));
  }
  fs::remove_all(dir);
  return minnorm_test::report();
}
