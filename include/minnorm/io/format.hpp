// Numbers as people read them in labels, titles, messages and key names: four significant digits
// ("%.4g": 0.044, 1.5, 1e+04), the one short form every report and figure uses.
#pragma once

#include <cstdio>
#include <string>

namespace minnorm::io {

inline std::string short_number(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.4g", v);
  return b;
}

}  // namespace minnorm::io
