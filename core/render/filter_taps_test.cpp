#include "core/render/filter_taps.h"

#include <gtest/gtest.h>

#include <cmath>

namespace reyes {
namespace {

// Every sample's taps are the pixels the hider's own rule reaches
// (|x + 0.5 - offset| < radius), weighted as the filter weighs them, up to
// the widest filter the table holds (radius 8: taps start 8 pixels left).
void expectTapsFollowTheFilter(const PixelFilter& filter, const SamplePattern& pattern) {
  const FilterTaps taps(filter, pattern);
  ASSERT_TRUE(taps.available());
  const std::vector<PixelSample>& samples = pattern.all();
  const float rx = filter.xRadius(), ry = filter.yRadius();
  FilterTaps::Reach reach;
  for (uint32_t s = 0; s < samples.size(); ++s) {
    const FilterTaps::Taps t = taps.of(s);
    const float ox = samples[s].offset.x, oy = samples[s].offset.y;
    int firstX = 1000, lastX = -1000, firstY = 1000, lastY = -1000;
    for (int x = -20; x <= 20; ++x)
      if (std::abs(float(x) + 0.5f - ox) < rx) firstX = std::min(firstX, x), lastX = std::max(lastX, x);
    for (int y = -20; y <= 20; ++y)
      if (std::abs(float(y) + 0.5f - oy) < ry) firstY = std::min(firstY, y), lastY = std::max(lastY, y);
    ASSERT_EQ(t.x0, firstX) << "sample " << s;
    ASSERT_EQ(t.columns, lastX - firstX + 1) << "sample " << s;
    ASSERT_EQ(t.y0, firstY) << "sample " << s;
    ASSERT_EQ(t.rows, lastY - firstY + 1) << "sample " << s;
    for (int c = 0; c < t.columns; ++c) ASSERT_EQ(t.wx[c], filter.weightX(float(t.x0 + c) + 0.5f - ox));
    for (int r = 0; r < t.rows; ++r) ASSERT_EQ(t.wy[r], filter.weightY(float(t.y0 + r) + 0.5f - oy));
    reach.x0 = std::min(reach.x0, firstX), reach.x1 = std::max(reach.x1, lastX);
    reach.y0 = std::min(reach.y0, firstY), reach.y1 = std::max(reach.y1, lastY);
  }
  EXPECT_EQ(taps.reach().x0, reach.x0);
  EXPECT_EQ(taps.reach().x1, reach.x1);
  EXPECT_EQ(taps.reach().y0, reach.y0);
  EXPECT_EQ(taps.reach().y1, reach.y1);
}

TEST(FilterTaps, EachSampleReachesThePixelsItsFilterWeighs) {
  const SamplePattern pattern(4, 4, 0, false, false, SampleKind::CorrelatedMultiJitter, 0, 64);
  expectTapsFollowTheFilter(PixelFilter("gaussian", 2, 2), pattern);
  expectTapsFollowTheFilter(PixelFilter("mitchell", 4, 3), pattern);
}

TEST(FilterTaps, TheWidestFilterTheTableHoldsStillFits) {
  const SamplePattern pattern(4, 4, 0, false, false, SampleKind::CorrelatedMultiJitter, 0, 64);
  const PixelFilter widest("box", 16, 16);  // radius 8
  expectTapsFollowTheFilter(widest, pattern);
  EXPECT_EQ(FilterTaps(widest, pattern).reach().x0, -8);
  EXPECT_FALSE(FilterTaps(PixelFilter("box", 17, 17), pattern).available());
}

}  // namespace
}  // namespace reyes
