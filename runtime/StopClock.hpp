// The wall clock of one long computation against its limit, and the stop asked from outside it.
// Every long loop (the cover's tubes, the search's boxes, the vertices, the starts of a
// multistart, an optimiser's iterations) asks `expired()` where it would read its clock, so that
// an interruption (SIGINT, in the commands that write files as they go) ends the work as a time
// limit would, within one step, and says so by name.
#pragma once

#include <atomic>
#include <chrono>

namespace cdpr {

// Set by a signal handler (a lock-free atomic is safe there), read by every StopClock.
inline std::atomic<bool> stopAsked{false};
static_assert(std::atomic<bool>::is_always_lock_free, "the stop flag is set in a signal handler");

inline bool stopRequested() { return stopAsked.load(std::memory_order_relaxed); }

class StopClock {
 public:
  // `seconds`: the limit of the computation, from now.
  explicit StopClock(double seconds)
      : seconds_(seconds), started_(std::chrono::steady_clock::now()) {}

  double elapsed() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count();
  }
  double limit() const { return seconds_; }
  double remaining() const { return seconds_ - elapsed(); }
  bool expired() const { return stopRequested() || elapsed() > seconds_; }
  // What ended the work, once `expired()`: "interrupted" or "time limit" (`reached`: as a
  // sentence, "interrupted" or "time limit reached").
  const char* why() const { return stopRequested() ? "interrupted" : "time limit"; }
  const char* reached() const { return stopRequested() ? "interrupted" : "time limit reached"; }

 private:
  double seconds_;
  std::chrono::steady_clock::time_point started_;
};

}  // namespace cdpr
