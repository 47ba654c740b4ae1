#include "farm/drop_log.h"

namespace reyes::farm {

std::string DropLog::admit(const std::string& message, LogLimiter::Clock::time_point now) {
  // One kind: every dropped message counts against the same burst.
  const std::optional<uint64_t> heldBack = limiter_.admit("dropped", now);
  if (!heldBack) return {};
  if (*heldBack == 0) return message;
  return message + " (and " + std::to_string(*heldBack) + " more dropped messages not shown)";
}

}  // namespace reyes::farm
