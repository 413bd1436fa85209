// Loading a train_rabbit policy as the apps do (io::load_flag_file with load_sac_checkpoint):
// a saved policy loads; one whose weights hold NaN, Inf or 3e38 behind a valid checksum is refused as a usage
// error naming the flag, the record and the entry; so are a directory and /dev/zero, at once.
#include <unistd.h>

#include <cmath>
#include <filesystem>

#include "check.hpp"
#include "minnorm/io/cli.hpp"
#include "minnorm/learn/sac_train.hpp"
#include "minnorm_bullet/rabbit_training.hpp"

using namespace minnorm;
namespace fs = std::filesystem;

static std::string usage_error(const std::string& path) {
  Sac<float> sac(bullet::rabbit_sac_config(0));
  try {
    io::load_flag_file("--policy", [&] { load_sac_checkpoint(path, sac, nullptr); });
  } catch (const io::UsageError& e) {
    return e.what();
  }
  return "";
}
static bool has(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

int main() {
  const fs::path dir = fs::temp_directory_path() / ("minnorm_policy_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string path = (dir / "policy.ckpt").string();
  Sac<float> sac(bullet::rabbit_sac_config(1));
  save_sac_checkpoint(path, sac, nullptr, false);
  CHECK(usage_error(path).empty());
  for (const float bad : {std::nanf(""), HUGE_VALF, 3e38f}) {
    Sac<float> broken(bullet::rabbit_sac_config(1));
    broken.model().actor.net().params()(7) = bad;
    save_sac_checkpoint(path, broken, nullptr, false);
    const std::string e = usage_error(path);
    std::cout << "  error: " << e << "\n";
    CHECK_MSG(
        has(e, "--policy: checkpoint '" + path + "': record 'actor' entry (7, 0) is") && has(e, "finite and within"),
        e);
  }
  CHECK(has(usage_error(dir.string()), "is a directory"));
  if (fs::exists("/dev/zero")) CHECK(has(usage_error("/dev/zero"), "bad magic"));
  fs::remove_all(dir);
  return minnorm_test::report();
}
