#include "dispatcher/bucket_scheduler.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <set>

namespace reyes::farm {
namespace {

TEST(BucketScheduler, OneServerTakesBucketsRowByRow) {
  BucketScheduler s(3, 2);
  for (int b = 0; b < 6; ++b) EXPECT_EQ(s.next(1), b);
  for (int b = 0; b < 6; ++b) EXPECT_TRUE(s.finish(b));
  EXPECT_TRUE(s.complete());
  EXPECT_EQ(s.next(1), -1);
}

TEST(BucketScheduler, ASecondServerTakesTheRightHalfFromTheFirstsRow) {
  BucketScheduler s(8, 4);
  EXPECT_EQ(s.next(1), 0);
  EXPECT_EQ(s.next(1), 1);
  // Server 1 has taken only buckets of the left half of row 0: server 2
  // takes columns 4-7 from row 0 down, server 1 keeps columns 0-3.
  EXPECT_EQ(s.next(2), 4);
  EXPECT_EQ(s.next(2), 5);
  for (int c = 2; c < 4; ++c) EXPECT_EQ(s.next(1), c);
  EXPECT_EQ(s.next(1), 1 * 8 + 0);
  EXPECT_EQ(s.next(2), 6);
}

TEST(BucketScheduler, ASecondServerTakesTheRightHalfBelowTheFirstsRowOnceItIsPastItsMiddle) {
  BucketScheduler s(8, 4);
  for (int c = 0; c < 5; ++c) EXPECT_EQ(s.next(1), c);
  // Server 1 holds bucket 4 of the right half: it finishes row 0 and keeps
  // columns 0-3 below it.
  EXPECT_EQ(s.next(2), 1 * 8 + 4);
  EXPECT_EQ(s.next(2), 1 * 8 + 5);
  for (int c = 5; c < 8; ++c) EXPECT_EQ(s.next(1), c);
  EXPECT_EQ(s.next(1), 1 * 8 + 0);
}

TEST(BucketScheduler, ServersStartingTogetherAllStartOnTheFirstRow) {
  // Four servers with credit for 3 buckets each, handed out together, take
  // four strips of two columns from row 0 down: each its own rectangle.
  BucketScheduler s(8, 8);
  const auto given = s.handOut({{1, 3, 1}, {2, 3, 1}, {3, 3, 1}, {4, 3, 1}});
  ASSERT_EQ(given.size(), 4u);
  std::set<int> first;
  for (const auto& buckets : given) {
    ASSERT_EQ(buckets.size(), 3u);
    first.insert(buckets[0]);
    const int column = buckets[0] % 8;
    EXPECT_EQ(buckets[1], buckets[0] + 1) << "a strip is two columns wide";
    EXPECT_EQ(buckets[2], 8 + column) << "then the strip's next row";
  }
  EXPECT_EQ(first, (std::set<int>{0, 2, 4, 6}));
}

TEST(BucketScheduler, HandOutStopsAtEachCreditAndWhenNothingIsLeft) {
  BucketScheduler s(2, 2);
  const auto given = s.handOut({{1, 3, 1}, {2, 3, 1}});
  EXPECT_EQ(given[0].size() + given[1].size(), 4u);
  const auto none = s.handOut({{1, 3, 1}});
  ASSERT_EQ(none.size(), 1u);
  EXPECT_TRUE(none[0].empty()) << "every bucket is held: no duplicate while it holds its limit";
}

struct Assignment {
  std::map<uint64_t, std::vector<int>> byServer;
  std::set<int> handed;
};

// Servers 1..n asking for `batch` buckets in turn and finishing them.
Assignment renderAll(BucketScheduler& s, uint64_t n, int batch) {
  Assignment a;
  for (int round = 0; round < 100000 && !s.complete(); ++round)
    for (uint64_t server = 1; server <= n; ++server)
      for (int k = 0; k < batch; ++k) {
        const int b = s.next(server);
        if (b < 0) continue;
        EXPECT_TRUE(a.handed.insert(b).second) << "bucket " << b << " handed out twice";
        a.byServer[server].push_back(b);
        s.finish(b);
      }
  return a;
}

TEST(BucketScheduler, ServersGetRectanglesAndEveryBucketOnce) {
  const int columns = 80, rows = 45;
  BucketScheduler s(columns, rows);
  const Assignment a = renderAll(s, 8, 4);
  EXPECT_TRUE(s.complete());
  EXPECT_EQ(a.handed.size(), size_t(columns * rows));
  // Neighbouring buckets of different servers: the rectangles' sides only.
  std::vector<uint64_t> owner(size_t(columns * rows));
  for (auto& [server, buckets] : a.byServer)
    for (int b : buckets) owner[size_t(b)] = server;
  int shared = 0;
  for (int y = 0; y < rows; ++y)
    for (int x = 0; x < columns; ++x) {
      const uint64_t o = owner[size_t(y * columns + x)];
      if (x + 1 < columns && owner[size_t(y * columns + x + 1)] != o) ++shared;
      if (y + 1 < rows && owner[size_t((y + 1) * columns + x)] != o) ++shared;
    }
  // Four strips cut across make 4 x 2 rectangles: 3 sides of 45 buckets and
  // one of 80 (215). The rectangles' ends, cut up as idle servers steal
  // them, add a little (219 here; 343 when the first server kept all of the
  // first row). Buckets dealt round-robin would share ~7000.
  EXPECT_LE(shared, 3 * rows + columns + columns / 4);
  // Every server works down the image: its buckets' rows go back up only
  // when it takes over part of another's rectangle.
  for (auto& [server, buckets] : a.byServer) {
    EXPECT_GT(buckets.size(), size_t(columns * rows / 8 / 2)) << "server " << server << " got too little";
    int backwards = 0;
    for (size_t i = 1; i < buckets.size(); ++i) backwards += buckets[i] / columns < buckets[i - 1] / columns;
    EXPECT_LE(backwards, 6) << "server " << server;
  }
}

TEST(BucketScheduler, RowsCompleteWhileTheFrameRenders) {
  // Four servers at the same speed: when half the buckets are done, the top
  // third of the rows is complete, so the image can be written as it goes.
  const int columns = 40, rows = 30;
  BucketScheduler s(columns, rows);
  std::vector<bool> finished(size_t(columns * rows), false);
  int done = 0;
  while (done < columns * rows / 2)
    for (uint64_t server = 1; server <= 4; ++server) {
      const int b = s.next(server);
      ASSERT_GE(b, 0);
      s.finish(b);
      finished[size_t(b)] = true;
      ++done;
    }
  int completeRows = 0;
  while (completeRows < rows && std::all_of(finished.begin() + completeRows * columns,
                                            finished.begin() + (completeRows + 1) * columns, [](bool f) { return f; }))
    ++completeRows;
  EXPECT_GE(completeRows, rows / 3);
}

TEST(BucketScheduler, ALostServersBucketsGoToOthers) {
  BucketScheduler s(5, 2);
  const int a = s.next(1), b = s.next(1);
  const int c = s.next(2);  // steals half of server 1's rectangle: columns 2-4
  EXPECT_EQ(c, 2);
  s.finish(a);
  EXPECT_EQ(s.lose(1), 1) << "it held b, unfinished";
  EXPECT_EQ(s.lose(1), 0) << "lost already";
  std::set<int> rest;
  for (int x = s.next(2); x >= 0; x = s.next(2)) {
    rest.insert(x);
    s.finish(x);
  }
  s.finish(c);
  EXPECT_TRUE(rest.count(b)) << "the lost server's unfinished bucket is handed out again";
  EXPECT_TRUE(s.complete());
}

TEST(BucketScheduler, ALostServersRectangleGoesWholeToTheNextIdleServer) {
  BucketScheduler s(8, 8);
  s.next(1);
  const int first = s.next(2);  // the right half below row 0
  s.lose(2);
  EXPECT_EQ(s.next(3), first);
  EXPECT_EQ(s.next(3), first + 1);
}

TEST(BucketScheduler, EndOfFrameDuplicatesOutstandingBucketsOnce) {
  BucketScheduler s(2, 1);
  EXPECT_EQ(s.next(1), 0);
  EXPECT_EQ(s.next(2), 1);
  // Nothing new is left: idle servers get the others' outstanding buckets,
  // the one handed out last first.
  EXPECT_EQ(s.next(3, 2), 1);
  EXPECT_EQ(s.next(3, 2), 0);
  EXPECT_EQ(s.next(4, 2), -1) << "a bucket is duplicated at most once";
  EXPECT_TRUE(s.finish(1));
  EXPECT_FALSE(s.finish(1)) << "the late duplicate is recognised";
}

TEST(BucketScheduler, DuplicatesOnlyWhatAnIdleServerCanStartNow) {
  BucketScheduler s(4, 1);
  for (int b = 0; b < 4; ++b) EXPECT_EQ(s.next(1, 1), b);
  EXPECT_EQ(s.next(2, 1), 3) << "server 2 is idle: it gets one duplicate, the one server 1 reaches last";
  EXPECT_EQ(s.next(2, 1), -1) << "...and no more while it holds one";
  EXPECT_EQ(s.holders(3), (std::set<BucketScheduler::ServerId>{1, 2}));
  EXPECT_TRUE(s.finish(3));
  EXPECT_TRUE(s.holders(3).empty());
  EXPECT_EQ(s.next(2, 1), 2) << "its duplicate answered, it gets the next from the end";
}

TEST(BucketScheduler, SkipsBucketsAlreadyDone) {
  BucketScheduler s(3, 2, {true, false, true, true, false, true});
  EXPECT_EQ(s.remaining(), 2);
  EXPECT_EQ(s.next(1), 1);
  EXPECT_EQ(s.next(1), 4);
  EXPECT_EQ(s.next(1), -1);
}

TEST(BucketScheduler, KnowsWhoWasAskedForWhat) {
  BucketScheduler s(2, 2);
  const int b = s.next(1);
  EXPECT_TRUE(s.isHeldBy(b, 1));
  EXPECT_FALSE(s.isHeldBy(b, 2));
  s.lose(1);
  EXPECT_FALSE(s.isHeldBy(b, 1));
}

TEST(BucketScheduler, OneColumnOrOneRowIsSplitInHalves) {
  BucketScheduler column(1, 10);
  EXPECT_EQ(column.next(1), 0);
  EXPECT_EQ(column.next(2), 5) << "the second half of rows 1-9";
  BucketScheduler row(10, 1);
  EXPECT_EQ(row.next(1), 0);
  EXPECT_EQ(row.next(2), 5) << "the second half of columns 1-9";
}

TEST(BucketScheduler, AFailedBucketGoesToAnotherServerNeverBack) {
  BucketScheduler s(2, 1);
  EXPECT_EQ(s.next(1), 0);
  EXPECT_EQ(s.next(1), 1);
  EXPECT_EQ(s.fail(0, 1), 1u);
  EXPECT_FALSE(s.isHeldBy(0, 1));
  EXPECT_TRUE(s.hasFailedOn(0, 1));
  // Not back to the server it failed on, not even as a duplicate.
  EXPECT_EQ(s.next(1, 4), -1);
  EXPECT_EQ(s.next(2), 0);
  EXPECT_EQ(s.fail(0, 2), 2u);
  EXPECT_EQ(s.next(2, 4), 1) << "the other bucket, duplicated";
  EXPECT_EQ(s.next(3), 0);
  EXPECT_TRUE(s.finish(0));
  EXPECT_TRUE(s.finish(1));
  EXPECT_TRUE(s.complete());
}

TEST(BucketScheduler, AFailedBucketOfALostServerStillSkipsIt) {
  BucketScheduler s(1, 1);
  EXPECT_EQ(s.next(1), 0);
  EXPECT_EQ(s.next(2, 1), 0) << "duplicated at the end of the frame";
  EXPECT_EQ(s.fail(0, 1), 1u);
  s.lose(2);
  EXPECT_EQ(s.next(1, 4), -1);
  EXPECT_EQ(s.next(3), 0);
}

}  // namespace
}  // namespace reyes::farm
