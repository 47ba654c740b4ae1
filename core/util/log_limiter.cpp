#include "core/util/log_limiter.h"

#include <utility>

namespace reyes {

std::optional<uint64_t> LogLimiter::admit(std::string_view kind, Clock::time_point now) {
  if (shownInWindow_ > 0 && limits_.window != Clock::duration::max() && now - windowStart_ >= limits_.window) {
    shownInWindow_ = 0;
    // Kinds with nothing to report are forgotten; the others start afresh.
    std::erase_if(kinds_, [](const auto& entry) { return entry.second.heldBack == 0; });
    for (auto& [name, state] : kinds_) state.shown = 0;
  }
  if (shownInWindow_ == 0) windowStart_ = now;
  auto it = kinds_.find(kind);
  const bool full = shownInWindow_ >= limits_.total;
  if (it == kinds_.end()) {
    if (full) {
      ++heldBack_;
      return std::nullopt;
    }
    it = kinds_.emplace(std::string(kind), KindState{}).first;
  }
  KindState& state = it->second;
  if (full || state.shown >= limits_.perKind) {
    ++state.heldBack;
    ++heldBack_;
    return std::nullopt;
  }
  ++state.shown;
  ++shownInWindow_;
  heldBack_ -= state.heldBack;
  return std::exchange(state.heldBack, 0);
}

}  // namespace reyes
