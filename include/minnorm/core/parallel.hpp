// Deterministic parallel loops: work is cut into blocks that do not depend on the thread count, each
// block writes only its own results, and callers combine them in block order, so every thread count
// gives the same numbers, bit for bit (--threads changes the speed, never the answer).
#pragma once

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

#include "minnorm/core/require.hpp"

namespace minnorm {

// Calls f(b) for every b in [0, blocks) on up to `threads` threads (1: inline, in order).
// The first exception thrown by f is rethrown here after all threads have stopped.
template <class F>
void parallel_for_blocks(int blocks, int threads, F&& f) {
  MINNORM_REQUIRE(threads >= 1, "parallel_for_blocks: threads is ", threads, ", expected >= 1");
  if (threads == 1 || blocks <= 1) {
    for (int b = 0; b < blocks; ++b) f(b);
    return;
  }
  std::atomic<int> next{0};
  std::exception_ptr error;
  std::mutex error_mutex;
  const auto worker = [&] {
    for (int b; (b = next.fetch_add(1)) < blocks;) {
      try {
        f(b);
      } catch (...) {
        const std::lock_guard<std::mutex> lock(error_mutex);
        if (!error) error = std::current_exception();
        next = blocks;  // stop handing out work
      }
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < std::min(threads, blocks); ++t) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
  if (error) std::rethrow_exception(error);
}

// Sum of term(i) over i in [0, n): fixed blocks of `block` items, summed in block order.
template <class F>
double parallel_sum(int n, int threads, F&& term, int block = 256) {
  const int blocks = (n + block - 1) / block;
  std::vector<double> partial(static_cast<size_t>(std::max(blocks, 0)), 0.0);
  parallel_for_blocks(blocks, threads, [&](int b) {
    double s = 0;
    for (int i = b * block, end = std::min(n, (b + 1) * block); i < end; ++i) s += term(i);
    partial[static_cast<size_t>(b)] = s;
  });
  double total = 0;
  for (double s : partial) total += s;
  return total;
}

}  // namespace minnorm
