// Progress of long work: a one-line bar rewritten in place on a terminal, plain lines (every 10%)
// otherwise, so logs from CI stay readable.
#pragma once

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <string>

namespace minnorm::io {

class ProgressBar {
 public:
  ProgressBar(long total, std::string label, bool enabled = true)
      : total_(total > 0 ? total : 1),
        label_(std::move(label)),
        enabled_(enabled),
        tty_(isatty(fileno(stderr)) != 0),
        start_(std::chrono::steady_clock::now()) {}

  // done: units finished so far; info: a short status such as "loss 1.23  R 0.4".
  void update(long done, const std::string& info = "") {
    if (!enabled_) return;
    const double frac = std::min(1.0, static_cast<double>(done) / static_cast<double>(total_));
    const double elapsed = seconds();
    const double eta = frac > 0 ? elapsed * (1 - frac) / frac : 0.0;
    if (tty_) {
      constexpr int width = 24;
      const int filled = static_cast<int>(frac * width);
      std::string bar(filled, '#');
      bar += std::string(width - filled, '.');
      std::fprintf(stderr, "\r%s [%s] %3d%% %ld/%ld  %s  %.0fs (eta %.0fs)\033[K", label_.c_str(), bar.c_str(),
                   static_cast<int>(100 * frac), done, total_, info.c_str(), elapsed, eta);
      std::fflush(stderr);
    } else {
      const int decile = static_cast<int>(10 * frac);
      if (decile > last_decile_) {
        last_decile_ = decile;
        std::fprintf(stderr, "%s %3d%% %ld/%ld  %s  %.1fs\n", label_.c_str(), 10 * decile, done, total_, info.c_str(),
                     elapsed);
      }
    }
  }

  void finish() {
    if (enabled_ && tty_) std::fprintf(stderr, "\n");
  }

  double seconds() const { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count(); }

 private:
  long total_;
  std::string label_;
  bool enabled_, tty_;
  int last_decile_ = 0;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace minnorm::io
