#include "dispatcher/farm_timeline.h"

#include <gtest/gtest.h>

namespace reyes::farm {
namespace {

using Clock = FarmTimeline::Clock;
Clock::time_point at(Clock::time_point origin, double seconds) {
  return origin + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds));
}

TEST(FarmTimeline, MapsServerTimesByTheLeastDelayedMessage) {
  const auto origin = Clock::now();
  FarmTimeline t(origin);
  // The server's clock is 100 s behind ours; messages take 5 ms, then 1 ms.
  t.heardFrom("a:1", 2.0, at(origin, 102.005));
  t.bucket("a:1", 1, 7, 0, 1.5, 1.9, false);
  t.heardFrom("a:1", 3.0, at(origin, 103.001));
  const TimelineRecord r = t.record();
  ASSERT_EQ(r.buckets.size(), 1u);
  EXPECT_EQ(r.buckets[0].server, "a:1");
  EXPECT_EQ(r.buckets[0].bucket, 7);
  EXPECT_NEAR(r.buckets[0].start, 101.501, 1e-6);
  EXPECT_NEAR(r.buckets[0].end, 101.901, 1e-6);
}

TEST(FarmTimeline, LeavesOutTilesWithoutTiming) {
  const auto origin = Clock::now();
  FarmTimeline t(origin);
  t.heardFrom("old:1", 0, at(origin, 1));  // a server older than the timeline
  t.bucket("old:1", 1, 0, 0, 0, 0, false);
  t.heardFrom("new:2", 1.0, at(origin, 1));
  t.bucket("new:2", 1, 1, 0, 0, 0, false);      // no start
  t.bucket("new:2", 1, 2, 0, 0.5, 0.4, false);  // ends before it starts
  EXPECT_TRUE(t.record().buckets.empty());
}

TEST(FarmTimeline, MergesCloseSpansOfOneKind) {
  const auto origin = Clock::now();
  FarmTimeline t(origin);
  t.busy("receive", at(origin, 1.0), at(origin, 1.1));
  t.busy("check", at(origin, 1.1), at(origin, 1.2));
  t.busy("receive", at(origin, 1.1005), at(origin, 1.3));  // 0.5 ms after: the same bar
  t.busy("receive", at(origin, 2.0), at(origin, 2.5));     // apart
  const TimelineRecord r = t.record();
  ASSERT_EQ(r.dispatcher.size(), 3u);
  EXPECT_EQ(r.dispatcher[0].what, "receive");
  EXPECT_NEAR(r.dispatcher[0].start, 1.0, 1e-6);
  EXPECT_NEAR(r.dispatcher[0].end, 1.3, 1e-6);
  EXPECT_EQ(r.dispatcher[1].what, "check");
  EXPECT_NEAR(r.dispatcher[2].start, 2.0, 1e-6);
  EXPECT_NEAR(r.dispatcher.at(2).end, 2.5, 1e-6);
  EXPECT_NEAR(r.dispatcherBusySeconds.at("receive"), 0.1 + 0.1995 + 0.5, 1e-6);
}

}  // namespace
}  // namespace reyes::farm
