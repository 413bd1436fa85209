// Binary checkpoints of a learner's whole state, readable back bit for bit.
// Format (version 1, host byte order = little endian on every platform we build for):
//   "MNCKPT01" (8 bytes) | u32 version | records... | u64 FNV-1a checksum of all bytes before it.
//   record: u32 name length | name | u8 kind (1 float32, 2 float64 matrix, 3 int64, 4 text)
//           | u64 rows | u64 cols | payload (column-major for matrices; rows = bytes for text).
// Records are read back in the order written, each by name and (for matrices) expected shape, so a
// truncated, corrupt, or differently configured file fails with a message saying what and where.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <type_traits>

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
inline constexpr std::uint32_t kVersion = 1;
enum Kind : std::uint8_t { kFloat32 = 1, kFloat64 = 2, kInt64 = 3, kText = 4 };
}  // namespace detail

class CheckpointWriter {
 public:
  CheckpointWriter() {
    buf_.append(detail::kMagic, 8);
    put(detail::kVersion);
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

  // Writes to path + ".tmp" then renames, so a crash never leaves a half-written checkpoint.
  void save(const std::string& path) const {
    std::string out = buf_;
    const std::uint64_t h = detail::fnv1a(out.data(), out.size());
    out.append(reinterpret_cast<const char*>(&h), sizeof h);
    const std::string tmp = path + ".tmp";
    {
      std::ofstream f(tmp, std::ios::binary);
      if (!f || !f.write(out.data(), static_cast<std::streamsize>(out.size())) || !f.flush())
        throw CheckpointError("checkpoint '" + path + "': cannot write");
    }
    std::error_code ec;
    std::filesystem::rename(tmp, path, ec);
    if (ec) throw CheckpointError("checkpoint '" + path + "': cannot rename: " + ec.message());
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
    std::ifstream f(path, std::ios::binary);
    if (!f) fail("cannot open");
    std::ostringstream ss;
    ss << f.rdbuf();
    buf_ = ss.str();
    if (buf_.size() < 8 + 4 + 8) fail("file is too short (", buf_.size(), " bytes) to be a checkpoint");
    if (std::memcmp(buf_.data(), detail::kMagic, 8) != 0) fail("not a minnorm checkpoint (bad magic)");
    pos_ = 8;
    const auto version = get<std::uint32_t>();
    if (version != detail::kVersion) fail("version ", version, ", this build reads version ", detail::kVersion);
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
    if (resize) m.resize(rows, cols);
    if (rows != m.rows() || cols != m.cols())
      fail("record '", name, "' is ", rows, "x", cols, ", expected ", m.rows(), "x", m.cols(),
           " (saved with a different configuration?)");
    const size_t n = sizeof(S) * static_cast<size_t>(rows * cols);
    need(n, name);
    std::memcpy(m.data(), buf_.data() + pos_, n);
    pos_ += n;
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
  const std::string& path() const { return path_; }

  template <class... A>
  [[noreturn]] void fail(A&&... parts) const {
    std::ostringstream os;
    os << "checkpoint '" << path_ << "': ";
    (os << ... << parts);
    throw CheckpointError(os.str());
  }

 private:
  void need(size_t n, const std::string& what) const {
    if (pos_ + n > end_) fail("ends inside record '", what, "'");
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
    if (got != name) fail("expected record '", name, "', found '", got, "'");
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
