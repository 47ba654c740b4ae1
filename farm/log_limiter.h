#pragma once
// Caps how often a process logs messages it dropped: a peer sending garbage
// in a loop must not fill the disk with log lines or spend the CPU on them.
// At most `burst` lines per `window`; the rest are counted, and the next
// line allowed says how many were not shown.
#include <chrono>
#include <cstdint>
#include <string>

namespace reyes::farm {

class LogLimiter {
 public:
  using Clock = std::chrono::steady_clock;
  explicit LogLimiter(int burst = 20, Clock::duration window = std::chrono::seconds(10))
      : burst_(burst), window_(window) {}

  // The line to log for `message` now, or empty when it is suppressed.
  std::string admit(const std::string& message, Clock::time_point now = Clock::now());

 private:
  int burst_;
  Clock::duration window_;
  Clock::time_point windowStart_{};
  int logged_ = 0;           // lines logged in this window
  uint64_t suppressed_ = 0;  // lines not logged since the last one that was
};

}  // namespace reyes::farm
