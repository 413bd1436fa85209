// Shared pieces of our small text readers (URDF subset, gait file) and the flag parser: an error type
// whose message starts with "file:line: ", a strict number parser (the whole token, finite, C locale),
// shorten() to quote user text in one-line messages, and a bounded whole-file read.
#pragma once

#include <charconv>
#include <cmath>
#include <cstddef>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>

namespace minnorm::io {

struct ParseError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// User text for a message: at most `keep` characters, longer text cut to them plus "... (N bytes)", so a
// 1 MB token never ends up in a one-line error.
inline std::string shorten(std::string_view s, std::size_t keep = 60) {
  if (s.size() <= keep) return std::string(s);
  return std::string(s.substr(0, keep)) + "... (" + std::to_string(s.size()) + " bytes)";
}

[[noreturn]] inline void parse_fail(std::string_view source, int line, const std::string& what) {
  std::ostringstream os;
  os << source << ":" << line << ": " << what;
  throw ParseError(os.str());
}

// Parses all of `token` as a finite double; false if it is not exactly one number.
inline bool parse_double(std::string_view token, double& out) {
  if (token.empty()) return false;
  const char* b = token.data();
  const char* e = b + token.size();
  if (*b == '+') ++b;  // from_chars refuses a leading '+'
  if (b == e) return false;
  const auto r = std::from_chars(b, e, out);
  return r.ec == std::errc() && r.ptr == e && std::isfinite(out);
}

// Our model and gait files are a few kB; the bound keeps /dev/zero or a mistaken multi-GB file from
// being read into memory.
inline constexpr std::size_t kMaxTextFileBytes = std::size_t{16} << 20;

// The whole file, or a ParseError naming it (missing, a directory, unreadable, larger than max_bytes).
inline std::string read_text_file(const std::string& path, std::size_t max_bytes = kMaxTextFileBytes) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw ParseError(path + ": is a directory, not a file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ParseError(path + ": cannot open file");
  std::string text;
  char buf[1 << 16];
  while (in) {
    in.read(buf, sizeof buf);
    text.append(buf, static_cast<std::size_t>(in.gcount()));
    if (text.size() > max_bytes)
      throw ParseError(path + ": larger than the " + std::to_string(max_bytes >> 20) + " MB limit for a text file");
  }
  if (in.bad()) throw ParseError(path + ": read error");
  return text;
}

}  // namespace minnorm::io
