// Output files that are either complete or absent: AtomicFile writes to "<path>.tmp.<pid>" in the same
// folder and renames it over <path> only after every byte was written and flushed without error; on any
// error (or without commit) the temporary file is removed and WriteError names the path. OutputSet
// publishes several such files together at the end of a run (see below).
#pragma once

#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace minnorm::io {

// A file could not be written; the message names the file ("cannot write 'out/summary.json': ...").
struct WriteError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// The temporary name beside `path` (same folder, so the rename stays within one file system).
inline std::string temp_path_for(const std::string& path) { return path + ".tmp." + std::to_string(::getpid()); }

class AtomicFile {
 public:
  explicit AtomicFile(std::string path) : path_(std::move(path)), unwinding_(std::uncaught_exceptions()) {
    namespace fs = std::filesystem;
    std::error_code ec;
    const fs::file_status st = fs::status(path_, ec);
    if (fs::is_directory(st)) throw WriteError("cannot write '" + path_ + "': is a directory");
    // A device, pipe or socket (/dev/null, /dev/stdout, /dev/full) cannot be replaced by a rename and must
    // not be (as root, renaming over /dev/full would delete the device): write to it in place.
    in_place_ = fs::exists(st) && !fs::is_regular_file(st);
    tmp_ = in_place_ ? path_ : temp_path_for(path_);
    errno = 0;  // fail() reports errno: clear what fs::status may have left
    out_.open(tmp_, std::ios::binary | std::ios::trunc);
    if (!out_) fail("cannot create it");
  }
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;
  ~AtomicFile() {
    if (done_) return;
    out_.close();
    if (!in_place_) std::remove(tmp_.c_str());
    // Not committed and not unwinding: a writer forgot commit(); say so rather than lose the file silently.
    if (std::uncaught_exceptions() == unwinding_) std::cerr << "warning: '" << path_ << "' was not written\n";
  }

  std::ostream& stream() { return out_; }
  const std::string& path() const { return path_; }

  // Flushes, checks every write succeeded, and renames the temporary file over path().
  void commit() {
    if (done_) return;
    if (out_) {  // else errno still tells why the stream failed (unless later calls changed it)
      errno = 0;
      out_.flush();
    }
    if (!out_) fail("write failed");
    out_.close();
    if (!out_) fail("close failed");
    // No fsync: this guards against an interrupted or failing process, not against a power cut.
    errno = 0;
    if (!in_place_ && std::rename(tmp_.c_str(), path_.c_str()) != 0) fail("cannot rename the temporary file");
    done_ = true;
  }

 private:
  [[noreturn]] void fail(const char* what) {
    const int err = errno;
    out_.close();
    if (!in_place_) std::remove(tmp_.c_str());
    done_ = true;  // nothing left to clean up
    throw WriteError("cannot write '" + path_ + "': " + (err ? std::strerror(err) : what));
  }
  std::string path_, tmp_;
  std::ofstream out_;
  int unwinding_;
  bool in_place_ = false, done_ = false;
};

// The whole of `text` to `path`, atomically.
inline void write_file_atomic(const std::string& path, std::string_view text) {
  AtomicFile f(path);
  errno = 0;
  f.stream().write(text.data(), static_cast<std::streamsize>(text.size()));
  f.commit();
}

// The outputs of one run, published together: every file is written (each atomically) into a staging
// folder "<dir>/.staging.<pid>" and publish() moves them all into <dir> at the end. An interrupted run
// thus leaves the previous run's files untouched (plus the staging folder, removed by the next run in that
// folder), never a mix of new and old; the only window is publish() itself, a few renames. Without publish()
// (an error) the staging folder is removed.
class OutputSet {
 public:
  explicit OutputSet(const std::filesystem::path& dir)
      : dir_(dir), staging_(dir / (".staging." + std::to_string(::getpid()))) {
    std::error_code ec;
    remove_stale_staging(dir);
    std::filesystem::remove_all(staging_, ec);
    std::filesystem::create_directories(staging_, ec);
    if (ec) throw WriteError("cannot write '" + staging_.string() + "': " + ec.message());
  }
  OutputSet(const OutputSet&) = delete;
  OutputSet& operator=(const OutputSet&) = delete;
  ~OutputSet() {
    std::error_code ec;
    std::filesystem::remove_all(staging_, ec);
  }

  // Where to write the output `name` now (inside the staging folder).
  std::string path(const std::string& name) {
    names_.push_back(name);
    return (staging_ / name).string();
  }
  // Where `name` will be after publish().
  std::string final_path(const std::string& name) const { return (dir_ / name).string(); }

  // Moves every staged file that was written into the output folder.
  void publish() {
    namespace fs = std::filesystem;
    for (const std::string& n : names_) {
      std::error_code ec;
      if (!fs::exists(staging_ / n, ec)) continue;
      fs::rename(staging_ / n, dir_ / n, ec);
      if (ec) throw WriteError("cannot write '" + final_path(n) + "': " + ec.message());
    }
    names_.clear();
  }

 private:
  // Staging folders of killed runs: those whose process no longer exists.
  static void remove_stale_staging(const std::filesystem::path& dir) {
    std::error_code ec;
    for (const auto& e : std::filesystem::directory_iterator(dir, ec)) {
      const std::string n = e.path().filename().string();
      if (n.rfind(".staging.", 0) != 0) continue;
      char* end = nullptr;
      const long pid = std::strtol(n.c_str() + 9, &end, 10);
      if (pid > 0 && *end == '\0' && ::kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH)
        std::filesystem::remove_all(e.path(), ec);
    }
  }
  std::filesystem::path dir_, staging_;
  std::vector<std::string> names_;
};

}  // namespace minnorm::io
