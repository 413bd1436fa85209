// The apps' flag parser: defaults, values, ranges, choices, unknown flags and --help; a flag given twice
// and a flag where a value belongs are refused; list flags parse strictly, with ranges and no duplicates;
// long tokens are cut in messages; --json's folder is created and checked before any work; run_app
// names the program without its folder and maps bad files to 2, write errors to 1; positional arguments are
// collected in order when asked for (refused otherwise).
#include <unistd.h>

#include <filesystem>
#include <sstream>

#include "check.hpp"
#include "minnorm/io/cli.hpp"
#include "minnorm/io/json.hpp"

using namespace minnorm::io;

static bool parse(Cli& cli, std::vector<std::string> args) {
  std::vector<char*> argv{const_cast<char*>("prog")};
  for (auto& a : args) argv.push_back(a.data());
  return cli.parse(static_cast<int>(argv.size()), argv.data());
}
// The UsageError's message of parsing args with a fresh parser from make ("" if none).
template <class Make>
static std::string usage_error(Make make, std::vector<std::string> args) {
  Cli cli = make();
  try {
    parse(cli, std::move(args));
  } catch (const UsageError& e) {
    return e.what();
  }
  return "";
}
static bool has(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }
// run_app's exit code and its stderr.
static std::pair<int, std::string> run(const char* program, const std::function<int()>& body) {
  std::ostringstream err;
  std::streambuf* old = std::cerr.rdbuf(err.rdbuf());
  const int rc = run_app(program, body);
  std::cerr.rdbuf(old);
  return {rc, err.str()};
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

  // A flag given twice is refused, with either spelling; so is a flag where a value belongs.
  CHECK_MSG(has(usage_error(make, {"--epochs", "2", "--epochs", "3"}), "--epochs is given more than once"),
            usage_error(make, {"--epochs", "2", "--epochs", "3"}));
  CHECK(has(usage_error(make, {"--lambda=1", "--lambda", "2"}), "more than once"));
  CHECK(has(usage_error(make, {"--quiet", "--quiet"}), "more than once"));
  CHECK_MSG(has(usage_error(make, {"--learner", "--quiet"}), "--learner needs a value, got the flag '--quiet'"),
            usage_error(make, {"--learner", "--quiet"}));
  CHECK(has(usage_error(make, {"--lambda", "-1e-3"}), "out of range"));  // a negative number is a value

  // Long tokens are cut in messages: 60 characters and the size.
  const std::string huge(1'000'000, '7');
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"--epochs", huge + "x"}, {"--" + huge}, {huge}, {"--learner", huge}}) {
    const std::string e = usage_error(make, args);
    CHECK_MSG(e.size() < 200 && has(e, std::string(60, '7') + "... (100000"), e.substr(0, 300));
  }

  // List flags: the strict number parser of single flags, with a range per entry and no entry twice.
  std::vector<double> levels = {3e-4, 1e-3};
  std::vector<std::string> names = {"fit", "pg"};
  auto make_lists = [&] {
    Cli c("prog", "test");
    c.add_list("levels", levels, "levels", 1e-9, 1.0).add_list("names", names, "names", {"fit", "pg", "ars"});
    return c;
  };
  {
    Cli c = make_lists();
    CHECK(parse(c, {"--levels", "0.5,1e-3,1", "--names", "ars,fit"}));
    CHECK(levels == (std::vector<double>{0.5, 1e-3, 1.0}) && names == (std::vector<std::string>{"ars", "fit"}));
    Cli c2 = make_lists();
    CHECK(parse(c2, {"--levels", ""}) && levels.empty());
  }
  for (const char* bad : {"1e308", "0x10", " 1e-3", "1e-3 ", "+0.1", "nan", "inf", "0", "0.1,,0.2", "0.1,", ",0.1",
                          "abc", "1e-3,0.001"}) {
    const std::string e = usage_error(make_lists, {"--levels", bad});
    CHECK_MSG(has(e, "--levels: "), "'" << bad << "' gave '" << e << "'");
  }
  CHECK(has(usage_error(make_lists, {"--levels", "1e308"}), "out of range [1e-09, 1]"));
  CHECK(has(usage_error(make_lists, {"--levels", "1e-3,0.001"}), "listed twice"));
  CHECK(has(usage_error(make_lists, {"--names", "fit,fit"}), "'fit' is listed twice"));
  CHECK(has(usage_error(make_lists, {"--names", "fit,sgd"}), "'sgd' is not one of the allowed values"));
  CHECK(has(usage_error(make_lists, {"--names", ""}), "empty list"));

  // --json FILE: its folder is created; a folder that cannot hold it, or a directory, is refused at once.
  namespace fs = std::filesystem;
  const fs::path tmp = fs::temp_directory_path() / ("minnorm_cli_" + std::to_string(::getpid()));
  fs::remove_all(tmp);
  prepare_out_file((tmp / "a" / "b" / "x.json").string(), "json");
  CHECK(fs::is_directory(tmp / "a" / "b") && !fs::exists(tmp / "a" / "b" / "x.json"));
  CHECK(fs::is_empty(tmp / "a" / "b"));  // the write probe is gone
  CHECK_THROWS(prepare_out_file("/proc/minnorm_no_such_file", "json"));
  CHECK_THROWS(prepare_out_file(tmp.string(), "json"));
  fs::remove_all(tmp);

  // run_app: the program's name without its folder; bad input files exit 2, write errors 1.
  {
    const auto [rc, err] = run("/some/build/dir/prog", []() -> int { throw UsageError("bad flag"); });
    CHECK_MSG(rc == 2 && err == "prog: error: bad flag\n", rc << " '" << err << "'");
  }
  {
    const auto [rc, err] = run("prog", []() -> int { throw ParseError("m.urdf:3: link 'x': bad"); });
    CHECK_MSG(rc == 2 && has(err, "m.urdf:3: link 'x': bad"), rc << " '" << err << "'");
  }
  {
    const auto [rc, err] = run("prog", []() -> int { throw WriteError("cannot write 'out/x.json': disk full"); });
    CHECK_MSG(rc == 1 && has(err, "cannot write 'out/x.json'"), rc << " '" << err << "'");
  }
  Json j;
  j.set("a", 1.5).set("b", 2).set("name", "x");
  CHECK(json_number(j.dump(), "a").value_or(0) == 1.5);
  CHECK(json_number(j.dump(), "b").value_or(0) == 2);
  CHECK(!json_number(j.dump(), "c").has_value());
  {
    std::vector<std::string> files;
    std::string x;
    Cli pos("prog", "test");
    pos.add_positional("RUN", files, "runs").add("x", x, "key");
    CHECK(parse(pos, {"a", "--x", "lambda", "b/summary.json", "c"}));
    CHECK((files == std::vector<std::string>{"a", "b/summary.json", "c"}) && x == "lambda");
    std::ostringstream help;
    pos.print_help(help);
    CHECK_MSG(has(help.str(), "usage: prog [flags] RUN...\n") && has(help.str(), "  RUN...                    runs"),
              help.str());
    CHECK_MSG(has(help.str(), "key (default: none)\n"), help.str());  // an empty default is named, not left blank
    CHECK(has(usage_error([] { return Cli("prog", "test"); }, {"a"}), "unexpected argument 'a'"));
    CHECK(has(usage_error([&] { return Cli("prog", "test").add_positional("RUN", files, "runs"); }, {""}),
              "empty RUN argument"));
  }
  return minnorm_test::report();
}
