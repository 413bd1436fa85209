// Memory a run may take, checked from its flags before any work: each app estimates the bytes of its
// largest allocations (the learners' own estimates: LocalModelFit, PolicyGradient, sac_memory_bytes) and
// refuses, with the estimate and the limit in one line (exit 2), a run above --max-memory-gb.
#pragma once

#include <sstream>
#include <stdexcept>
#include <string>

namespace minnorm::io {

// --max-memory-gb's default: a run this size fits beside others on a small machine.
inline constexpr double default_max_memory_gb = 4.0;

// Throws std::invalid_argument (exit 2 through io::run_app) when `bytes` exceed max_gb; `what` names the
// flags that set the size ("--centres 20000 (fit, structured basis)").
inline void require_memory(double bytes, double max_gb, const std::string& what) {
  if (bytes <= max_gb * 1e9) return;
  std::ostringstream os;
  os.precision(3);
  os << what << " needs about " << bytes / 1e9 << " GB of memory, more than --max-memory-gb " << max_gb
     << " (raise it to run anyway)";
  throw std::invalid_argument(os.str());
}

}  // namespace minnorm::io
