// Merging the runs of a sweep: each run's summary.json (read by io/json_reader.hpp) flattened to its scalar fields,
// the runs as one table (a row per run, the run folder first, then the union of the keys) written as CSV, and a
// figure of one field against another with one series per value of a third (apps/merge_summaries.cpp).
#pragma once

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <set>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "minnorm/io/csv.hpp"
#include "minnorm/io/json_reader.hpp"
#include "minnorm/io/svg.hpp"

namespace minnorm::io {

// One run: its folder and its scalar fields, in file order ("a.b" for the member b of an object a; arrays, such as
// a summary's per-joint lists, are left out).
struct RunSummary {
  std::string run;
  std::vector<std::pair<std::string, JsonValue>> fields;

  const JsonValue* find(std::string_view key) const {
    for (const auto& f : fields)
      if (f.first == key) return &f.second;
    return nullptr;
  }
};

// The scalar members of the object `obj` (nested objects flattened with dotted keys), appended to out.
inline void flatten_scalars(const JsonValue& obj, const std::string& prefix,
                            std::vector<std::pair<std::string, JsonValue>>& out) {
  for (const auto& [key, v] : obj.members) {
    if (v.kind == JsonValue::Kind::object)
      flatten_scalars(v, prefix + key + ".", out);
    else if (v.is_scalar())
      out.emplace_back(prefix + key, v);
  }
}

// The run of a summary file parsed from `text`; `source` names it in errors. A top level that is not an object, or
// two members flattening to the same key ("a.b" and {"a": {"b"}}), is a ParseError.
inline RunSummary parse_run_summary(std::string_view text, const std::string& source, std::string run) {
  const JsonValue doc = parse_json(text, source);
  if (doc.kind != JsonValue::Kind::object) throw ParseError(printable(source) + ": not a JSON object");
  RunSummary r{std::move(run), {}};
  flatten_scalars(doc, "", r.fields);
  std::set<std::string> seen;
  for (const auto& f : r.fields)
    if (!seen.insert(f.first).second)
      throw ParseError(printable(source) + ": key '" + shorten(f.first) + "' is given twice");
  return r;
}

// `path` is a run folder holding summary.json, or a summary file (whose folder names the run). ParseError naming
// the file when it is missing, unreadable or not JSON.
inline RunSummary read_run_summary(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  std::string file = path, run;
  if (fs::is_directory(path, ec)) {
    run = path;
    while (run.size() > 1 && run.back() == '/') run.pop_back();
    file = (fs::path(run) / "summary.json").string();
  } else {
    run = fs::path(path).parent_path().string();
    if (run.empty()) run = ".";
  }
  return parse_run_summary(read_text_file(file), file, std::move(run));
}

// The runs as a table: columns are the keys in order of first appearance (the first run's, then keys that only
// later runs have).
struct SummaryTable {
  std::vector<std::string> columns;
  std::vector<RunSummary> runs;

