#include "dispatcher/bucket_scheduler.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>

namespace reyes::farm {
namespace {

TEST(BucketScheduler, OneServerTakesBucketsInOrder) {
  BucketScheduler s(5);
  for (int b = 0; b < 5; ++b) EXPECT_EQ(s.next(1), b);
  for (int b = 0; b < 5; ++b) EXPECT_TRUE(s.finish(b));
  EXPECT_TRUE(s.complete());
  EXPECT_EQ(s.next(1), -1);
}

TEST(BucketScheduler, ServersGetContiguousRunsAndEveryBucketOnce) {
  BucketScheduler s(100);
  std::map<uint64_t, std::vector<int>> got;
  std::set<int> handed;
  // Three servers, each asking for two buckets at a time, finishing them.
  for (int round = 0; round < 100 && !s.complete(); ++round)
    for (uint64_t server = 1; server <= 3; ++server)
      for (int k = 0; k < 2; ++k) {
        const int b = s.next(server);
        if (b < 0) continue;
        EXPECT_TRUE(handed.insert(b).second) << "bucket " << b << " handed out twice";
        got[server].push_back(b);
        s.finish(b);
      }
  EXPECT_TRUE(s.complete());
  EXPECT_EQ(handed.size(), 100u);
  for (auto& [server, buckets] : got) {
    // Few jumps: a server's buckets are runs of neighbours.
    int jumps = 0;
    for (size_t i = 1; i < buckets.size(); ++i) jumps += buckets[i] != buckets[i - 1] + 1;
    EXPECT_LE(jumps, 4) << "server " << server;
  }
}

TEST(BucketScheduler, ALostServersBucketsGoToOthers) {
  BucketScheduler s(10);
  const int a = s.next(1), b = s.next(1);
  const int c = s.next(2);  // steals half of server 1's run
  EXPECT_GE(c, 5);
  s.finish(a);
  s.lose(1);
  std::set<int> rest;
  for (int x = s.next(2); x >= 0; x = s.next(2)) {
    rest.insert(x);
    s.finish(x);
  }
  s.finish(c);
  EXPECT_TRUE(rest.count(b)) << "the lost server's unfinished bucket is handed out again";
  EXPECT_TRUE(s.complete());
}

TEST(BucketScheduler, EndOfFrameDuplicatesOutstandingBucketsOnce) {
  BucketScheduler s(2);
  EXPECT_EQ(s.next(1), 0);
  EXPECT_EQ(s.next(2), 1);
  // Nothing new is left: idle servers get the others' outstanding buckets.
  EXPECT_EQ(s.next(3), 0);
  EXPECT_EQ(s.next(3), 1);
  EXPECT_EQ(s.next(4), -1) << "a bucket is duplicated at most once";
  EXPECT_TRUE(s.finish(1));
  EXPECT_FALSE(s.finish(1)) << "the late duplicate is recognised";
}

TEST(BucketScheduler, SkipsBucketsAlreadyDone) {
  BucketScheduler s(6, {true, false, true, true, false, true});
  EXPECT_EQ(s.remaining(), 2);
  EXPECT_EQ(s.next(1), 1);
  EXPECT_EQ(s.next(1), 4);
  EXPECT_EQ(s.next(1), -1);
}

}  // namespace
}  // namespace reyes::farm

namespace reyes::farm {
namespace {

TEST(BucketScheduler, KnowsWhoWasAskedForWhat) {
  BucketScheduler s(4);
  const int b = s.next(1);
  EXPECT_TRUE(s.isHeldBy(b, 1));
  EXPECT_FALSE(s.isHeldBy(b, 2));
  s.lose(1);
  EXPECT_FALSE(s.isHeldBy(b, 1));
}

}  // namespace
}  // namespace reyes::farm
