#pragma once
// The log of network messages a process dropped: a peer sending garbage in a
// loop gets at most 20 lines per 10 s (core/util/log_limiter.h, the rule
// RIB diagnostics are collapsed by too); the next line says how many were
// not shown.
#include <string>

#include "core/util/log_limiter.h"

namespace reyes::farm {

class DropLog {
 public:
  explicit DropLog(int burst = 20, LogLimiter::Clock::duration window = std::chrono::seconds(10))
      : limiter_({burst, burst, window}) {}

  // The line to log for `message` now, or empty when it is held back.
  std::string admit(const std::string& message, LogLimiter::Clock::time_point now = LogLimiter::Clock::now());

 private:
  LogLimiter limiter_;
};

}  // namespace reyes::farm
