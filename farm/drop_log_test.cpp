#include "farm/drop_log.h"

#include <gtest/gtest.h>

namespace reyes::farm {
namespace {

using std::chrono::seconds;

TEST(DropLog, LetsABurstThroughThenSaysHowManyItHeld) {
  DropLog log(3, seconds(10));
  const auto t0 = LogLimiter::Clock::time_point{} + seconds(100);
  for (int i = 0; i < 3; ++i) EXPECT_EQ(log.admit("bad", t0), "bad");
  for (int i = 0; i < 1000; ++i) EXPECT_EQ(log.admit("bad", t0 + seconds(1)), "");
  EXPECT_EQ(log.admit("worse", t0 + seconds(11)), "worse (and 1000 more dropped messages not shown)");
  EXPECT_EQ(log.admit("bad", t0 + seconds(11)), "bad");
}

}  // namespace
}  // namespace reyes::farm
