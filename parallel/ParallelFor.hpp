// Runs independent jobs on the machine's cores: job(k) for k in [0, count), each index once.
// The proofs are pure functions of constant inputs (MPFR keeps its numbers per thread), so only
// the caller's result slots are written, one per index. A job that throws stops the others from
// taking new indices; the first exception is rethrown in the caller once every thread is done.
#pragma once

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace cdpr {

// Whether the calling thread runs a job of a parallelFor: a nested one then runs its jobs in
// turn, so that the outer loop (a map's poses) owns the cores instead of multiplying threads.
inline bool& insideParallelJob() {
  thread_local bool inside = false;
  return inside;
}

template <typename Job>
void parallelFor(std::size_t count, const Job& job) {
  const std::size_t workers =
      insideParallelJob()
          ? 1
          : std::min<std::size_t>(count, std::max(1u, std::thread::hardware_concurrency()));
  if (workers <= 1) {
    for (std::size_t k = 0; k < count; ++k) job(k);
    return;
  }
  std::atomic<std::size_t> next{0};
  std::exception_ptr first;
  std::mutex firstMutex;
  auto work = [&] {
    insideParallelJob() = true;
    for (std::size_t k = next++; k < count; k = next++) {
      try {
        job(k);
      } catch (...) {
        const std::lock_guard<std::mutex> lock(firstMutex);
        if (!first) first = std::current_exception();
        next = count;  // no new jobs: the run has failed
      }
    }
  };
  std::vector<std::thread> threads;
  for (std::size_t w = 1; w < workers; ++w) threads.emplace_back(work);
  work();
  insideParallelJob() = false;  // the caller's thread is outside again
  for (auto& t : threads) t.join();
  if (first) std::rethrow_exception(first);
}

}  // namespace cdpr
