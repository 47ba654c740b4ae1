#include "core/util/log_limiter.h"

#include <gtest/gtest.h>

namespace reyes {
namespace {

using std::chrono::seconds;

TEST(LogLimiter, LetsABurstThroughThenCountsWhatItHolds) {
  LogLimiter limiter({3, INT_MAX, seconds(10)});
  const auto t0 = LogLimiter::Clock::time_point{} + seconds(100);
  for (int i = 0; i < 3; ++i) EXPECT_EQ(limiter.admit("bad", t0), 0u);
  for (int i = 0; i < 1000; ++i) EXPECT_EQ(limiter.admit("bad", t0 + seconds(1)), std::nullopt);
  EXPECT_EQ(limiter.heldBack(), 1000u);
  // A new window: the first line let through says how many were not shown.
  EXPECT_EQ(limiter.admit("bad", t0 + seconds(11)), 1000u);
  EXPECT_EQ(limiter.admit("bad", t0 + seconds(11)), 0u);
  EXPECT_EQ(limiter.heldBack(), 0u);
}

TEST(LogLimiter, QuietPeersAreAlwaysLogged) {
  LogLimiter limiter({2, INT_MAX, seconds(10)});
  auto t = LogLimiter::Clock::time_point{} + seconds(1);
  for (int i = 0; i < 50; ++i, t += seconds(6)) EXPECT_EQ(limiter.admit("once in a while", t), 0u);
}

TEST(LogLimiter, CountsEachKindApartAndCapsTheTotal) {
  LogLimiter limiter({2, 5});  // one window for ever
  for (int i = 0; i < 100; ++i) limiter.admit("a");
  EXPECT_EQ(limiter.admit("b"), 0u);
  EXPECT_EQ(limiter.admit("b"), 0u);
  EXPECT_EQ(limiter.admit("b"), std::nullopt);  // its own two are used
  EXPECT_EQ(limiter.admit("c"), 0u);            // the fifth line in all
  EXPECT_EQ(limiter.admit("d"), std::nullopt);  // none left for anything
  EXPECT_EQ(limiter.heldBack(), 98u + 1 + 1);
}

TEST(LogLimiter, ManyKindsKeepItSmall) {
  // 200,000 kinds, each seen once: only the first `total` are remembered.
  LogLimiter limiter({10, 100});
  int shown = 0;
  for (int i = 0; i < 200000; ++i) shown += limiter.admit("kind " + std::to_string(i)).has_value();
  EXPECT_EQ(shown, 100);
  EXPECT_EQ(limiter.heldBack(), 199900u);
}

}  // namespace
}  // namespace reyes
