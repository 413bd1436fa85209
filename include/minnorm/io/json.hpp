// A minimal JSON writer (ordered keys) for summary files, and a reader of flat numeric fields
// so tests and tools can check what an app wrote. Non-finite numbers are written as null.
#pragma once

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <memory>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <variant>
#include <vector>

#include "minnorm/io/atomic_file.hpp"
#include "minnorm/io/parse_error.hpp"  // read_text_file

namespace minnorm::io {

class Json {
 public:
  Json& set(const std::string& key, double v) { return put(key, num(v)); }
  Json& set(const std::string& key, int v) { return put(key, std::to_string(v)); }
  Json& set(const std::string& key, long v) { return put(key, std::to_string(v)); }
  Json& set(const std::string& key, long long v) { return put(key, std::to_string(v)); }
  Json& set(const std::string& key, unsigned long v) { return put(key, std::to_string(v)); }
  Json& set(const std::string& key, unsigned long long v) { return put(key, std::to_string(v)); }
  Json& set(const std::string& key, bool v) { return put(key, v ? "true" : "false"); }
  Json& set(const std::string& key, const char* v) { return put(key, quote(v)); }
  Json& set(const std::string& key, const std::string& v) { return put(key, quote(v)); }
  Json& set(const std::string& key, const Json& v) { return put(key, v.dump(1)); }
  Json& set_null(const std::string& key) { return put(key, "null"); }
  Json& set(const std::string& key, const std::vector<double>& v) {
    std::string s = "[";
    for (size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + num(v[i]);
    return put(key, s + "]");
  }
  Json& set(const std::string& key, const std::vector<std::string>& v) {
    std::string s = "[";
    for (size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + quote(v[i]);
    return put(key, s + "]");
  }

  std::string dump(int indent_level = 0) const {
    const std::string pad(2 * (indent_level + 1), ' '), end_pad(2 * indent_level, ' ');
    std::string s = "{\n";
    for (size_t i = 0; i < items_.size(); ++i)
      s += pad + quote(items_[i].first) + ": " + items_[i].second + (i + 1 < items_.size() ? ",\n" : "\n");
    return s + end_pad + "}";
  }

  // Atomically (io/atomic_file.hpp): a WriteError naming the path on any error.
  void write(const std::string& path) const { write_file_atomic(path, dump() + "\n"); }

  static std::string num(double v) {
    if (!std::isfinite(v)) return "null";
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.10g", v);
    return buf;
  }

 private:
  Json& put(const std::string& key, std::string value) {
    for (auto& kv : items_)
      if (kv.first == key) {
        kv.second = std::move(value);
        return *this;
      }
    items_.emplace_back(key, std::move(value));
    return *this;
  }
  static std::string quote(const std::string& s) {
    std::string o = "\"";
    for (char c : s) {
      if (c == '"' || c == '\\')
        o += '\\', o += c;
      else if (c == '\n')
        o += "\\n";
      else
        o += c;
    }
    return o + "\"";
  }
  std::vector<std::pair<std::string, std::string>> items_;
};

// Reads the number after the first occurrence of "key": in a JSON text (nested keys are found by
// their last component, e.g. "steps_walked" in any object: pass "learned.steps_walked" to look
// inside the object "learned" first). Returns nullopt when absent or not a number.
inline std::optional<double> json_number(const std::string& text, const std::string& dotted_key) {
  size_t pos = 0;
  std::string rest = dotted_key;
  while (true) {
    const auto dot = rest.find('.');
    const std::string key = rest.substr(0, dot);
    pos = text.find("\"" + key + "\"", pos);
    if (pos == std::string::npos) return std::nullopt;
    pos += key.size() + 2;
    if (dot == std::string::npos) break;
    rest = rest.substr(dot + 1);
  }
  pos = text.find(':', pos);
  if (pos == std::string::npos) return std::nullopt;
  const char* start = text.c_str() + pos + 1;
  char* end = nullptr;
  const double v = std::strtod(start, &end);
  if (end == start) return std::nullopt;
  return v;
}

}  // namespace minnorm::io
