// Binary checkpoints of a learner's whole state, readable back bit for bit.
// Format (version 2, host byte order = little endian on every platform we build for):
//   "MNCKPT01" (8 bytes) | u32 version | u64 total file size in bytes | records...
//   | u64 FNV-1a checksum of all bytes before it.
//   record: u32 name length | name | u8 kind (1 float32, 2 float64 matrix, 3 int64, 4 text)
//           | u64 rows | u64 cols | payload (column-major for matrices; rows = bytes for text).
// The reader reads the 20-byte header first and then exactly the size it states (at most 1 GiB), so
// /dev/zero, a directory, a FIFO without a writer or a huge foreign file fails at once; version 1 files (no
// size field) are read if they are regular files within the same bound. Records are read back in the order
// written, each by name and (for matrices) expected shape, and every matrix entry must be finite and within
// +-1e18 (see kCheckpointMaxAbs), so a truncated, corrupt, differently configured or numerically broken file
// fails with a message saying what and where.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <type_traits>

#include "minnorm/io/atomic_file.hpp"
#include "minnorm/io/parse_error.hpp"  // shorten

namespace minnorm::io {

struct CheckpointError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

namespace detail {
inline std::uint64_t fnv1a(const char* data, size_t n) {
  std::uint64_t h = 0xcbf29ce484222325ull;
  for (size_t i = 0; i < n; ++i) h = (h ^ static_cast<unsigned char>(data[i])) * 0x100000001b3ull;
  return h;
}
inline constexpr char kMagic[9] = "MNCKPT01";
inline constexpr std::uint32_t kVersion = 2;
inline constexpr std::size_t kHeaderBytes = 8 + 4 + 8;  // magic, version, total size
enum Kind : std::uint8_t { kFloat32 = 1, kFloat64 = 2, kInt64 = 3, kText = 4 };
}  // namespace detail

// Largest checkpoint the reader accepts: ours are at most tens of MB (a full 100,000-transition replay).
inline constexpr std::uint64_t kCheckpointMaxBytes = std::uint64_t{1} << 30;
// Largest |entry| of a matrix record. Trained weights, Adam moments and replay contents of our learners are
// many orders of magnitude below; beyond 1e18 a product or square overflows float (3.4e38), so such a value
// (e.g. 3e38) is a broken learner, not a trained one.
inline constexpr double kCheckpointMaxAbs = 1e18;

class CheckpointWriter {
 public:
  CheckpointWriter() {
    buf_.append(detail::kMagic, 8);
    put(detail::kVersion);
    put(std::uint64_t{0});  // total size, filled in by save()
  }

  template <class D>
  void matrix(const std::string& name, const Eigen::DenseBase<D>& m) {
    using S = typename D::Scalar;
    static_assert(std::is_same_v<S, float> || std::is_same_v<S, double>, "checkpoint matrices are float or double");
    header(name, std::is_same_v<S, float> ? detail::kFloat32 : detail::kFloat64, m.rows(), m.cols());
    const Eigen::Matrix<S, Eigen::Dynamic, Eigen::Dynamic> plain = m;  // column-major copy
    buf_.append(reinterpret_cast<const char*>(plain.data()), sizeof(S) * static_cast<size_t>(plain.size()));
  }
  void integer(const std::string& name, std::int64_t v) {
    header(name, detail::kInt64, 1, 1);
    put(v);
  }
  void text(const std::string& name, const std::string& s) {
    header(name, detail::kText, static_cast<std::int64_t>(s.size()), 1);
    buf_ += s;
  }

  // Atomically (io/atomic_file.hpp): a crash never leaves a half-written checkpoint; WriteError on failure.
  void save(const std::string& path) const {
    std::string out = buf_;
    const std::uint64_t total = out.size() + 8;
    std::memcpy(out.data() + 12, &total, sizeof total);
    const std::uint64_t h = detail::fnv1a(out.data(), out.size());
    out.append(reinterpret_cast<const char*>(&h), sizeof h);
    write_file_atomic(path, out);
  }
  size_t bytes() const { return buf_.size() + 8; }

 private:
  template <class T>
  void put(T v) {
    buf_.append(reinterpret_cast<const char*>(&v), sizeof v);
  }
  void header(const std::string& name, detail::Kind kind, std::int64_t rows, std::int64_t cols) {
    put(static_cast<std::uint32_t>(name.size()));
    buf_ += name;
    put(static_cast<std::uint8_t>(kind));
    put(static_cast<std::uint64_t>(rows));
    put(static_cast<std::uint64_t>(cols));
  }
  std::string buf_;
};

class CheckpointReader {
 public:
  explicit CheckpointReader(const std::string& path) : path_(path) {
    namespace fs = std::filesystem;
    std::error_code ec;
    const fs::file_status st = fs::status(path, ec);
    if (fs::is_directory(st)) fail("is a directory, not a checkpoint file");
    InputFile f(path);  // io/parse_error.hpp: a FIFO without a writer reads as empty instead of blocking
    if (!f.is_open()) fail("cannot open");
    buf_ = read_up_to(f, 12);
    if (buf_.size() < 12) fail("file is too short (", buf_.size(), " bytes) to be a checkpoint");
    if (std::memcmp(buf_.data(), detail::kMagic, 8) != 0) fail("not a minnorm checkpoint (bad magic)");
    pos_ = 8;
    const auto version = get<std::uint32_t>();
    std::uint64_t total = 0;
    if (version == 2) {
      buf_ += read_up_to(f, 8);
      if (buf_.size() < detail::kHeaderBytes) fail("file is too short (", buf_.size(), " bytes) to be a checkpoint");
      total = get<std::uint64_t>();
      if (total < detail::kHeaderBytes + 8 || total > kCheckpointMaxBytes)
        fail("header gives a size of ", total, " bytes, outside [", detail::kHeaderBytes + 8, ", ", kCheckpointMaxBytes,
             "] (corrupt)");
    } else if (version == 1) {
      // No size in the header: the file's own size, which only a regular file has.
      if (!fs::is_regular_file(st)) fail("not a regular file");
      total = fs::file_size(path, ec);
      if (ec || total > kCheckpointMaxBytes) fail("file is larger than ", kCheckpointMaxBytes, " bytes");
    } else {
      fail("version ", version, ", this build reads versions 1 and 2");
    }
    if (total < buf_.size()) fail("file is too short (", total, " bytes) to be a checkpoint");
    buf_ += read_up_to(f, static_cast<std::size_t>(total) - buf_.size());
    if (buf_.size() < total) fail("file truncated: the header gives ", total, " bytes, the file has ", buf_.size());
    if (!f.read(1).empty()) fail("file is longer than the ", total, " bytes its header gives");
    if (buf_.size() < pos_ + 8) fail("file is too short (", buf_.size(), " bytes) to be a checkpoint");
    std::uint64_t stored;
    std::memcpy(&stored, buf_.data() + buf_.size() - 8, 8);
    end_ = buf_.size() - 8;
    if (detail::fnv1a(buf_.data(), end_) != stored) fail("checksum mismatch (file truncated or corrupt)");
  }

