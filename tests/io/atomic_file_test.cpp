// Atomic output files (io/atomic_file.hpp) and the writers on them: a file appears complete or not at all,
// an old file survives a failed or abandoned write, no temporary file is left, write errors (/dev/full)
// throw WriteError naming the path and leave the device in place; OutputSet publishes a run's files
// together and clears the staging folders of killed runs. JSON, CSV, SVG and checkpoints all go this way.
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <functional>

#include "check.hpp"
#include "minnorm/io/atomic_file.hpp"
#include "minnorm/io/checkpoint.hpp"
#include "minnorm/io/csv.hpp"
#include "minnorm/io/heatmap_svg.hpp"
#include "minnorm/io/json.hpp"
#include "minnorm/io/svg.hpp"

using namespace minnorm::io;
namespace fs = std::filesystem;

static std::string slurp(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(f), {});
}
static void dump(const fs::path& p, const std::string& s) { std::ofstream(p, std::ios::binary) << s; }
// The WriteError's message of f ("" if none; "other" for another exception type).
static std::string write_error(const std::function<void()>& f) {
  try {
    f();
  } catch (const WriteError& e) {
    return e.what();
  } catch (const std::exception&) {
    return "other";
  }
  return "";
}
static bool has(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }
static int entries(const fs::path& dir) {
  int n = 0;
  for (const auto& e : fs::directory_iterator(dir)) n += e.exists();
  return n;
}

