// What the RABBIT training tests share: SAC networks small enough for a budget of a few hundred env steps, and a
// file's bytes (to compare policy files).
#pragma once

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "minnorm_bullet/rabbit_training.hpp"

namespace minnorm_test {

inline minnorm::SacConfig tiny_rabbit_sac(std::uint64_t seed) {
  minnorm::SacConfig c = minnorm::bullet::rabbit_sac_config(seed);
  c.warmup_steps = 100, c.batch_size = 32, c.hidden = {16, 16};
  return c;
}

inline std::string file_bytes(const std::filesystem::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

}  // namespace minnorm_test
