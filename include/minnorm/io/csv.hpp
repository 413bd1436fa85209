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
    for (size_t i = 0; i < header.size(); ++i) f_.stream() << (i ? "," : "") << header[i];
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
