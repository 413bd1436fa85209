// CSV output for results a person wants to look at or plot elsewhere: a header, then rows.
#pragma once

#include <cstdio>
#include <fstream>
#include <initializer_list>
#include <stdexcept>
#include <string>
#include <vector>

namespace minnorm::io {

class CsvWriter {
 public:
  CsvWriter(const std::string& path, const std::vector<std::string>& header) : f_(path), columns_(header.size()) {
    if (!f_) throw std::runtime_error("cannot write '" + path + "'");
    for (size_t i = 0; i < header.size(); ++i) f_ << (i ? "," : "") << header[i];
    f_ << "\n";
  }

  void row(const std::vector<double>& values) {
    if (values.size() != columns_)
      throw std::invalid_argument("CsvWriter: row has " + std::to_string(values.size()) + " values, header has " +
                                  std::to_string(columns_));
    char buf[32];
    for (size_t i = 0; i < values.size(); ++i) {
      std::snprintf(buf, sizeof buf, "%.9g", values[i]);
      f_ << (i ? "," : "") << buf;
    }
    f_ << "\n";
  }

 private:
  std::ofstream f_;
  size_t columns_;
};

}  // namespace minnorm::io