int main() {
  const fs::path dir = fs::temp_directory_path() / ("minnorm_atomic_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path a = dir / "a.txt";

  // Complete, replacing the old file, nothing else left in the folder.
  dump(a, "old");
  write_file_atomic(a.string(), "new contents\n");
  CHECK(slurp(a) == "new contents\n" && entries(dir) == 1);
  // Abandoned (an exception before commit): the old file stays, the temporary file is gone.
  try {
    AtomicFile f(a.string());
    f.stream() << "half";
    CHECK(fs::exists(temp_path_for(a.string())));
    throw std::runtime_error("interrupted");
  } catch (const std::runtime_error&) {
  }
  CHECK(slurp(a) == "new contents\n" && entries(dir) == 1);
  // A directory, a missing folder: WriteError naming the path.
  CHECK(has(write_error([&] { write_file_atomic(dir.string(), "x"); }), "cannot write '" + dir.string() + "'"));
  const std::string missing = (dir / "no" / "such" / "x.json").string();
  CHECK(has(write_error([&] { write_file_atomic(missing, "x"); }), "cannot write '" + missing + "'"));

  // Write errors: each writer reports the full device, and /dev/full stays a device (never renamed over).
  if (fs::exists("/dev/full")) {
    const std::string full = "/dev/full";
    const std::string big(1 << 20, 'x');
    CHECK(has(write_error([&] { write_file_atomic(full, "x"); }), "cannot write '/dev/full'"));
    CHECK(has(write_error([&] { write_file_atomic(full, big); }), "cannot write '/dev/full'"));
    CHECK(has(write_error([&] { Json().set("a", 1.0).write(full); }), "cannot write '/dev/full'"));
    CHECK(has(write_error([&] {
                CsvWriter c(full, {"a", "b"});
                c.row({1, 2});
                c.close();
              }),
              "cannot write '/dev/full'"));
    Figure fig;
    fig.panels.push_back({"p", "x", "y", {{"s", {0, 1}, {0, 1}}}});
    CHECK(has(write_error([&] { write_svg(full, fig); }), "cannot write '/dev/full'"));
    CHECK(has(write_error([&] { SvgCanvas(10, 10).write(full); }), "cannot write '/dev/full'"));
    Heatmap h;
    h.row_labels = {"r"}, h.col_labels = {"c"}, h.panels = {{"p", {{0.5}}}};
    CHECK(has(write_error([&] { write_heatmap_svg(full, h); }), "cannot write '/dev/full'"));
    CHECK(has(write_error([&] {
                CheckpointWriter w;
                w.integer("n", 1);
                w.save(full);
              }),
              "cannot write '/dev/full'"));
    CHECK(fs::is_character_file("/dev/full"));
    // Other devices are written in place too.
    write_file_atomic("/dev/null", "x");
    CHECK(fs::is_character_file("/dev/null"));
  }

  // CSV: the file appears at close(), complete; a writer dropped by an exception leaves the old one.
  const fs::path csv = dir / "c.csv";
  dump(csv, "old");
  {
    CsvWriter c(csv.string(), {"a", "b"});
    c.row({1, 2});
    CHECK(slurp(csv) == "old");
    c.close();
  }
  CHECK(slurp(csv) == "a,b\n1,2\n");
  try {
    CsvWriter c(csv.string(), {"x"});
    c.row({3});
    c.row({4, 5});  // throws: wrong width
  } catch (const std::invalid_argument&) {
  }
  CHECK(slurp(csv) == "a,b\n1,2\n" && entries(dir) == 2);

  // OutputSet: nothing changes in the folder until publish(); without publish, nothing at all.
  const fs::path out = dir / "run";
  fs::create_directories(out);
  dump(out / "summary.json", "old summary");
  dump(out / "curve.csv", "old curve");
  {
    OutputSet set(out);
    write_file_atomic(set.path("summary.json"), "new summary");
    write_file_atomic(set.path("curve.csv"), "new curve");
    CHECK(slurp(out / "summary.json") == "old summary" && slurp(out / "curve.csv") == "old curve");
  }  // abandoned
  CHECK(slurp(out / "summary.json") == "old summary" && slurp(out / "curve.csv") == "old curve");
  CHECK(entries(out) == 2);  // the staging folder is gone
  {
    OutputSet set(out);
    write_file_atomic(set.path("summary.json"), "new summary");
    write_file_atomic(set.path("curve.csv"), "new curve");
    (void)set.path("never_written.svg");  // staged but not written: skipped
    CHECK(set.final_path("curve.csv") == (out / "curve.csv").string());
    set.publish();
  }
  CHECK(slurp(out / "summary.json") == "new summary" && slurp(out / "curve.csv") == "new curve");
  CHECK(entries(out) == 2);
  // A killed run's staging folder (no such process) is removed by the next run; a live one's is kept.
  fs::create_directories(out / ".staging.999999999");
  fs::create_directories(out / ".staging.1");
  { OutputSet set(out); }
  CHECK(!fs::exists(out / ".staging.999999999") && fs::exists(out / ".staging.1"));
  fs::remove_all(out / ".staging.1");
  // An AtomicFile's temporary of a dead process is removed too; a live one's (pid 1) is kept.
  dump(out / "curve.csv.tmp.999999999", "half");
  dump(out / "curve.csv.tmp.1", "live");
  { OutputSet set(out); }
  CHECK(!fs::exists(out / "curve.csv.tmp.999999999") && fs::exists(out / "curve.csv.tmp.1"));
  fs::remove(out / "curve.csv.tmp.1");
  // A destination that cannot take its file is found before any file moves: the old files stay.
  fs::create_directories(out / "plot.svg");
  try {
    OutputSet set(out);
    write_file_atomic(set.path("summary.json"), "newer summary");
    write_file_atomic(set.path("plot.svg"), "svg");
    set.publish();
    CHECK(false);
  } catch (const WriteError& e) {
    CHECK(std::string(e.what()).find((out / "plot.svg").string() + "': is a directory") != std::string::npos);
  }
  CHECK(slurp(out / "summary.json") == "new summary" && entries(out) == 3);
  fs::remove(out / "plot.svg");
  // Names with folders are staged and published there.
  {
    OutputSet set(out);
    write_file_atomic(set.path("figures/a.svg"), "a");
    (void)set.path("figures/a.svg");  // asked for twice: published once
    set.publish();
  }
  CHECK(slurp(out / "figures" / "a.svg") == "a" && entries(out) == 3);
  fs::remove_all(out / "figures");
  // A run killed during publish (its marker lists the files; one was moved, one is still staged): the next
  // OutputSet in the folder finishes that publish, so both appear, and removes the marker and staging folder.
  fs::create_directories(out / ".staging.999999999");
  dump(out / ".staging.999999999" / "curve.csv", "killed curve");
  dump(out / "summary.json", "killed summary");
  dump(out / ".publishing.999999999", "summary.json\ncurve.csv\n");
  { OutputSet set(out); }
  CHECK(slurp(out / "summary.json") == "killed summary" && slurp(out / "curve.csv") == "killed curve");
  CHECK(entries(out) == 2);

  fs::remove_all(dir);
  return minnorm_test::report();
}
