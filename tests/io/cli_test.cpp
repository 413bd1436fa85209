// The apps' flag parser: defaults, values, ranges, choices, unknown flags and --help.
#include "check.hpp"
#include "minnorm/io/cli.hpp"
#include "minnorm/io/json.hpp"

using namespace minnorm::io;

static bool parse(Cli& cli, std::vector<std::string> args) {
  std::vector<char*> argv{const_cast<char*>("prog")};
  for (auto& a : args) argv.push_back(a.data());
  return cli.parse(static_cast<int>(argv.size()), argv.data());
}

int main() {
  int epochs = 10;
  double lambda = 1.5;
  std::string learner = "pg";
  bool quiet = false;
  auto make = [&] {
    Cli cli("prog", "test");
    cli.add("epochs", epochs, "epochs", 1, 100).add("lambda", lambda, "lambda", 0.0, 1e9);
    cli.add("learner", learner, "learner", {"pg", "ars"}).add_switch("quiet", quiet, "quiet");
    return cli;
  };
  {
    Cli cli = make();
    CHECK(parse(cli, {"--epochs", "20", "--lambda=3.5", "--learner", "ars", "--quiet"}));
    CHECK(epochs == 20 && lambda == 3.5 && learner == "ars" && quiet);
  }
  Cli cli = make();
  CHECK_THROWS(parse(cli, {"--bogus", "1"}));
  CHECK_THROWS(parse(cli, {"--epochs", "abc"}));
  CHECK_THROWS(parse(cli, {"--epochs", "1000"}));
  CHECK_THROWS(parse(cli, {"--epochs", "2.5"}));
  CHECK_THROWS(parse(cli, {"--lambda", "nan"}));
  CHECK_THROWS(parse(cli, {"--learner", "sgd"}));
  CHECK_THROWS(parse(cli, {"--epochs"}));
  CHECK_THROWS(parse(cli, {"positional"}));
  CHECK_THROWS(prepare_out_dir("/proc/minnorm_cannot_write_here"));
  CHECK(!parse(cli, {"--help"}));
  Json j;
  j.set("a", 1.5).set("b", 2).set("name", "x");
  CHECK(json_number(j.dump(), "a").value_or(0) == 1.5);
  CHECK(json_number(j.dump(), "b").value_or(0) == 2);
  CHECK(!json_number(j.dump(), "c").has_value());
  return minnorm_test::report();
}
