// Shared pieces of our small text readers (URDF subset, gait file) and the flag parser: an error type
// whose message starts with "file:line: ", a strict number parser (the whole token, finite, C locale),
// printable() and shorten() to quote user text in one-line messages, and a bounded whole-file read
// (InputFile: never blocks on opening a FIFO).
#pragma once

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <cstdint>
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

// Text from a file or the command line, safe to print on one terminal line: control characters (newline, tab,
// ESC, ...), DEL, the C1 controls U+0080..U+009F and bytes that are not UTF-8 become \n, \r, \t or \xNN;
// printable ASCII and other UTF-8 characters are kept.
inline std::string printable(std::string_view s) {
  static constexpr char hex[] = "0123456789abcdef";
  std::string out;
  out.reserve(s.size());
  const auto escape = [&](unsigned char c) {
    if (c == '\n') return void(out += "\\n");
    if (c == '\r') return void(out += "\\r");
    if (c == '\t') return void(out += "\\t");
    out += "\\x";
    out += hex[c >> 4];
    out += hex[c & 15];
  };
  for (std::size_t i = 0; i < s.size();) {
    const auto c = static_cast<unsigned char>(s[i]);
    if (c < 0x80) {
      if (c < 0x20 || c == 0x7f)
        escape(c);
      else
        out += static_cast<char>(c);
      ++i;
      continue;
    }
    // A well-formed UTF-8 sequence (no overlong forms, surrogates or code points above U+10FFFF) is kept.
    const int n = c >= 0xc2 && c <= 0xdf ? 2 : c >= 0xe0 && c <= 0xef ? 3 : c >= 0xf0 && c <= 0xf4 ? 4 : 0;
    bool ok = n > 0 && i + static_cast<std::size_t>(n) <= s.size();
    std::uint32_t cp = n == 2 ? c & 0x1fu : n == 3 ? c & 0x0fu : c & 0x07u;
    for (int k = 1; ok && k < n; ++k) {
      const auto d = static_cast<unsigned char>(s[i + static_cast<std::size_t>(k)]);
      ok = (d & 0xc0) == 0x80;
      cp = (cp << 6) | (d & 0x3fu);
    }
    ok = ok && !(n == 3 && cp < 0x800) && !(n == 4 && (cp < 0x10000 || cp > 0x10ffff)) &&
         !(cp >= 0xd800 && cp <= 0xdfff) && !(cp >= 0x80 && cp <= 0x9f);
    if (ok) {
      out.append(s.substr(i, static_cast<std::size_t>(n)));
      i += static_cast<std::size_t>(n);
    } else {
      escape(c);
      ++i;
    }
  }
  return out;
}

// User text for a message: at most `keep` bytes, longer text cut to them plus "... (N bytes)", so a 1 MB token
// never ends up in a one-line error; escaped as printable() does, so a newline or ESC in it cannot break the line.
inline std::string shorten(std::string_view s, std::size_t keep = 60) {
  if (s.size() <= keep) return printable(s);
  return printable(s.substr(0, keep)) + "... (" + std::to_string(s.size()) + " bytes)";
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

// A file opened for reading whose open never blocks: std::ifstream on a FIFO (named pipe) without a writer waits
// for one forever; opened with O_NONBLOCK and then switched back to blocking reads, such a FIFO reads as empty at
// once (and one with a writer, as from `--model <(cmd)`, reads normally).
class InputFile {
 public:
  explicit InputFile(const std::string& path) : fd_(::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC)) {
    if (fd_ < 0) return;
    const int flags = ::fcntl(fd_, F_GETFL);
    if (flags < 0 || ::fcntl(fd_, F_SETFL, flags & ~O_NONBLOCK) < 0) close();
  }
  InputFile(const InputFile&) = delete;
  InputFile& operator=(const InputFile&) = delete;
  ~InputFile() { close(); }

  bool is_open() const { return fd_ >= 0; }
  bool bad() const { return bad_; }
  // Appends up to n bytes to out (fewer only at the end of the file or on a read error, which sets bad()).
  void read(std::string& out, std::size_t n) {
    char buf[1 << 16];
    while (n > 0 && fd_ >= 0) {
      const ssize_t got = ::read(fd_, buf, std::min(n, sizeof buf));
      if (got < 0 && errno == EINTR) continue;
      if (got <= 0) {
        bad_ = got < 0;
        return;
      }
      out.append(buf, static_cast<std::size_t>(got));
      n -= static_cast<std::size_t>(got);
    }
  }
  std::string read(std::size_t n) {
    std::string s;
    read(s, n);
    return s;
  }

 private:
  void close() {
    if (fd_ >= 0) ::close(fd_);
    fd_ = -1;
  }
  int fd_ = -1;
  bool bad_ = false;
};

// Our model and gait files are a few kB; the bound keeps /dev/zero or a mistaken multi-GB file from
// being read into memory.
inline constexpr std::size_t kMaxTextFileBytes = std::size_t{16} << 20;

// The whole file, or a ParseError naming it (missing, a directory, unreadable, larger than max_bytes).
inline std::string read_text_file(const std::string& path, std::size_t max_bytes = kMaxTextFileBytes) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw ParseError(path + ": is a directory, not a file");
  InputFile in(path);
  if (!in.is_open()) throw ParseError(path + ": cannot open file");
  std::string text;
  in.read(text, max_bytes + 1);  // one byte more than allowed tells a file at the limit from a larger one
  if (in.bad()) throw ParseError(path + ": read error");
  if (text.size() > max_bytes)
    throw ParseError(path + ": larger than the " + std::to_string(max_bytes >> 20) + " MB limit for a text file");
  return text;
}

}  // namespace minnorm::io