  // Reads the next record, which must be named `name`, into m; m's shape must match unless resize.
  template <class D>
  void matrix(const std::string& name, Eigen::PlainObjectBase<D>& m, bool resize = false) {
    using S = typename D::Scalar;
    const auto [rows, cols] = header(name, std::is_same_v<S, float> ? detail::kFloat32 : detail::kFloat64);
    // Bound the shape by the bytes left before allocating (resize), so no header can ask for more.
    const std::uint64_t room = (end_ - pos_) / sizeof(S);
    if (rows < 0 || cols < 0 ||
        (cols > 0 && static_cast<std::uint64_t>(rows) > room / static_cast<std::uint64_t>(cols)))
      fail("ends inside record '", name, "' (", rows, "x", cols, ")");
    if (resize) m.resize(rows, cols);
    if (rows != m.rows() || cols != m.cols())
      fail("record '", name, "' is ", rows, "x", cols, ", expected ", m.rows(), "x", m.cols(),
           " (saved with a different configuration?)");
    const size_t n = sizeof(S) * static_cast<size_t>(rows * cols);
    need(n, name);
    std::memcpy(m.data(), buf_.data() + pos_, n);
    pos_ += n;
    for (Eigen::Index i = 0; i < m.size(); ++i) {
      const double x = static_cast<double>(m.data()[i]);
      if (!(std::abs(x) <= kCheckpointMaxAbs))  // also NaN
        fail("record '", name, "' entry (", i % m.rows(), ", ", i / m.rows(), ") is ", x,
             ": matrix values must be finite and within +-", kCheckpointMaxAbs);
    }
  }
  std::int64_t integer(const std::string& name) {
    header(name, detail::kInt64);
    return get<std::int64_t>();
  }
  std::string text(const std::string& name) {
    const auto [len, one] = header(name, detail::kText);
    (void)one;
    need(static_cast<size_t>(len), name);
    std::string s = buf_.substr(pos_, static_cast<size_t>(len));
    pos_ += static_cast<size_t>(len);
    return s;
  }
  bool at_end() const { return pos_ == end_; }
  // Whether the next record is named `name` (nothing is read): for an optional record ahead of the others.
  bool next_is(const std::string& name) const {
    std::uint32_t len = 0;
    if (end_ - pos_ < sizeof len) return false;
    std::memcpy(&len, buf_.data() + pos_, sizeof len);
    return len == name.size() && end_ - pos_ - sizeof len >= len && buf_.compare(pos_ + sizeof len, len, name) == 0;
  }
  const std::string& path() const { return path_; }

  template <class... A>
  [[noreturn]] void fail(A&&... parts) const {
    std::ostringstream os;
    os << "checkpoint '" << path_ << "': ";
    (os << ... << parts);
    throw CheckpointError(os.str());
  }

 private:
  // At most n bytes from f (fewer at its end): never more than the caller's bound.
  std::string read_up_to(InputFile& f, std::size_t n) const {
    std::string s = f.read(n);
    if (f.bad()) fail("read error");
    return s;
  }
  void need(size_t n, const std::string& what) const {
    if (n > end_ - pos_) fail("ends inside record '", what, "'");
  }
  template <class T>
  T get() {
    if (pos_ + sizeof(T) > buf_.size()) fail("unexpected end of file");
    T v;
    std::memcpy(&v, buf_.data() + pos_, sizeof v);
    pos_ += sizeof v;
    return v;
  }
  std::pair<std::int64_t, std::int64_t> header(const std::string& name, detail::Kind kind) {
    if (pos_ >= end_) fail("no record '", name, "' (file ends early)");
    const auto len = get<std::uint32_t>();
    need(len, name);
    const std::string got = buf_.substr(pos_, len);
    pos_ += len;
    if (got != name) fail("expected record '", name, "', found '", shorten(got), "'");
    const auto k = get<std::uint8_t>();
    if (k != kind) fail("record '", name, "' has kind ", int(k), ", expected ", int(kind), " (float vs double?)");
    const auto rows = static_cast<std::int64_t>(get<std::uint64_t>());
    const auto cols = static_cast<std::int64_t>(get<std::uint64_t>());
    return {rows, cols};
  }
  std::string path_, buf_;
  size_t pos_ = 0, end_ = 0;
};

}  // namespace minnorm::io
