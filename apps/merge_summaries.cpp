// merge_summaries: the summary.json files of a sweep's runs (run folders, or the files themselves) merged into one
// CSV (a row per run) and, with --x and --y, a figure of one field against another, grouped by a third
// (io/summary_merge.hpp; docs/sweeps.md).
#include <cstdio>
#include <string>
#include <vector>

#include "minnorm/io/cli.hpp"
#include "minnorm/io/summary_merge.hpp"

int main(int argc, char** argv) {
  using namespace minnorm;
  return io::run_app("merge_summaries", [&] {
    std::vector<std::string> runs;
    std::string out = "out/sweep", x, y, group;
    bool log_x = false, log_y = false, quiet = false;
    io::Cli cli("merge_summaries",
                "Merge the summary.json files of several runs into <out>/sweep.csv: one row per run, the run folder\n"
                "first, then every scalar field any run has (nested objects as a.b; arrays left out; an absent field\n"
                "is an empty cell, a null one nan). With --x and --y, also <out>/sweep.svg: y against x, one series\n"
                "per value of --group. Example: merge_summaries --x lambda --y R_total --group seed out/sweep/*/");
    cli.add_positional("RUN", runs, "run folders holding summary.json, or summary.json files")
        .add("x", x, "key of the figure's x axis (a number in the summaries)")
        .add("y", y, "key of the figure's y axis (a number in the summaries)")
        .add("group", group, "key whose values make the figure's series (any scalar)")
        .add_switch("log-x", log_x, "log scale on the x axis")
        .add_switch("log-y", log_y, "log scale on the y axis")
        .add("out", out, "output directory")
        .add_switch("quiet", quiet, "no summary line on stdout");
    if (!cli.parse(argc, argv)) return 0;
    if (runs.empty()) throw io::UsageError("no run folders or summary files given (see --help)");
    if (x.empty() != y.empty()) throw io::UsageError(x.empty() ? "--y needs --x" : "--x needs --y");
    for (const char* flag : {"group", "log-x", "log-y"})
      if (cli.given(flag) && x.empty()) throw io::UsageError(std::string("--") + flag + " needs --x and --y");

    std::vector<io::RunSummary> summaries;
    for (const std::string& r : runs) summaries.push_back(io::read_run_summary(r));
    const io::SummaryTable table = io::merge_run_summaries(std::move(summaries));
    const int n = static_cast<int>(table.runs.size());
    for (const auto& [flag, key] : {std::pair{"x", x}, std::pair{"y", y}, std::pair{"group", group}})
      if (!key.empty() && !table.has(key))
        throw io::UsageError("--" + std::string(flag) + ": no summary of the " + std::to_string(n) + " runs has '" +
                             io::shorten(key) + "'");
    io::Figure fig;
    if (!x.empty()) fig = io::sweep_figure(table, {x, y, group, log_x, log_y});  // before any file is written

    io::OutputSet outputs(io::prepare_out_dir(out));
    io::write_summary_csv(outputs.path("sweep.csv"), table);
    if (!x.empty()) io::write_svg(outputs.path("sweep.svg"), fig);
    outputs.publish();
    if (!quiet)
      std::printf("%d runs, %zu columns: %s%s\n", n, table.columns.size() + 1, outputs.final_path("sweep.csv").c_str(),
                  x.empty() ? "" : (", " + outputs.final_path("sweep.svg")).c_str());
    return 0;
  });
}
