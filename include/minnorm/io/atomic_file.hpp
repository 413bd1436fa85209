// Output files that are either complete or absent: AtomicFile writes to "<path>.tmp.<pid>" in the same
// folder and renames it over <path> only after every byte was written and flushed without error; on any
// error (or without commit) the temporary file is removed and WriteError names the path. OutputSet
// publishes several such files together at the end of a run, also after a kill (see below).
#pragma once

#include <signal.h>
#include <unistd.h>

#include <algorithm>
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

// The outputs of one run, published together. Every file is written (each atomically) into a staging folder
// "<dir>/.staging.<pid>"; publish() first writes the marker "<dir>/.publishing.<pid>", then renames each staged
// file into <dir>, then removes the marker. What a reader can rely on after a kill at any point:
// - killed before the marker exists: <dir> holds the previous run's files untouched (no new file, no temporary);
// - killed while the marker exists (during the renames): the next OutputSet in <dir> finishes that publish from
//   the staging folder before anything else, so the dead run's files all appear then; while a ".publishing.*"
//   marker is in <dir> its files may be a mix of two runs, and only then;
// - without the marker, every file a run published is from that run.
// The next OutputSet in <dir> also removes what dead processes left there: staging folders, and "<file>.tmp.<pid>"
// of an AtomicFile. Names may hold folders ("figures/a.svg"); without publish() (an error) nothing is published.
class OutputSet {
 public:
  explicit OutputSet(const std::filesystem::path& dir)
      : dir_(dir),
        staging_(dir / (".staging." + std::to_string(::getpid()))),
        marker_(dir / (".publishing." + std::to_string(::getpid()))) {
    std::error_code ec;
    recover(dir);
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

  // Where to write the output `name` now (inside the staging folder; its sub-folders are made).
  std::string path(const std::string& name) {
    names_.push_back(name);
    const std::filesystem::path p = staging_ / name;
    std::error_code ec;
    std::filesystem::create_directories(p.parent_path(), ec);
    if (ec) throw WriteError("cannot write '" + p.string() + "': " + ec.message());
    return p.string();
  }
  // Where `name` will be after publish().
  std::string final_path(const std::string& name) const { return (dir_ / name).string(); }

  // Moves every staged file that was written into the output folder. A destination that cannot take a file
  // (a folder of that name, a folder that cannot be made) is found before any file moves.
  void publish() {
    namespace fs = std::filesystem;
    std::vector<std::string> staged;
    for (const std::string& n : names_) {
      std::error_code ec;
      if (!fs::exists(staging_ / n, ec) || std::find(staged.begin(), staged.end(), n) != staged.end()) continue;
      fs::create_directories((dir_ / n).parent_path(), ec);
      if (ec) throw WriteError("cannot write '" + final_path(n) + "': " + ec.message());
      if (fs::is_directory(dir_ / n, ec)) throw WriteError("cannot write '" + final_path(n) + "': is a directory");
      staged.push_back(n);
    }
    std::string list;
    for (const std::string& n : staged) list += n + "\n";
    write_file_atomic(marker_.string(), list);
    for (const std::string& n : staged) {
      std::error_code ec;
      fs::rename(staging_ / n, dir_ / n, ec);
      if (ec) throw WriteError("cannot write '" + final_path(n) + "': " + ec.message());
    }
    std::error_code ec;
    fs::remove(marker_, ec);
    names_.clear();
  }

 private:
  // The pid in "<prefix><pid>" (or "<anything><prefix><pid>" with anywhere), if that process no longer exists.
  static bool dead_pid_suffix(const std::string& n, const std::string& prefix, bool anywhere) {
    const std::size_t at = anywhere ? n.rfind(prefix) : (n.rfind(prefix, 0) == 0 ? 0 : std::string::npos);
    if (at == std::string::npos || (anywhere && at == 0)) return false;
    const char* digits = n.c_str() + at + prefix.size();
    char* end = nullptr;
    errno = 0;
    const long pid = std::strtol(digits, &end, 10);
    if (end == digits || *end != '\0' || pid <= 0 || errno) return false;
    return ::kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH;
  }
  // What killed runs left in dir: an unfinished publish is finished (its marker lists the files, the staging
  // folder holds those not yet moved), then their staging folders and temporary files are removed.
  static void recover(const std::filesystem::path& dir) {
    namespace fs = std::filesystem;
    std::error_code ec;
    std::vector<fs::path> entries;
    for (const auto& e : fs::directory_iterator(dir, ec)) entries.push_back(e.path());
    for (const fs::path& p : entries) {
      const std::string n = p.filename().string();
      if (!dead_pid_suffix(n, ".publishing.", false)) continue;
      const fs::path staging = dir / (".staging." + n.substr(12));
      std::ifstream in(p);
      for (std::string name; std::getline(in, name);) {
        if (name.empty() || !fs::exists(staging / name, ec)) continue;  // moved before the kill
        fs::create_directories((dir / name).parent_path(), ec);
        fs::rename(staging / name, dir / name, ec);
        if (ec) throw WriteError("cannot write '" + (dir / name).string() + "': " + ec.message());
      }
      fs::remove(p, ec);
    }
    for (const fs::path& p : entries) {
      const std::string n = p.filename().string();
      if (dead_pid_suffix(n, ".staging.", false) || dead_pid_suffix(n, ".tmp.", true)) fs::remove_all(p, ec);
    }
  }
  std::filesystem::path dir_, staging_, marker_;
  std::vector<std::string> names_;
};

}  // namespace minnorm::io
