// Merging summary files on hand-written JSON: the reader (values, escapes, numbers kept as written, and refusals
// naming file and line), flattening, the merged table and its CSV (union of keys, empty cells, quoting), run
// folders named from paths, and the figure's groups, order and left-out runs.
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "check.hpp"
#include "minnorm/io/summary_merge.hpp"

using namespace minnorm::io;
namespace fs = std::filesystem;

static std::string parse_error(const std::string& text) {
  try {
    parse_json(text, "f.json");
  } catch (const ParseError& e) {
    return e.what();
  }
  return "";
}
static bool has(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }
static void write(const fs::path& p, const std::string& text) {
  fs::create_directories(p.parent_path());
  std::ofstream(p) << text;
}
static std::string slurp(const fs::path& p) {
  std::ifstream f(p);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

int main() {
  // Values.
  {
    const JsonValue v = parse_json(
        "\xEF\xBB\xBF{\"a\": 1.50, \"b\": -2e-3, \"s\": \"x\\\"y\\\\z\\n\\u00e9\\ud83d\\ude00\", \"t\": true,"
        " \"f\": false, \"n\": null, \"arr\": [1, 2.5, []], \"o\": {\"k\": 0}}");
    CHECK(v.kind == JsonValue::Kind::object && v.members.size() == 8);
    CHECK(v.find("a")->number == 1.5 && v.find("a")->text == "1.50");  // the text as written
    CHECK(v.find("b")->number == -2e-3 && v.find("b")->text == "-2e-3");
    CHECK(v.find("s")->text == "x\"y\\z\n\xC3\xA9\xF0\x9F\x98\x80");
    CHECK(v.find("t")->boolean && !v.find("f")->boolean && v.find("f")->kind == JsonValue::Kind::boolean);
    CHECK(v.find("n")->kind == JsonValue::Kind::null);
    CHECK(v.find("arr")->items.size() == 3 && v.find("arr")->items[1].number == 2.5);
    CHECK(v.find("o")->find("k")->number == 0 && !v.find("missing"));
    CHECK(parse_json(" [ ] ").items.empty() && parse_json("{}").members.empty());
  }
  // Refusals: file and line, and what is wrong.
  CHECK_MSG(has(parse_error("hello"), "f.json:1: expected a value, found 'h'"), parse_error("hello"));
  CHECK_MSG(has(parse_error("{\n\"a\": 1,\n}"), "f.json:3: expected a key in quotes, found '}'"),
            parse_error("{\n\"a\": 1,\n}"));
  CHECK(has(parse_error("{\"a\": 1, \"a\": 2}"), "key 'a' is given twice"));
  CHECK(has(parse_error("{\"a\": 1"), "expected '}', found the end of the file"));
  CHECK(has(parse_error("{\"a\": \"abc"), "unterminated string"));
  CHECK(has(parse_error("{\"a\": 01}"), "expected '}', found '1'"));
  CHECK(has(parse_error("{\"a\": 1.}"), "malformed number '1.'"));
  CHECK(has(parse_error("{\"a\": -}"), "malformed number"));
  CHECK(has(parse_error("{\"a\": NaN}"), "expected a value, found 'N'"));
  CHECK(has(parse_error("{\"a\": 1e999}"), "number 1e999 is out of range"));
  CHECK(has(parse_error("{\"a\": \"\\ud800\"}"), "unpaired surrogate"));
  CHECK(has(parse_error("{\"a\": \"\\q\"}"), "unknown escape"));
  CHECK(has(parse_error("{\"a\": \"tab\there\"}"), "control character in a string"));
  CHECK(has(parse_error("{} {}"), "unexpected text after the JSON value"));
  CHECK(has(parse_error(""), "f.json:1: expected a value, found the end of the file"));
  CHECK(has(parse_error(std::string(100, '[') + std::string(100, ']')), "nested more than 64 levels deep"));
  CHECK(parse_error(std::string(60, '[') + std::string(60, ']')).empty());

  // A summary's scalar fields: nested objects as a.b, arrays left out; the top level must be an object.
  {
    const std::string text =
        "{\"R\": 0.5, \"q\": [1, 2], \"learned\": {\"steps\": 3, \"deep\": {\"x\": 1}}, \"ok\": true}";
    const RunSummary r = parse_run_summary(text, "s.json", "runs/a");
    CHECK(r.run == "runs/a" && r.fields.size() == 4);
    CHECK(r.fields[0].first == "R" && r.fields[1].first == "learned.steps" && r.fields[2].first == "learned.deep.x");
    CHECK(!r.find("q") && r.find("ok")->boolean);
    CHECK_THROWS(parse_run_summary("[1, 2]", "s.json", "a"));
    CHECK_THROWS(parse_run_summary("{\"a.b\": 1, \"a\": {\"b\": 2}}", "s.json", "a"));
  }

  // Files and folders: a folder's summary.json, a file's folder as the run; a missing file is named.
  const fs::path dir = fs::temp_directory_path() / ("minnorm_summary_merge_test." + std::to_string(::getpid()));
  fs::remove_all(dir);
  write(dir / "s1" / "summary.json", "{\"seed\": 1, \"lambda\": 100, \"R\": 0.25, \"learner\": \"fit\"}\n");
  write(dir / "s2" / "summary.json",
        "{\"seed\": 2, \"lambda\": 10, \"R\": null, \"learner\": \"a, \\\"b\\\"\", \"extra\": false}\n");
  write(dir / "s3" / "summary.json", "{\"seed\": 10, \"lambda\": 1000, \"R\": 0.5}\n");
  write(dir / "s4" / "summary.json", "{\"lambda\": 100, \"R\": 0.75}\n");
  write(dir / "bad" / "summary.json", "{\"seed\": 1,\n\"R\": oops}\n");
  {
    const RunSummary a = read_run_summary((dir / "s1").string() + "/");
    CHECK_MSG(a.run == (dir / "s1").string(), a.run);
    const RunSummary b = read_run_summary((dir / "s1" / "summary.json").string());
    CHECK(b.run == (dir / "s1").string() && b.fields.size() == 4);
    std::string err;
    try {
      read_run_summary((dir / "none").string());
    } catch (const ParseError& e) {
      err = e.what();
    }
    CHECK_MSG(has(err, (dir / "none").string() + ": cannot open file"), err);
    err.clear();
    try {
      read_run_summary((dir / "bad").string());
    } catch (const ParseError& e) {
      err = e.what();
    }
    CHECK_MSG(has(err, (dir / "bad" / "summary.json").string() + ":2: expected a value, found 'o'"), err);
  }

  // The merged table and its CSV: union of the keys in order of first appearance, an absent field empty,
  // null as nan, a string with a comma or quote quoted.
  std::vector<RunSummary> runs;
  for (const char* r : {"s1", "s2", "s3", "s4"}) runs.push_back(read_run_summary((dir / r).string()));
  {
    std::vector<RunSummary> twice = {runs[0], runs[0]};
    CHECK_THROWS(merge_run_summaries(twice));
    CHECK_THROWS(merge_run_summaries({parse_run_summary("{\"run\": 1}", "s.json", "x")}));
  }
  const SummaryTable t = merge_run_summaries(runs);
  CHECK((t.columns == std::vector<std::string>{"seed", "lambda", "R", "learner", "extra"}));
  CHECK(t.has("extra") && !t.has("run") && !t.has("nope"));
  write_summary_csv((dir / "sweep.csv").string(), t);
  const std::string d = dir.string();
  const std::string expected = "run,seed,lambda,R,learner,extra\n" + d + "/s1,1,100,0.25,fit,\n" + d +
                               "/s2,2,10,nan,\"a, \"\"b\"\"\",false\n" + d + "/s3,10,1000,0.5,,\n" + d +
                               "/s4,,100,0.75,,\n";
  CHECK_MSG(slurp(dir / "sweep.csv") == expected, slurp(dir / "sweep.csv"));

  // The figure: groups by seed, the run without a seed last, the run with a null R left out and counted; numeric
  // groups in numeric order (10 after 2); points in the order of x.
  {
    const Figure f = sweep_figure(t, {"lambda", "R", "seed", false, false});
    CHECK(f.panels.size() == 1 && f.title == "R against lambda, by seed");
    const Panel& p = f.panels[0];
    CHECK_MSG(p.title == "3 of 4 runs (the others lack lambda or R)", p.title);
    CHECK(p.series.size() == 3);
    CHECK(p.series[0].label == "seed = 1" && p.series[1].label == "seed = 10" && p.series[2].label == "no seed");
    CHECK(p.series[2].x == std::vector<double>{100} && p.series[2].y == std::vector<double>{0.75});
    const Figure by = sweep_figure(t, {"lambda", "seed", "seed", false, false});
    CHECK(by.panels[0].series.size() == 3 && by.panels[0].series[1].label == "seed = 2" &&
          by.panels[0].series[2].label == "seed = 10");
    const Figure all = sweep_figure(t, {"seed", "lambda", "", true, true});
    CHECK(all.panels[0].series.size() == 1 && all.panels[0].series[0].x == (std::vector<double>{1, 2, 10}));
    CHECK(all.panels[0].series[0].y == (std::vector<double>{100, 10, 1000}));
    CHECK(all.panels[0].xlabel == "seed (log scale)" && all.panels[0].log_x && all.panels[0].log_y);
    const std::string svg = render_svg(all);
    // Log scales: x (seeds 1 to 10) labelled at 1, 2, 5, 10; y as 1e1, 1e1.5, 1e2, ...
    for (const char* label : {">1</", ">2</", ">5</", ">10</", ">1e2</"})
      CHECK_MSG(has(svg, std::string("'sans-serif'") + label), "no tick label " << label);
    CHECK_THROWS(sweep_figure(t, {"lambda", "learner", "", false, false}));  // a string is not a number
    // A long legend label is the value alone, cut to its end.
    SummaryTable paths = merge_run_summaries(
        {parse_run_summary("{\"R\": 1, \"policy\": \"out/sweep/seed1_lambda100/policy.ckpt\"}", "a.json", "a"),
         parse_run_summary("{\"R\": 2, \"policy\": \"short\"}", "b.json", "b")});
    const Figure fp = sweep_figure(paths, {"R", "R", "policy", false, false});
    CHECK_MSG(fp.panels[0].series[0].label == "...mbda100/policy.ckpt", fp.panels[0].series[0].label);
    CHECK(fp.panels[0].series[1].label == "policy = short");
  }
  fs::remove_all(dir);
  return minnorm_test::report();
}
