#include "farm/tile_codec.h"

#include <gtest/gtest.h>

namespace reyes::farm {
namespace {

Tile sampleTile(bool depth) {
  Tile t;
  t.bucket = 7;
  t.rect = {2, 3, 6, 5};  // 4 x 2
  t.bucketRect = {3, 3, 5, 4};
  for (int i = 0; i < 8; ++i) {
    t.weight.push_back(0.25f * float(i));
    for (int c = 0; c < 4; ++c) t.weightedColor.push_back(float(i * 4 + c) / 3.0f);
  }
  if (depth) t.depth = {1.5f, 2.5f};
  return t;
}

TEST(TileCodec, RoundTripsExactly) {
  for (bool depth : {false, true}) {
    const Tile t = sampleTile(depth);
    wire::Tile w;
    tileToWire(t, &w);
    std::string error;
    auto back = tileFromWire(w, &error);
    ASSERT_TRUE(back) << error;
    EXPECT_EQ(back->bucket, 7);
    EXPECT_EQ(back->rect.x1, 6);
    EXPECT_EQ(back->weightedColor, t.weightedColor);
    EXPECT_EQ(back->weight, t.weight);
    EXPECT_EQ(back->depth, t.depth);
  }
}

TEST(TileCodec, RefusesArraysThatDoNotMatchTheRectangle) {
  wire::Tile w;
  tileToWire(sampleTile(true), &w);
  std::string error;
  wire::Tile shortColor = w;
  shortColor.mutable_weighted_color()->pop_back();
  EXPECT_FALSE(tileFromWire(shortColor, &error));
  wire::Tile wider = w;
  wider.mutable_rect()->set_x1(7);
  EXPECT_FALSE(tileFromWire(wider, &error));
  wire::Tile badDepth = w;
  badDepth.set_depth(std::string(12, '\0'));
  EXPECT_FALSE(tileFromWire(badDepth, &error));
}

TEST(TileCodec, RefusesImpossibleRectangles) {
  wire::Tile w;
  tileToWire(sampleTile(false), &w);
  std::string error;
  wire::Tile inverted = w;
  inverted.mutable_rect()->set_x0(10);
  EXPECT_FALSE(tileFromWire(inverted, &error));
  EXPECT_NE(error.find("impossible"), std::string::npos);
  wire::Tile huge = w;
  huge.mutable_rect()->set_x0(-2000000000);
  huge.mutable_rect()->set_x1(2000000000);
  EXPECT_FALSE(tileFromWire(huge, &error));
  wire::Tile badBucket = w;
  badBucket.set_bucket(0xFFFFFFFFu);
  EXPECT_FALSE(tileFromWire(badBucket, &error));
}

}  // namespace
}  // namespace reyes::farm
