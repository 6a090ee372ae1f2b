#pragma once
/// @file
/// The project's one worker pool: fn(worker, index) for every index in
/// [0, count), on `threads` threads (the calling thread is worker 0).
///
/// Indices are handed out in increasing order, each exactly once; a result
/// that must not depend on the schedule is written by index (or by a fixed
/// chunk of indices) and combined by the caller in index order, never in
/// completion order. `worker` lets a caller keep per-thread state (a policy
/// instance, gradient buffers). Once `stop` is set no new index starts.
/// An exception thrown by fn stops the pool and is rethrown here (the one
/// of the lowest index).

#include <algorithm>
#include <atomic>
#include <exception>
#include <thread>
#include <vector>

namespace atc {

template <typename Fn>
void parallel_for(int count, int threads, Fn&& fn, const std::atomic<bool>* stop = nullptr) {
  if (count <= 0) return;
  threads = std::clamp(threads, 1, count);
  std::atomic<int> next{0};
  std::atomic<bool> failed{false};
  std::vector<std::exception_ptr> errors(static_cast<std::size_t>(count));
  const auto work = [&](int worker) {
    for (int i = next++; i < count; i = next++) {
      if ((stop != nullptr && stop->load()) || failed.load()) return;
      try {
        fn(worker, i);
      } catch (...) {
        errors[static_cast<std::size_t>(i)] = std::current_exception();
        failed.store(true);
      }
    }
  };
  {
    std::vector<std::jthread> pool;
    pool.reserve(static_cast<std::size_t>(threads - 1));
    for (int w = 1; w < threads; ++w) pool.emplace_back(work, w);
    work(0);
  }
  for (const std::exception_ptr& e : errors) {
    if (e) std::rethrow_exception(e);
  }
}

}  // namespace atc