  bool has(std::string_view key) const { return std::find(columns.begin(), columns.end(), key) != columns.end(); }
};

// Merges runs; the same run folder twice, or a key named "run" (the run folder's column), is an invalid_argument.
inline SummaryTable merge_run_summaries(std::vector<RunSummary> runs) {
  SummaryTable t;
  std::set<std::string> folders, keys;
  for (const RunSummary& r : runs) {
    if (!folders.insert(r.run).second) throw std::invalid_argument("run '" + shorten(r.run) + "' is given twice");
    for (const auto& f : r.fields) {
      if (f.first == "run")
        throw std::invalid_argument("run '" + shorten(r.run) + "': a key named 'run' clashes with the run column");
      if (keys.insert(f.first).second) t.columns.push_back(f.first);
    }
  }
  t.runs = std::move(runs);
  return t;
}

// A field as a CSV cell: a number as written in the file, a string as it is (CsvWriter quotes it when needed),
// true / false, null (a summary's non-finite number) as nan, and an absent field as an empty cell.
inline std::string csv_text(const JsonValue* v) {
  if (!v) return "";
  switch (v->kind) {
    case JsonValue::Kind::null:
      return "nan";
    case JsonValue::Kind::boolean:
      return v->boolean ? "true" : "false";
    default:
      return v->text;
  }
}

// The table as CSV at path (atomically): header "run" and the columns, then a row per run.
inline void write_summary_csv(const std::string& path, const SummaryTable& t) {
  std::vector<std::string> header = {"run"};
  header.insert(header.end(), t.columns.begin(), t.columns.end());
  CsvWriter csv(path, header);
  for (const RunSummary& r : t.runs) {
    std::vector<std::string> row = {r.run};
    for (const std::string& c : t.columns) row.push_back(csv_text(r.find(c)));
    csv.text_row(row);
  }
  csv.close();
}

struct SweepFigureSpec {
  std::string x, y, group;  // keys; group may be empty (one series)
  bool log_x = false, log_y = false;
};

// The value of a numeric field for a figure: NaN when absent or null; invalid_argument when it is not a number.
inline double field_number(const RunSummary& r, const std::string& key) {
  const JsonValue* v = r.find(key);
  if (!v || v->kind == JsonValue::Kind::null) return std::nan("");
  if (v->kind != JsonValue::Kind::number)
    throw std::invalid_argument("run '" + shorten(r.run) + "': '" + shorten(key) + "' is not a number");
  return v->number;
}

// y against x, one series (markers joined in the order of x) per value of the group key: numeric groups in
// numeric order, others in text order; runs without the group key form a series of their own. Runs whose x or y
// is absent or null are left out (the panel's title counts those shown).
inline Figure sweep_figure(const SummaryTable& t, const SweepFigureSpec& spec) {
  struct Point {
    double x, y;
  };
  struct Group {
    std::string label, value;
    bool numeric = false, absent = false;
    double number = 0;
    std::vector<Point> points;
  };
  std::vector<Group> groups;
  int shown = 0;
  for (const RunSummary& r : t.runs) {
    const double x = field_number(r, spec.x), y = field_number(r, spec.y);
    if (!std::isfinite(x) || !std::isfinite(y)) continue;
    ++shown;
    Group g;
    if (!spec.group.empty()) {
      const JsonValue* v = r.find(spec.group);
      g.absent = !v;
      g.numeric = v && v->kind == JsonValue::Kind::number;
      g.number = g.numeric ? v->number : 0;
      g.value = v ? csv_text(v) : "";
      g.label = v ? spec.group + " = " + g.value : "no " + spec.group;
    }
    auto it = std::find_if(groups.begin(), groups.end(), [&](const Group& o) { return o.label == g.label; });
    if (it == groups.end()) it = groups.insert(groups.end(), g);
    it->points.push_back({x, y});
  }
  std::stable_sort(groups.begin(), groups.end(), [](const Group& a, const Group& b) {
    if (a.absent != b.absent) return b.absent;  // the runs without the key last
    if (a.numeric != b.numeric) return a.numeric;
    return a.numeric ? a.number < b.number : a.label < b.label;
  });
  Panel p;
  p.xlabel = spec.x + (spec.log_x ? " (log scale)" : "");
  p.ylabel = spec.y + (spec.log_y ? " (log scale)" : "");
  p.log_x = spec.log_x, p.log_y = spec.log_y;
  p.title = std::to_string(shown) + " of " + std::to_string(t.runs.size()) + " runs" +
            (shown < static_cast<int>(t.runs.size()) ? " (the others lack " + spec.x + " or " + spec.y + ")" : "");
  for (Group& g : groups) {
    std::stable_sort(g.points.begin(), g.points.end(), [](const Point& a, const Point& b) { return a.x < b.x; });
    Series s;
    // The legend has about 130 px beside the plot (22 characters): a longer "key = value" is the value alone (the
    // title names the key), cut to its end (where paths differ).
    s.label = g.label;
    if (s.label.size() > 22) {
      s.label = g.value.size() > 22 ? "..." + g.value.substr(g.value.size() - 19) : g.value;
    }
    s.markers = true;
    for (const Point& q : g.points) s.x.push_back(q.x), s.y.push_back(q.y);
    p.series.push_back(std::move(s));
  }
  Figure fig;
  fig.title = spec.y + " against " + spec.x + (spec.group.empty() ? "" : ", by " + spec.group);
  // Room for the legend's rows (16 px each) beside the plot.
  fig.panel_height = std::max(320.0, 100.0 + 16.0 * static_cast<double>(p.series.size()));
  fig.panels.push_back(std::move(p));
  return fig;
}

}  // namespace minnorm::io
