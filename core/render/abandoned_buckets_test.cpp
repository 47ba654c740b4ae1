// A render server abandons the buckets other servers rendered: the pieces
// on the border between them are freed, and no tile changes.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <random>
#include <thread>
#include <vector>

#include "core/render/prepared_scene.h"
#include "core/ri/context.h"
#include "core/rib/filesystem.h"
#include "core/rib/parser.h"

namespace reyes {
namespace {

// Large surfaces across many buckets, split and diced over the border
// between the two halves of the frame.
const char* kScene = R"RIB(
Format 128 96 1
PixelSamples 2 2
Projection "perspective" "fov" [45]
Option "limits" "bucketsize" [16 16]
Translate 0 0 6
WorldBegin
LightSource "distantlight" 1 "from" [1 1 -1] "to" [0 0 0]
AttributeBegin Color [1 0.3 0.2] Surface "plastic" Sphere 1.8 -1.8 1.8 360 AttributeEnd
AttributeBegin Translate 1.2 0.5 -1 Color [0.2 0.4 1] Surface "matte" Sphere 1 -1 1 360 AttributeEnd
AttributeBegin Translate -0.3 -1 -0.5 Rotate 60 1 1 0 Surface "metal" Torus 1.5 0.3 0 360 360 AttributeEnd
WorldEnd
)RIB";

bool sameTile(const Tile& a, const Tile& b) {
  return a.bucket == b.bucket && a.weightedColor == b.weightedColor && a.weight == b.weight && a.depth == b.depth;
}

// Runs `body` with the scene sorted, once per frame.
template <class F>
void withScene(F&& body) {
  DiagnosticSink sink;
  bool ran = false;
  RiContext ri(sink, [&](Scene& scene) {
    const FrameContext frame(scene.options, scene.frameNumber, sink);
    body(scene, frame);
    ran = true;
  });
  LocalFileSystem files;
  ASSERT_TRUE(parseRibString(kScene, "<test>", ri, sink, files));
  ASSERT_TRUE(ran);
}

// "This server" owns the left half of the columns; the right half is
// rendered elsewhere and arrives, as finished buckets, in scan order.
bool ownedHere(int bucket, const FrameContext& frame) {
  return bucket % frame.layout.columns() < frame.layout.columns() / 2;
}

// Takes the buckets in `order`, rendering those owned here and abandoning
// the others, beside a scene that renders every bucket in the same order.
// After each bucket the abandoning scene holds no piece the rendering one
// has freed: a piece stops waiting for a bucket rendered elsewhere as soon
// as it is abandoned, whether the piece was split before or after. At the
// end it holds nothing, and its tiles are the other's.
void expectFreedAsSoonAsRenderingEverything(const Scene& scene, const FrameContext& frame,
                                            const std::vector<int>& order) {
  RenderStats stats;
  const PreparedScene full(scene, frame, stats);
  const PreparedScene half(scene, frame, stats, PreparedScene::Pieces::FreedWhenRenderedOrAbandoned);
  for (int b : order) {
    const Tile expected = renderBucket(full, b, stats);
    if (ownedHere(b, frame)) {
      ASSERT_TRUE(half.claim(b));
      EXPECT_FALSE(half.abandon(b)) << "a bucket rendered here is not abandoned";
      EXPECT_FALSE(half.abandoned(b));
      ASSERT_TRUE(sameTile(renderBucket(half, b, stats), expected)) << "bucket " << b;
    } else {
      EXPECT_FALSE(half.abandoned(b));
      EXPECT_TRUE(half.abandon(b));
      EXPECT_TRUE(half.abandoned(b));
      EXPECT_FALSE(half.abandon(b)) << "abandoned once";
    }
    ASSERT_LE(half.piecesHolding(), full.piecesHolding()) << "after bucket " << b;
  }
  EXPECT_EQ(full.piecesHolding(), 0u);
  EXPECT_EQ(half.piecesHolding(), 0u);
}

TEST(AbandonedBuckets, FreeTheBorderPiecesAndChangeNoTile) {
  withScene([](const Scene& scene, const FrameContext& frame) {
    std::vector<int> scan(size_t(frame.layout.count()));
    for (size_t k = 0; k < scan.size(); ++k) scan[k] = int(k);
    expectFreedAsSoonAsRenderingEverything(scene, frame, scan);

    // Without abandoning, the pieces on the border wait to the end: the
    // case the abandoning is for.
    RenderStats stats;
    const PreparedScene keeping(scene, frame, stats);
    for (int b : scan)
      if (ownedHere(b, frame)) renderBucket(keeping, b, stats);
    EXPECT_GT(keeping.piecesHolding(), 0u);

    const PreparedScene half(scene, frame, stats, PreparedScene::Pieces::FreedWhenRenderedOrAbandoned);
    EXPECT_FALSE(half.abandon(-1));
    EXPECT_FALSE(half.abandon(frame.layout.count()));
    EXPECT_FALSE(keeping.abandon(0)) << "not made to abandon";
  });
}

TEST(AbandonedBuckets, AbandonedBeforeTheirPiecesAreSplitOrAfter) {
  // Every abandoned bucket first (no piece split yet: the children must
  // not count them), or last (every piece split: the abandoning walks the
  // children), or shuffled.
  withScene([](const Scene& scene, const FrameContext& frame) {
    std::vector<int> mine, elsewhere;
    for (int b = 0; b < frame.layout.count(); ++b) (ownedHere(b, frame) ? mine : elsewhere).push_back(b);
    std::vector<int> order = elsewhere;
    order.insert(order.end(), mine.begin(), mine.end());
    expectFreedAsSoonAsRenderingEverything(scene, frame, order);
    order = mine;
    order.insert(order.end(), elsewhere.begin(), elsewhere.end());
    expectFreedAsSoonAsRenderingEverything(scene, frame, order);
    std::shuffle(order.begin(), order.end(), std::mt19937(3));
    expectFreedAsSoonAsRenderingEverything(scene, frame, order);
  });
}

TEST(AbandonedBuckets, WhileOtherThreadsRender) {
  // A server's message thread abandons while its render threads split and
  // dice the same pieces.
  withScene([](const Scene& scene, const FrameContext& frame) {
    RenderStats stats;
    const PreparedScene reference(scene, frame, stats);
    std::vector<Tile> expected;
    for (int b = 0; b < frame.layout.count(); ++b) expected.push_back(renderBucket(reference, b, stats));
    for (unsigned seed = 1; seed <= 6; ++seed) {
      const PreparedScene half(scene, frame, stats, PreparedScene::Pieces::FreedWhenRenderedOrAbandoned);
      std::vector<int> mine, elsewhere;
      for (int b = 0; b < frame.layout.count(); ++b) (ownedHere(b, frame) ? mine : elsewhere).push_back(b);
      std::shuffle(elsewhere.begin(), elsewhere.end(), std::mt19937(seed));
      std::vector<Tile> tiles(size_t(frame.layout.count()));
      std::atomic<size_t> next{0};
      auto renderer = [&] {
        RenderStats own;
        for (size_t k; (k = next++) < mine.size();) {
          const int b = mine[k];
          if (half.claim(b)) tiles[size_t(b)] = renderBucket(half, b, own);
        }
      };
      std::thread a(renderer), b(renderer);
      for (int bucket : elsewhere) EXPECT_TRUE(half.abandon(bucket));
      a.join();
      b.join();
      for (int bucket : mine)
        ASSERT_TRUE(sameTile(tiles[size_t(bucket)], expected[size_t(bucket)]))
            << "bucket " << bucket << ", seed " << seed;
      EXPECT_EQ(half.piecesHolding(), 0u) << "seed " << seed;
    }
  });
}

}  // namespace
}  // namespace reyes
