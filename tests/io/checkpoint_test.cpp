// Checkpoints: records round-trip bit for bit; truncated, corrupt, foreign and mismatched files fail
// with a message naming the problem; the reader reads no more than the header's size (a directory,
// /dev/zero, a huge size are refused at once); NaN, Inf and absurd (3e38) entries behind a valid checksum
// are refused naming record and entry; version 1 files still load; SAC training resumed from a checkpoint
// (learner, replay, and generator) continues exactly as the uninterrupted run.
#include <unistd.h>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>

#include "check.hpp"
#include "minnorm/learn/sac_train.hpp"
#include "minnorm/systems/pendulum_swingup.hpp"

using namespace minnorm;
namespace fs = std::filesystem;

static std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const io::CheckpointError& e) {
    return e.what();
  }
  return "";
}
static std::string slurp(const std::string& p) {
  std::ifstream f(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(f), {});
}
static void dump(const std::string& p, const std::string& s) {
  std::ofstream f(p, std::ios::binary);
  f << s;
}
static bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }
static std::uint64_t fnv1a(const std::string& s) {
  std::uint64_t h = 0xcbf29ce484222325ull;
  for (unsigned char c : s) h = (h ^ c) * 0x100000001b3ull;
  return h;
}
// A file with a valid checksum over `body` (magic, version, ... without the checksum).
static std::string with_checksum(std::string body) {
  const std::uint64_t h = fnv1a(body);
  body.append(reinterpret_cast<const char*>(&h), 8);
  return body;
}

static SacConfig config() {
  SacConfig c;
  c.obs_dim = 3, c.act_dim = 1, c.hidden = {16, 16}, c.batch_size = 32, c.warmup_steps = 100;
  c.replay_capacity = 2000, c.seed = 5;
  return c;
}

