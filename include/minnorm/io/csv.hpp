// CSV output for results a person wants to look at or plot elsewhere: a header, then rows. The file is
// written atomically (io/atomic_file.hpp): it appears, complete, only at close(); without close() (an
// error on the way) nothing is left behind.
#pragma once

#include <cstdio>
#include <initializer_list>
#include <stdexcept>
#include <string>
#include <vector>

#include "minnorm/io/atomic_file.hpp"

namespace minnorm::io {

class CsvWriter {
 public:
  CsvWriter(const std::string& path, const std::vector<std::string>& header) : f_(path), columns_(header.size()) {
    for (size_t i = 0; i < header.size(); ++i) f_.stream() << (i ? "," : "") << cell(header[i]);
    f_.stream() << "\n";
  }

  // A cell as RFC 4180 writes it: in double quotes (a quote doubled) when it holds a comma, quote or line break.
  static std::string cell(const std::string& s) {
    if (s.find_first_of(",\"\r\n") == std::string::npos) return s;
    std::string o = "\"";
    for (char c : s) o += c == '"' ? std::string("\"\"") : std::string(1, c);
    return o + "\"";
  }

  // A row of text cells (numbers already formatted, strings), each written as cell() does.
  void text_row(const std::vector<std::string>& cells) {
    if (cells.size() != columns_)
      throw std::invalid_argument("CsvWriter: row has " + std::to_string(cells.size()) + " cells, header has " +
                                  std::to_string(columns_));
    for (size_t i = 0; i < cells.size(); ++i) f_.stream() << (i ? "," : "") << cell(cells[i]);
    f_.stream() << "\n";
  }

  void row(const std::vector<double>& values) {
    if (values.size() != columns_)
      throw std::invalid_argument("CsvWriter: row has " + std::to_string(values.size()) + " values, header has " +
                                  std::to_string(columns_));
    char buf[32];
    for (size_t i = 0; i < values.size(); ++i) {
      std::snprintf(buf, sizeof buf, "%.9g", values[i]);
      f_.stream() << (i ? "," : "") << buf;
    }
    f_.stream() << "\n";
  }

  // Checks every row was written and puts the file in place; WriteError (naming the path) otherwise.
  void close() { f_.commit(); }

 private:
  AtomicFile f_;
  size_t columns_;
};

}  // namespace minnorm::io
