#include "farm/log_limiter.h"

#include <gtest/gtest.h>

namespace reyes::farm {
namespace {

using std::chrono::seconds;

TEST(LogLimiter, LetsABurstThroughThenCountsWhatItHolds) {
  LogLimiter limiter(3, seconds(10));
  const auto t0 = LogLimiter::Clock::time_point{} + seconds(100);
  for (int i = 0; i < 3; ++i) EXPECT_EQ(limiter.admit("bad", t0), "bad");
  for (int i = 0; i < 1000; ++i) EXPECT_EQ(limiter.admit("bad", t0 + seconds(1)), "");
  // A new window: the first line says how many were not shown.
  EXPECT_EQ(limiter.admit("bad", t0 + seconds(11)), "bad (and 1000 more dropped messages not shown)");
  EXPECT_EQ(limiter.admit("bad", t0 + seconds(11)), "bad");
}

TEST(LogLimiter, QuietPeersAreAlwaysLogged) {
  LogLimiter limiter(2, seconds(10));
  auto t = LogLimiter::Clock::time_point{} + seconds(1);
  for (int i = 0; i < 50; ++i, t += seconds(6)) EXPECT_EQ(limiter.admit("once in a while", t), "once in a while");
}

}  // namespace
}  // namespace reyes::farm