int main() {
  const fs::path dir = fs::temp_directory_path() / ("minnorm_ckpt_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string path = (dir / "a.ckpt").string();

  // Round trip of every record kind.
  Eigen::MatrixXf m = Eigen::MatrixXf::Random(3, 4);
  Eigen::VectorXd v = Eigen::VectorXd::Random(5);
  {
    io::CheckpointWriter w;
    w.matrix("m", m);
    w.matrix("v", v);
    w.integer("n", -42);
    w.text("t", "hello");
    w.save(path);
  }
  {
    io::CheckpointReader r(path);
    Eigen::MatrixXf m2(3, 4);
    Eigen::VectorXd v2(5);
    // next_is looks at the next record's name without reading it (not a prefix, not a later record).
    CHECK(r.next_is("m") && !r.next_is("v") && !r.next_is("") && !r.next_is("mm"));
    r.matrix("m", m2);
    CHECK(r.next_is("v") && !r.next_is("m"));
    r.matrix("v", v2);
    CHECK(m2 == m && v2 == v);
    CHECK(r.integer("n") == -42 && r.text("t") == "hello" && r.at_end());
    CHECK(!r.next_is("t"));  // at the end
  }
  const std::string good = slurp(path);
  // Truncated, corrupt, foreign, missing.
  dump(path, good.substr(0, good.size() - 9));
  CHECK(contains(error_of([&] { io::CheckpointReader r(path); }), "truncated"));
  dump(path, good + "x");
  CHECK(contains(error_of([&] { io::CheckpointReader r(path); }), "longer than"));
  dump(path, good.substr(0, 10));
  CHECK(contains(error_of([&] { io::CheckpointReader r(path); }), "too short"));
  std::string bad = good;
  bad[40] ^= 0x10;
  dump(path, bad);
  CHECK(contains(error_of([&] { io::CheckpointReader r(path); }), "corrupt"));
  dump(path, "PK\x03\x04 this is a zip file, not a checkpoint at all");
  CHECK(contains(error_of([&] { io::CheckpointReader r(path); }), "bad magic"));
  CHECK(contains(error_of([&] { io::CheckpointReader r((dir / "missing").string()); }), "cannot open"));
  // Bounded reads: a directory, an endless device, a header claiming 1 EB; each fails at once.
  CHECK_MSG(contains(error_of([&] { io::CheckpointReader r(dir.string()); }), "is a directory"),
            error_of([&] { io::CheckpointReader r(dir.string()); }));
  if (fs::exists("/dev/zero")) CHECK(contains(error_of([&] { io::CheckpointReader r("/dev/zero"); }), "bad magic"));
  {
    std::string huge = good;
    const std::uint64_t eb = std::uint64_t{1} << 60;
    std::memcpy(huge.data() + 12, &eb, 8);
    dump(path, huge);
    const std::string e = error_of([&] { io::CheckpointReader r(path); });
    CHECK_MSG(contains(e, "header gives a size of 1152921504606846976 bytes"), e);
  }
  // NaN, Inf and 3e38 (float) or 1e300 (double) entries with a valid checksum: refused, naming record and entry.
  for (const double bad : {std::nan(""), HUGE_VAL, -HUGE_VAL, 3e38, 1e300}) {
    io::CheckpointWriter w;
    Eigen::MatrixXf f = Eigen::MatrixXf::Ones(3, 2);
    Eigen::MatrixXd d = Eigen::MatrixXd::Ones(2, 2);
    if (bad == 1e300)
      d(1, 0) = bad;
    else
      f(2, 1) = static_cast<float>(bad);
    w.matrix("weights", f);
    w.matrix("moments", d);
    w.save(path);
    io::CheckpointReader r(path);  // the checksum is fine
    Eigen::MatrixXf f2(3, 2);
    Eigen::MatrixXd d2(2, 2);
    const std::string e = error_of([&] {
      r.matrix("weights", f2);
      r.matrix("moments", d2);
    });
    CHECK_MSG(
        contains(e, bad == 1e300 ? "record 'moments' entry (1, 0) is 1e+300" : "record 'weights' entry (2, 1) is") &&
            contains(e, "finite and within +-1e+18"),
        bad << ": '" << e << "'");
  }
  // A shape in a record's header larger than the file is refused before any allocation.
  {
    std::string body(good.substr(0, 20));
    const std::string name = "m";
    const std::uint32_t len = 1;
    const std::uint8_t kind = 1;
    const std::uint64_t rows = std::uint64_t{1} << 40, cols = std::uint64_t{1} << 20;
    body.append(reinterpret_cast<const char*>(&len), 4).append(name).append(reinterpret_cast<const char*>(&kind), 1);
    body.append(reinterpret_cast<const char*>(&rows), 8).append(reinterpret_cast<const char*>(&cols), 8);
    const std::uint64_t total = body.size() + 8;
    std::memcpy(body.data() + 12, &total, 8);
    dump(path, with_checksum(body));
    io::CheckpointReader r(path);
    Eigen::MatrixXf x;
    CHECK(contains(error_of([&] { r.matrix("m", x, true); }), "ends inside record 'm'"));
  }
  // Version 1 (no size in the header) still loads.
  {
    std::string v1 = good.substr(0, 8);
    const std::uint32_t one = 1;
    v1.append(reinterpret_cast<const char*>(&one), 4).append(good.substr(20, good.size() - 28));
    dump(path, with_checksum(v1));
    io::CheckpointReader r(path);
    Eigen::MatrixXf m2(3, 4);
    r.matrix("m", m2);
    CHECK(m2 == m);
  }
  // Wrong shape, wrong name, wrong scalar type: each says what it expected.
  dump(path, good);
  {
    io::CheckpointReader r(path);
    Eigen::MatrixXf m3(4, 3);
    const std::string e = error_of([&] { r.matrix("m", m3); });
    CHECK_MSG(contains(e, "3x4") && contains(e, "expected 4x3"), e);
  }
  {
    io::CheckpointReader r(path);
    Eigen::MatrixXf m3(3, 4);
    CHECK(contains(error_of([&] { r.matrix("weights", m3); }), "expected record 'weights', found 'm'"));
  }
  {
    io::CheckpointReader r(path);
    Eigen::MatrixXd m3(3, 4);
    CHECK(contains(error_of([&] { r.matrix("m", m3); }), "float vs double"));
  }

  // SAC resume: 1000 steps straight vs 600 (3 episodes), save, load into a fresh learner, 400 more.
  PendulumSwingup env;
  Sac<float> straight(config());
  Rng rng_a(11);
  train_sac(straight, env, 1000, rng_a);

  Sac<float> first(config());
  Rng rng_b(11);
  train_sac(first, env, 600, rng_b);
  const std::string ck = (dir / "sac.ckpt").string();
  save_sac_checkpoint(ck, first, &rng_b, true);
  Sac<float> resumed(config());
  Rng rng_c(999);
  load_sac_checkpoint(ck, resumed, &rng_c);
  CHECK(resumed.actor().net().params() == first.actor().net().params());
  CHECK(resumed.env_steps() == 600 && resumed.replay().size() == 600 && resumed.updates() == first.updates());
  train_sac(resumed, env, 400, rng_c);
  CHECK(resumed.actor().net().params() == straight.actor().net().params());
  CHECK(resumed.q1().params() == straight.q1().params() && resumed.q2().params() == straight.q2().params());
  CHECK(resumed.q1_target().params() == straight.q1_target().params());
  CHECK(resumed.log_alpha() == straight.log_alpha() && resumed.updates() == straight.updates());
  CHECK(rng_c() == rng_a());

  // Mid-episode too: the cursor is saved, and Pendulum's state is restored by the caller here.
  {
    Sac<float> s1(config()), s2(config());
    PendulumSwingup e1, e2;
    Rng r1(3), r2(3);
    train_sac(s1, e1, 750, r1);
    train_sac(s2, e2, 650, r2);
    save_sac_checkpoint(ck, s2, &r2, true);
    Sac<float> s3(config());
    Rng r3;
    load_sac_checkpoint(ck, s3, &r3);
    PendulumSwingup e3 = e2;  // the environment's own state
    train_sac(s3, e3, 100, r3);
    CHECK(s3.actor().net().params() == s1.actor().net().params());
  }

  // Without replay contents: the buffer comes back empty; everything else is the same.
  save_sac_checkpoint(ck, first, &rng_b, false);
  {
    Sac<float> s(config());
    load_sac_checkpoint(ck, s, nullptr);
    CHECK(s.replay().size() == 0 && s.actor().net().params() == first.actor().net().params());
  }
  // A learner of another shape refuses the file, naming the record.
  {
    SacConfig other = config();
    other.hidden = {16, 8};
    Sac<float> s(other);
    const std::string e = error_of([&] { load_sac_checkpoint(ck, s, nullptr); });
    CHECK_MSG(contains(e, "record 'actor'") && contains(e, "different configuration"), e);
    Sac<double> sd(config());
    CHECK(contains(error_of([&] { load_sac_checkpoint(ck, sd, nullptr); }), "float vs double"));
  }
  // A truncated SAC checkpoint fails cleanly.
  const std::string sac_bytes = slurp(ck);
  dump(ck, sac_bytes.substr(0, sac_bytes.size() / 2));
  {
    Sac<float> s(config());
    CHECK(contains(error_of([&] { load_sac_checkpoint(ck, s, nullptr); }), "truncated"));
  }
  fs::remove_all(dir);
  return minnorm_test::report();
}
