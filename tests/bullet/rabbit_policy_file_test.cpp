// train_rabbit's policy files (minnorm_bullet/rabbit_policy_file.hpp): the residual bound travels with the actor.
// A file written with S = 80 loads as 80 when no bound is asked, and when 80 is; asking 40 is refused. A plain SAC
// checkpoint (a policy file of an older train_rabbit) has no bound: refused unless one is given, then takes it.
// The actor read back is the one written, bit for bit, and the selection snapshots of train_rabbit record the bound.
#include <unistd.h>

#include <filesystem>

#include "check.hpp"
#include "minnorm/learn/sac_checkpoint.hpp"
#include "minnorm_bullet/rabbit_policy_file.hpp"
#include "minnorm_bullet/rabbit_training.hpp"
#include "minnorm_bullet/walk_study.hpp"

using namespace minnorm;
namespace fs = std::filesystem;

static std::string error_of(const std::string& path, double asked) {
  try {
    (void)bullet::load_rabbit_policy(path, asked);
  } catch (const io::CheckpointError& e) {
    return e.what();
  }
  return "";
}
static bool has(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

int main() {
  const fs::path dir = fs::temp_directory_path() / ("minnorm_rabbit_policy_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string path = (dir / "policy.ckpt").string(), old = (dir / "old.ckpt").string();
  const Sac<float> sac(bullet::rabbit_sac_config(5));
  {
    io::CheckpointWriter w;
    bullet::write_rabbit_policy(w, sac, 80);
    w.save(path);
  }
  const bullet::RabbitPolicy p = bullet::load_rabbit_policy(path);
  CHECK(p.residual_limit == 80);
  CHECK(p.actor.net().params() == sac.actor().net().params());
  CHECK(bullet::load_rabbit_policy(path, 80).residual_limit == 80);
  const std::string e = error_of(path, 40);
  std::cout << "  asked 40: " << e << "\n";
  CHECK_MSG(has(e, "'" + path + "'") && has(e, "trained with residual bound 80 N m, not the 40"), e);

  save_sac_checkpoint(old, sac, nullptr, false);
  const std::string e_old = error_of(old, 0);
  std::cout << "  older file: " << e_old << "\n";
  CHECK_MSG(has(e_old, "records no residual bound"), e_old);
  const bullet::RabbitPolicy q = bullet::load_rabbit_policy(old, 40);
  CHECK(q.residual_limit == 40 && q.actor.net().params() == sac.actor().net().params());

  io::CheckpointWriter unused;
  CHECK_THROWS(bullet::write_rabbit_policy(unused, sac, 0));
  CHECK_THROWS(bullet::load_rabbit_policy(path, -1));

  // train_rabbit's kept policy and snapshots carry the training's bound (a few hundred env steps: any policy will do).
  bullet::RabbitTrainConfig tc = bullet::default_rabbit_train_config();
  tc.env_steps = 300, tc.eval_interval = 100, tc.eval_walk_steps = 1;
  tc.eval_start_seeds = {bullet::selection_start_seed};
  tc.gait_starts = 0;  // 1-step walks cannot judge a gait
  tc.env.residual_limit = 55;
  Sac<float> trainer([] {
    SacConfig c = bullet::rabbit_sac_config(0);
    c.warmup_steps = 100;
    return c;
  }());
  tc.best_path = (dir / "best.ckpt").string();
  tc.snapshot_dir = (dir / "snapshots").string();
  (void)bullet::train_rabbit(trainer, tc);
  CHECK(bullet::load_rabbit_policy(tc.best_path).residual_limit == 55);
  int snapshots = 0;
  for (const auto& f : fs::directory_iterator(tc.snapshot_dir)) {
    ++snapshots;
    CHECK(bullet::load_rabbit_policy(f.path().string()).residual_limit == 55);
  }
  CHECK_MSG(snapshots == 3, snapshots << " snapshots");
  fs::remove_all(dir);
  return minnorm_test::report();
}
