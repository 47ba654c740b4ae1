#include "dispatcher/bucket_order.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <vector>

#include "dispatcher/bucket_scheduler.h"

namespace reyes::farm {
namespace {

TEST(HilbertBucketOrder, VisitsEveryBucketOnceInAnyGrid) {
  for (auto [columns, rows] : {std::pair{1, 1}, {80, 45}, {7, 3}, {3, 9}, {16, 16}}) {
    const std::vector<int> order = hilbertBucketOrder(columns, rows);
    ASSERT_EQ(order.size(), size_t(columns * rows));
    std::vector<int> seen(order.size(), 0);
    for (int b : order) {
      ASSERT_GE(b, 0);
      ASSERT_LT(b, columns * rows);
      ++seen[size_t(b)];
    }
    for (int n : seen) EXPECT_EQ(n, 1);
  }
}

TEST(HilbertBucketOrder, StepsToANeighbourOnASquare) {
  const int side = 16;
  const std::vector<int> order = hilbertBucketOrder(side, side);
  for (size_t k = 1; k < order.size(); ++k) {
    const int dx = std::abs(order[k] % side - order[k - 1] % side), dy = std::abs(order[k] / side - order[k - 1] / side);
    EXPECT_EQ(dx + dy, 1) << "step " << k;
  }
}

TEST(HilbertBucketOrder, RunsAreCompactPatchesNotStrips) {
  // A quarter of an 80 x 45 frame taken in order spans far fewer rows than a
  // quarter in scan order (which is 80 wide): its outline, where grids are
  // shared with other servers, is shorter.
  const int columns = 80, rows = 45;
  const std::vector<int> order = hilbertBucketOrder(columns, rows);
  const size_t quarter = order.size() / 4;
  int minX = columns, maxX = 0, minY = rows, maxY = 0;
  for (size_t k = 0; k < quarter; ++k) {
    minX = std::min(minX, order[k] % columns), maxX = std::max(maxX, order[k] % columns);
    minY = std::min(minY, order[k] / columns), maxY = std::max(maxY, order[k] / columns);
  }
  EXPECT_LT(maxX - minX + 1, columns);
  EXPECT_LT((maxX - minX + 1) + (maxY - minY + 1), columns);
}

TEST(BucketScheduler, FollowsTheGivenOrder) {
  const std::vector<int> order{3, 1, 0, 2};
  BucketScheduler s(4, {}, order);
  for (int b : order) EXPECT_EQ(s.next(7), b);
  for (int b : order) EXPECT_TRUE(s.finish(b));
  EXPECT_TRUE(s.complete());
  EXPECT_EQ(s.next(7), -1);
}

}  // namespace
}  // namespace reyes::farm
