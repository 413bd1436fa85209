// Quoting text from files and flags (io/parse_error.hpp): printable() escapes control characters, DEL, C1
// controls and bytes that are not UTF-8, and keeps other UTF-8; shorten() cuts and escapes; a record name with a
// newline and a terminal escape comes back one line, escaped, in the checkpoint reader's error. InputFile and
// the readers built on it (read_text_file, CheckpointReader) read a FIFO without a writer as empty at once.
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <functional>

#include "check.hpp"
#include "minnorm/io/checkpoint.hpp"
#include "minnorm/io/parse_error.hpp"

using namespace minnorm;
namespace fs = std::filesystem;

namespace {
std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}
bool has(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }
bool one_clean_line(const std::string& s) {
  for (unsigned char c : s)
    if (c < 0x20 || c == 0x7f) return false;
  return true;
}
}  // namespace

int main() {
  CHECK(io::printable("torso_1 (m)") == "torso_1 (m)");
  CHECK(io::printable("a\nb\tc\rd") == "a\\nb\\tc\\rd");
  CHECK(io::printable("\x1b[31mred\x7f") == "\\x1b[31mred\\x7f");
  CHECK(io::printable(std::string("nul\0x", 5)) == "nul\\x00x");
  // UTF-8: kept when well formed (2, 3 and 4 bytes), escaped when not or when a C1 control (U+009B, a CSI).
  CHECK(io::printable("\xce\xb8 \xe2\x89\xa4 \xf0\x9f\x99\x82") == "\xce\xb8 \xe2\x89\xa4 \xf0\x9f\x99\x82");
  CHECK(io::printable("\xc2\x9b"
                      "2J") == "\\xc2\\x9b2J");
  CHECK(io::printable("\x9b"
                      "2J") == "\\x9b2J");
  CHECK(io::printable("\xc0\xaf") == "\\xc0\\xaf");           // overlong '/'
  CHECK(io::printable("\xed\xa0\x80") == "\\xed\\xa0\\x80");  // a surrogate
  CHECK(io::printable("\xe2\x89") == "\\xe2\\x89");           // cut inside a character
  // shorten: cut first (60 bytes), then escaped.
  const std::string long_name = std::string(70, 'a') + "\n";
  CHECK(io::shorten(long_name) == std::string(60, 'a') + "... (71 bytes)");
  CHECK(io::shorten("x\ny") == "x\\ny");

  const fs::path dir = fs::temp_directory_path() / ("minnorm_parse_error_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  {
    // A checkpoint whose first record name holds a newline and an escape: refused in one clean line.
    const std::string path = (dir / "names.ckpt").string();
    io::CheckpointWriter w;
    w.text("form\nat\x1b[2J", "x");
    w.save(path);
    const std::string e = error_of([&] {
      io::CheckpointReader r(path);
      r.text("format");
    });
    std::cout << "  error: " << e << "\n";
    CHECK_MSG(has(e, "expected record 'format', found 'form\\nat\\x1b[2J'") && one_clean_line(e), e);
  }
  {
    // A FIFO nobody writes to: read as empty at once (std::ifstream would wait in open(2) for a writer).
    const std::string fifo = (dir / "pipe").string();
    CHECK(::mkfifo(fifo.c_str(), 0600) == 0);
    const auto t0 = std::chrono::steady_clock::now();
    io::InputFile f(fifo);
    CHECK(f.is_open() && f.read(100).empty() && !f.bad());
    CHECK(io::read_text_file(fifo).empty());
    const std::string e = error_of([&] { io::CheckpointReader r(fifo); });
    CHECK_MSG(has(e, "too short (0 bytes)"), e);
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    CHECK_MSG(s < 5, s << " s");
  }
  {
    // A text file exactly at the limit is read; one byte more is refused.
    const std::string path = (dir / "limit.txt").string();
    io::write_file_atomic(path, std::string(1000, 'x'));
    CHECK(io::read_text_file(path, 1000).size() == 1000);
    CHECK(has(error_of([&] { io::read_text_file(path, 999); }), "limit for a text file"));
  }
  fs::remove_all(dir);
  return minnorm_test::report();
}
