// Reader of the gait text file (models/rabbit_gait.txt): one "key values..." per line, '#' starts a
// comment; keys theta_minus, theta_plus (1 value), alpha_q1R alpha_q2R alpha_q1L alpha_q2L (6 Bezier
// coefficients each), q0 dq0 q_minus dq_minus (7 each); every key exactly once. Errors name file:line.
#pragma once

#include <array>
#include <string>
#include <string_view>
#include <vector>

#include "minnorm/io/parse_error.hpp"
#include "minnorm/rabbit/gait.hpp"

namespace minnorm::rabbit {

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
  for (int r = 0; r < 4; ++r) keys[static_cast<std::size_t>(2 + r)].dst = alpha_rows[static_cast<std::size_t>(r)].data();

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
    if (!key) io::parse_fail(source, line_no, "unknown key '" + std::string(tok[0]) + "'");
    if (key->line)
      io::parse_fail(source, line_no, "key '" + std::string(key->name) + "' repeated (first on line " +
                                          std::to_string(key->line) + ")");
    if (static_cast<int>(tok.size()) - 1 != key->count)
      io::parse_fail(source, line_no, "key '" + std::string(key->name) + "' has " + std::to_string(tok.size() - 1) +
                                          " values, expected " + std::to_string(key->count));
    for (int k = 0; k < key->count; ++k)
      if (!io::parse_double(tok[static_cast<std::size_t>(k + 1)], key->dst[k]))
        io::parse_fail(source, line_no, "key '" + std::string(key->name) + "': bad number '" +
                                            std::string(tok[static_cast<std::size_t>(k + 1)]) + "'");
    key->line = line_no;
    if (end == text.size()) break;
  }
  for (const Key& k : keys)
    if (!k.line) io::parse_fail(source, line_no, "missing key '" + std::string(k.name) + "'");
  if (!(g.theta_plus > g.theta_minus))
    io::parse_fail(source, keys[1].line, "theta_plus " + std::to_string(g.theta_plus) + " must exceed theta_minus " +
                                             std::to_string(g.theta_minus));
  for (int r = 0; r < 4; ++r)
    for (int k = 0; k < 6; ++k) g.alpha(r, k) = alpha_rows[static_cast<std::size_t>(r)][static_cast<std::size_t>(k)];
  return g;
}

inline Gait read_gait_file(const std::string& path) { return parse_gait(io::read_text_file(path), path); }

}  // namespace minnorm::rabbit
