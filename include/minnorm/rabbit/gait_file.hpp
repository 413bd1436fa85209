// Reader of the gait text file (models/rabbit_gait.txt): one "key values..." per line, '#' starts a
// comment; keys theta_minus, theta_plus (1 value), alpha_q1R alpha_q2R alpha_q1L alpha_q2L (6 Bezier
// coefficients each), q0 dq0 q_minus dq_minus (7 each); every key exactly once. Errors name file:line
// and quote at most 60 characters of a token. Every value must be physical for a walking gait:
//   angles (theta_minus, theta_plus, alpha_*, q entries 3 to 7)   within +-4 pi rad (two turns)
//   hip position (q entries 1, 2: x, z)                            within +-10 m
//   velocities (dq0, dq_minus)                                     within +-100 rad/s (m/s for x, z)
// so a typo such as 1e300 is refused with the value and its range instead of reaching the controller; and
// theta_plus must exceed theta_minus by at least kMinPhaseRange (the phase tau and its derivatives divide by
// the difference: one ulp gave tracking errors of 1e70). A UTF-8 byte order mark at the start is skipped, as
// the URDF reader does.
#pragma once

#include <array>
#include <cmath>
#include <cstdio>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "minnorm/io/parse_error.hpp"
#include "minnorm/rabbit/gait.hpp"
#include "minnorm/rabbit/models_dir.hpp"

namespace minnorm::rabbit {

// The smallest theta_plus - theta_minus accepted (rad): the published gait's is 0.48 rad.
inline constexpr double kMinPhaseRange = 0.01;

namespace detail {
// The physical bound of entry k of a key (see the header comment) and its unit.
inline std::pair<double, const char*> gait_bound(std::string_view key, int k) {
  constexpr double kAngle = 4 * 3.14159265358979323846;
  if (key == "dq0" || key == "dq_minus") return {100.0, k < 2 ? "m/s" : "rad/s"};
  if ((key == "q0" || key == "q_minus") && k < 2) return {10.0, "m"};
  return {kAngle, "rad"};
}
}  // namespace detail

inline Gait parse_gait(std::string_view text, std::string_view source = "<gait>") {
  struct Key {
    const char* name;
    int count;
    double* dst;
    int line = 0;  // where it was set (0: not yet)
  };
  Gait g;
  std::array<Key, 10> keys{{{"theta_minus", 1, &g.theta_minus},
                            {"theta_plus", 1, &g.theta_plus},
                            {"alpha_q1R", 6, nullptr},
                            {"alpha_q2R", 6, nullptr},
                            {"alpha_q1L", 6, nullptr},
                            {"alpha_q2L", 6, nullptr},
                            {"q0", 7, g.q0.data()},
                            {"dq0", 7, g.dq0.data()},
                            {"q_minus", 7, g.q_minus.data()},
                            {"dq_minus", 7, g.dq_minus.data()}}};
  std::array<std::array<double, 6>, 4> alpha_rows{};
  for (int r = 0; r < 4; ++r)
    keys[static_cast<std::size_t>(2 + r)].dst = alpha_rows[static_cast<std::size_t>(r)].data();

  if (text.starts_with("\xEF\xBB\xBF")) text.remove_prefix(3);  // UTF-8 byte order mark
  int line_no = 0;
  std::size_t pos = 0;
  while (pos <= text.size()) {
    const std::size_t end = std::min(text.find('\n', pos), text.size());
    std::string_view line = text.substr(pos, end - pos);
    pos = end + 1;
    ++line_no;
    if (const std::size_t c = line.find('#'); c != std::string_view::npos) line = line.substr(0, c);
    std::vector<std::string_view> tok;
    std::size_t i = 0;
    while (i < line.size()) {
      while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r')) ++i;
      const std::size_t j = i;
      while (i < line.size() && line[i] != ' ' && line[i] != '\t' && line[i] != '\r') ++i;
      if (i > j) tok.push_back(line.substr(j, i - j));
    }
    if (tok.empty()) {
      if (end == text.size()) break;
      continue;
    }
    Key* key = nullptr;
    for (Key& k : keys)
      if (tok[0] == k.name) key = &k;
    if (!key) io::parse_fail(source, line_no, "unknown key '" + io::shorten(tok[0]) + "'");
    if (key->line)
      io::parse_fail(source, line_no,
                     "key '" + std::string(key->name) + "' repeated (first on line " + std::to_string(key->line) + ")");
    if (static_cast<int>(tok.size()) - 1 != key->count)
      io::parse_fail(source, line_no,
                     "key '" + std::string(key->name) + "' has " + std::to_string(tok.size() - 1) +
                         " values, expected " + std::to_string(key->count));
    for (int k = 0; k < key->count; ++k) {
      const std::string_view t = tok[static_cast<std::size_t>(k + 1)];
      if (!io::parse_double(t, key->dst[k]))
        io::parse_fail(source, line_no, "key '" + std::string(key->name) + "': bad number '" + io::shorten(t) + "'");
      const auto [bound, unit] = detail::gait_bound(key->name, k);
      if (std::abs(key->dst[k]) > bound) {
        char msg[200];
        std::snprintf(msg, sizeof msg, "key '%s' value %d is %.6g: outside the physical range [%.4g, %.4g] %s",
                      key->name, k + 1, key->dst[k], -bound, bound, unit);
        io::parse_fail(source, line_no, msg);
      }
    }
    key->line = line_no;
    if (end == text.size()) break;
  }
  for (const Key& k : keys)
    if (!k.line) io::parse_fail(source, line_no, "missing key '" + std::string(k.name) + "'");
  if (!(g.theta_plus - g.theta_minus >= kMinPhaseRange)) {
    char msg[200];
    std::snprintf(msg, sizeof msg,
                  "theta_plus %.17g must exceed theta_minus %.17g by at least %g rad (a step's phase "
                  "range)",
                  g.theta_plus, g.theta_minus, kMinPhaseRange);
    io::parse_fail(source, keys[1].line, msg);
  }
  for (int r = 0; r < 4; ++r)
    for (int k = 0; k < 6; ++k) g.alpha(r, k) = alpha_rows[static_cast<std::size_t>(r)][static_cast<std::size_t>(k)];
  return g;
}

inline Gait read_gait_file(const std::string& path) { return parse_gait(io::read_text_file(path), path); }

#ifdef MINNORM_MODELS_DIR
// The default gait file, models/rabbit_gait.txt, where rabbit/models_dir.hpp finds it (installed or in the source
// tree).
inline std::string default_rabbit_gait_path() { return default_model_file("rabbit_gait.txt"); }
#endif

}  // namespace minnorm::rabbit
