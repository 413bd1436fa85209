// Timing for the benchmark apps: wall and thread-CPU clocks, and the median of repeated measurements (the
// machines are shared and noisy, so medians and ratios are what we quote).
#pragma once

#include <chrono>
#include <ctime>
#include <utility>
#include <vector>

#include "minnorm/core/statistics.hpp"

namespace minnorm::io {

using BenchClock = std::chrono::steady_clock;
inline double seconds_since(BenchClock::time_point t0) {
  return std::chrono::duration<double>(BenchClock::now() - t0).count();
}

// CPU time of this thread: on a machine shared with other jobs, wall time overstates our cost.
inline double thread_cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

// Median seconds per call of fn over `repeats` runs of `calls` calls each.
template <class F>
double median_seconds_per_call(F&& fn, int calls, int repeats = 7) {
  std::vector<double> t;
  for (int r = 0; r < repeats; ++r) {
    const auto t0 = BenchClock::now();
    for (int i = 0; i < calls; ++i) fn();
    t.push_back(seconds_since(t0) / calls);
  }
  return median(std::move(t));
}

// Keeps the optimizer from removing a computation whose result is otherwise unused.
template <class T>
void do_not_optimize(const T& value) {
  asm volatile("" : : "r,m"(value) : "memory");
}

}  // namespace minnorm::io
