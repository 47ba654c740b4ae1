#pragma once
// Collapses repeated log lines: a scene or a network peer repeating one
// mistake in a loop must not fill the disk with lines or spend the CPU on
// them. Of each kind, at most `perKind` lines per window are let through,
// and at most `total` of all kinds; the rest are counted. The next line of a
// kind let through carries the count of its lines held back before it.
// Not thread-safe: its owner serializes the calls.
#include <chrono>
#include <climits>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <string_view>

namespace reyes {

class LogLimiter {
 public:
  using Clock = std::chrono::steady_clock;
  struct Limits {
    int perKind = 20;
    int total = INT_MAX;
    // A window starts at the first line let through; max(): one window for ever.
    Clock::duration window = Clock::duration::max();
  };

  LogLimiter() = default;
  explicit LogLimiter(Limits limits) : limits_(limits) {}

  // Whether to log a line of `kind` now: nullopt when it is held back, else
  // how many lines of that kind were held back since the last one let through.
  std::optional<uint64_t> admit(std::string_view kind, Clock::time_point now = Clock::now());

  // Lines held back and not yet reported by a line let through.
  uint64_t heldBack() const { return heldBack_; }

 private:
  struct KindState {
    int shown = 0;          // in this window
    uint64_t heldBack = 0;  // since its last line let through
  };

  Limits limits_;
  Clock::time_point windowStart_{};
  int shownInWindow_ = 0;
  // Only kinds that had a line let through: the map stays within `total`
  // entries per window whatever the input. Lines of other kinds held back
  // are counted in heldBack_ alone.
  std::map<std::string, KindState, std::less<>> kinds_;
  uint64_t heldBack_ = 0;
};

}  // namespace reyes
