// Timing for the benchmark apps: the median of repeated wall-clock measurements (the machines are
// shared and noisy, so medians and ratios are what we quote).
#pragma once

#include <algorithm>
#include <chrono>
#include <vector>

namespace minnorm::io {

// Median seconds per call of fn over `repeats` runs of `calls` calls each.
template <class F>
double median_seconds_per_call(F&& fn, int calls, int repeats = 7) {
  std::vector<double> t;
  for (int r = 0; r < repeats; ++r) {
    const auto t0 = std::chrono::steady_clock::now();
    for (int i = 0; i < calls; ++i) fn();
    t.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() / calls);
  }
  std::nth_element(t.begin(), t.begin() + t.size() / 2, t.end());
  return t[t.size() / 2];
}

// Keeps the optimizer from removing a computation whose result is otherwise unused.
template <class T>
void do_not_optimize(const T& value) {
  asm volatile("" : : "r,m"(value) : "memory");
}

}  // namespace minnorm::io
