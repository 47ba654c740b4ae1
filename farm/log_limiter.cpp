#include "farm/log_limiter.h"

namespace reyes::farm {

std::string LogLimiter::admit(const std::string& message, Clock::time_point now) {
  if (logged_ == 0 || now - windowStart_ >= window_) {
    windowStart_ = now;
    logged_ = 0;
  }
  if (logged_ >= burst_) {
    ++suppressed_;
    return {};
  }
  ++logged_;
  if (suppressed_ == 0) return message;
  std::string line = message + " (and " + std::to_string(suppressed_) + " more dropped messages not shown)";
  suppressed_ = 0;
  return line;
}

}  // namespace reyes::farm
