// The architecture's invariants: a tile is a pure function of the scene and
// the bucket index; assembly is canonical.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <random>
#include <thread>

#include "core/film/film.h"
#include "core/render/hider.h"
#include "core/render/prepared_scene.h"
#include "core/render/render_rib.h"
#include "core/ri/context.h"
#include "core/rib/filesystem.h"
#include "core/rib/parser.h"

namespace reyes {
namespace {

// Overlapping transparent and opaque primitives of several kinds (a NuPatch
// with a hole trimmed in it among them), a wide filter with negative lobes,
// and buckets smaller than the filter.
const char* kScene = R"RIB(
Format 96 72 1
PixelSamples 3 3
PixelFilter "catmull-rom" 4 4
Projection "perspective" "fov" [45]
Option "limits" "bucketsize" [8 8]
Translate 0 0 6
WorldBegin
LightSource "ambientlight" 1 "intensity" [0.2]
LightSource "distantlight" 2 "from" [1 1 -1] "to" [0 0 0]
AttributeBegin Color [1 0.3 0.2] Surface "plastic" Sphere 1.5 -1.5 1.5 360 AttributeEnd
AttributeBegin Translate 1 0.5 -1 Opacity [0.5 0.5 0.5] Color [0.2 0.4 1] Surface "matte" Sphere 1 -1 1 360 AttributeEnd
AttributeBegin Translate -1.5 -1 -0.5 Rotate 60 1 1 0 Surface "metal" Torus 0.8 0.25 0 360 360 AttributeEnd
AttributeBegin Translate 0 0 2 Color [0.5 0.8 0.5] Polygon "P" [-5 -4 0  -5 4 0  5 4 0  5 -4 0] AttributeEnd
AttributeBegin Translate -2.5 0.2 -1.5 Rotate 30 1 0 0 Scale 2 2 1 Color [1 1 0.2] Surface "matte"
  TrimCurve [1 1] [2 3] [0 0 1 2 3 4 4  0 0 0 .25 .25 .5 .5 .75 .75 1 1 1] [0 0] [4 1] [5 9]
    [0.05 0.95 0.95 0.05 0.05 0.8 0.565685 0.5 0.141421 0.2 0.141421 0.5 0.565685 0.8]
    [0.05 0.05 0.95 0.95 0.05 0.5 0.565685 0.8 0.565685 0.5 0.141421 0.2 0.141421 0.5]
    [1 1 1 1 1 1 0.707107 1 0.707107 1 0.707107 1 0.707107 1]
  NuPatch 3 3 [0 0 0 1 1 1] 0 1 3 3 [0 0 0 1 1 1] 0 1
    "P" [0 0 0  0.5 0 0.3  1 0 0  0 0.5 0.3  0.5 0.5 0.8  1 0.5 0.3  0 1 0  0.5 1 0.3  1 1 0]
AttributeEnd
WorldEnd
)RIB";

FilmImage render(int threads, int bucketSize = 0) {
  DiagnosticSink sink;
  RibRenderResult r = renderRibText(kScene, sink, threads, bucketSize);
  EXPECT_EQ(sink.errorCount(), 0);
  EXPECT_EQ(r.frames.size(), 1u);
  return r.frames.at(0).image;
}

bool identical(const FilmImage& a, const FilmImage& b) {
  return a.rgba.size() == b.rgba.size() && std::equal(a.rgba.begin(), a.rgba.end(), b.rgba.begin());
}

TEST(Invariants, ThreadCountChangesNoBit) {
  const FilmImage one = render(1);
  EXPECT_TRUE(identical(one, render(2)));
  EXPECT_TRUE(identical(one, render(4)));
  // Something was rendered.
  EXPECT_GT(*std::max_element(one.rgba.begin(), one.rgba.end()), 0.1f);
}

TEST(Invariants, TilesAssembledInShuffledOrderGiveTheSameImage) {
  const FilmImage reference = render(1);
  DiagnosticSink sink;
  std::vector<Tile> tiles;
  std::unique_ptr<FrameContext> frame;
  RiContext ri(sink, [&](Scene& scene) {
    frame = std::make_unique<FrameContext>(scene.options, scene.frameNumber, sink);
    RenderStats stats;
    PreparedScene prepared(scene, *frame, stats);
    // Render the buckets in a scrambled order too: a tile must not depend on
    // which buckets were rendered before it.
    std::vector<int> order(size_t(frame->layout.count()));
    for (size_t k = 0; k < order.size(); ++k) order[k] = int(k);
    std::shuffle(order.begin(), order.end(), std::mt19937(5));
    for (int b : order) tiles.push_back(renderBucket(prepared, b, stats));
  });
  LocalFileSystem files;
  ASSERT_TRUE(parseRibString(kScene, "<test>", ri, sink, files));
  ASSERT_TRUE(frame);
  std::shuffle(tiles.begin(), tiles.end(), std::mt19937(9));
  Film film(frame->camera.xResolution(), frame->camera.yResolution(), frame->camera.cropRect(), frame->layout.count(),
            false);
  for (Tile& t : tiles) ASSERT_TRUE(film.add(std::move(t)));
  ASSERT_TRUE(film.complete());
  EXPECT_TRUE(identical(reference, film.resolve(1, 1)));
}

bool sameTile(const Tile& a, const Tile& b) {
  return a.bucket == b.bucket && a.weightedColor == b.weightedColor && a.weight == b.weight && a.depth == b.depth;
}

TEST(Invariants, ABucketAskedForAgainGivesTheSameTileFromASceneThatKeepsItsPieces) {
  // A render server that rejoins mid-frame can be asked again for buckets
  // it rendered: the scene that freed their pieces claims each bucket once,
  // a second sorting that keeps its pieces renders it again, tile for tile.
  DiagnosticSink sink;
  bool checked = false;
  RiContext ri(sink, [&](Scene& scene) {
    const FrameContext frame(scene.options, scene.frameNumber, sink);
    RenderStats stats;
    PreparedScene first(scene, frame, stats), again(scene, frame, stats, PreparedScene::Pieces::Kept);
    EXPECT_FALSE(first.keepsPieces());
    std::vector<Tile> tiles;
    for (int b = 0; b < frame.layout.count(); ++b) {
      EXPECT_TRUE(first.claim(b));
      tiles.push_back(renderBucket(first, b, stats));
      EXPECT_FALSE(first.claim(b)) << "claimed once";
    }
    for (int round = 0; round < 2; ++round)
      for (int b = frame.layout.count() - 1; b >= 0; --b)
        ASSERT_TRUE(sameTile(renderBucket(again, b, stats), tiles[size_t(b)])) << "bucket " << b << ", round " << round;
    checked = true;
  });
  LocalFileSystem files;
  ASSERT_TRUE(parseRibString(kScene, "<test>", ri, sink, files));
  EXPECT_TRUE(checked);
}

TEST(Invariants, ABucketsTileDoesNotDependOnWhatItsThreadRenderedBefore) {
  // Transparent layers, a solid's surfaces, a moving sphere and a lens fill
  // every per-sample array of a bucket's hider; nothing of one bucket may
  // reach the next a thread renders (anything a thread keeps between
  // buckets, say to save allocations, must be emptied first).
  const std::string scene = R"RIB(
Format 64 48 1
PixelSamples 4 4
Option "limits" "bucketsize" [16 16]
Projection "perspective" "fov" [45]
Shutter 0 1
DepthOfField 2.8 0.3 6
Translate 0 0 6
WorldBegin
AttributeBegin MotionBegin [0 1] Translate -0.6 0 0 Translate 0.6 0 0 MotionEnd
  Opacity [0.5 0.5 0.5] Color [0.2 0.4 1] Sphere 1 -1 1 360 AttributeEnd
AttributeBegin Translate 0.5 0.3 1 Sides 1
  SolidBegin "difference"
    SolidBegin "primitive" Color [1 0.3 0.2] Sphere 1.2 -1.2 1.2 360 SolidEnd
    SolidBegin "primitive" Translate 0.6 0 -0.6 Sphere 0.8 -0.8 0.8 360 SolidEnd
  SolidEnd
AttributeEnd
WorldEnd
)RIB";
  DiagnosticSink sink;
  bool checked = false;
  RiContext ri(sink, [&](Scene& sorted) {
    const FrameContext frame(sorted.options, sorted.frameNumber, sink);
    RenderStats stats;
    const PreparedScene prepared(sorted, frame, stats, PreparedScene::Pieces::Kept);
    const int buckets = frame.layout.count();
    // Each bucket alone, on a thread of its own that has rendered nothing.
    std::vector<Tile> alone(static_cast<size_t>(buckets));
    for (int b = 0; b < buckets; ++b)
      std::thread([&, b] {
        RenderStats own;
        alone[size_t(b)] = renderBucket(prepared, b, own);
      }).join();
    // Then all of them on this thread, forwards and backwards.
    for (int b = 0; b < buckets; ++b)
      ASSERT_TRUE(sameTile(renderBucket(prepared, b, stats), alone[size_t(b)])) << "bucket " << b;
    for (int b = buckets - 1; b >= 0; --b)
      ASSERT_TRUE(sameTile(renderBucket(prepared, b, stats), alone[size_t(b)])) << "bucket " << b;
    checked = true;
  });
  LocalFileSystem files;
  ASSERT_TRUE(parseRibString(scene, "<test>", ri, sink, files));
  EXPECT_EQ(sink.errorCount(), 0);
  EXPECT_TRUE(checked);
}

template <class T>
bool sameBits(const T& a, const T& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(typename T::value_type)) == 0;
}

TEST(Invariants, AnEmptyBucketsTileIsBitForBitTheTileOfAHiderThatSawNothing) {
  // Buckets no primitive reaches skip the hider's per-sample state: their
  // tile must still be the one a hider would finish with, for every filter
  // (negative lobes, wider than a bucket, not separable), sample count and
  // pattern, with a crop window, time and lens samples and a depth display.
  const char* headers[] = {
      "Format 40 30 1\nPixelSamples 3 3\nPixelFilter \"catmull-rom\" 4 4\nOption \"limits\" \"bucketsize\" [8 8]\n",
      "Format 37 23 1\nPixelSamples 2 2\nPixelFilter \"gaussian\" 2 2\nCropWindow 0.1 0.8 0.2 0.9\n",
      "Format 32 32 1\nPixelSamples 1 1\nPixelFilter \"box\" 1 1\nDisplay \"z.exr\" \"file\" \"z\"\n",
      "Format 24 24 1\nPixelSamples 3 2\nPixelFilter \"sinc\" 3 3\nOption \"sampling\" \"string pattern\" \"sobol\"\n",
      "Format 24 24 1\nPixelSamples 2 2\nPixelFilter \"mitchell\" 4 4\n",
      "Format 40 24 1\nPixelSamples 2 2\nPixelFilter \"box\" 18 18\n",
      "Format 32 24 1\nPixelSamples 4 4\nShutter 0 1\nDepthOfField 2.8 0.5 3\n",
  };
  for (const char* header : headers) {
    SCOPED_TRACE(header);
    DiagnosticSink sink;
    int checked = 0;
    RiContext ri(sink, [&](Scene& scene) {
      const FrameContext frame(scene.options, scene.frameNumber, sink);
      RenderStats stats;
      for (int b = 0; b < frame.layout.count(); ++b) {
        BucketHider hider(frame, b);
        const Tile full = hider.finish(stats), empty = BucketHider::emptyTile(frame, b, stats);
        EXPECT_EQ(empty.bucket, full.bucket);
        auto same = [](const PixelRect& x, const PixelRect& y) {
          return x.x0 == y.x0 && x.y0 == y.y0 && x.x1 == y.x1 && x.y1 == y.y1;
        };
        EXPECT_TRUE(same(empty.rect, full.rect) && same(empty.bucketRect, full.bucketRect)) << "bucket " << b;
        EXPECT_TRUE(sameBits(empty.weightedColor, full.weightedColor)) << "bucket " << b;
        EXPECT_TRUE(sameBits(empty.weight, full.weight)) << "bucket " << b;
        EXPECT_TRUE(sameBits(empty.depth, full.depth)) << "bucket " << b;
        ++checked;
      }
    });
    LocalFileSystem files;
    ASSERT_TRUE(parseRibString(std::string(header) + "WorldBegin\nWorldEnd\n", "<test>", ri, sink, files));
    EXPECT_GT(checked, 1);
    EXPECT_EQ(sink.errorCount(), 0);
  }
}

TEST(Invariants, EmptyBucketsShortcutsLeaveTheImageBitForBitAsTheHiderMakesIt) {
  // A sparse frame: most buckets list no piece, some of them next to one that
  // does. Filters with negative lobes, one as wide as several buckets.
  const char* filters[] = {"\"catmull-rom\" 4 4", "\"gaussian\" 2 2", "\"box\" 18 18"};
  for (const char* filter : filters) {
    SCOPED_TRACE(filter);
    const std::string rib = std::string("Format 96 72 1\nPixelSamples 2 2\nPixelFilter ") + filter +
                            "\nOption \"limits\" \"bucketsize\" [8 8]\nProjection \"perspective\" \"fov\" [45]\n"
                            "Display \"x.exr\" \"file\" \"rgbaz\"\nTranslate 0 0 6\nWorldBegin\n"
                            "AttributeBegin Translate -1.6 -1.1 0 Color [1 0.3 0.2] Sphere 0.3 -0.3 0.3 360 AttributeEnd\n"
                            "AttributeBegin Translate 1.5 0.9 0 Opacity [0.5 0.5 0.5] Disk 0 0.2 360 AttributeEnd\n"
                            "WorldEnd\n";
    DiagnosticSink sink;
    int blank = 0, weightsOnly = 0;
    RiContext ri(sink, [&](Scene& scene) {
      const FrameContext frame(scene.options, scene.frameNumber, sink);
      RenderStats stats;
      PreparedScene prepared(scene, frame, stats, PreparedScene::Pieces::Kept);
      auto film = [&] {
        return std::make_unique<Film>(frame.camera.xResolution(), frame.camera.yResolution(), frame.camera.cropRect(),
                                      frame.layout.count(), frame.wantDepth);
      };
      auto fast = film(), slow = film();
      for (int b = 0; b < frame.layout.count(); ++b) {
        if (prepared.bucketPieces(b).empty()) ++(prepared.nothingNear(b) ? blank : weightsOnly);
        ASSERT_TRUE(fast->add(renderBucket(prepared, b, stats)));
        ASSERT_TRUE(slow->add(renderBucketThroughTheHider(prepared, b, stats)));
      }
      const FilmImage a = fast->resolve(1, 1), b = slow->resolve(1, 1);
      EXPECT_TRUE(sameBits(a.rgba, b.rgba));
      EXPECT_TRUE(sameBits(a.depth, b.depth));
      EXPECT_GT(*std::max_element(a.rgba.begin(), a.rgba.end()), 0.1f) << "the primitives are in the frame";
    });
    LocalFileSystem files;
    ASSERT_TRUE(parseRibString(rib, "<test>", ri, sink, files));
    EXPECT_EQ(sink.errorCount(), 0);
    EXPECT_GT(weightsOnly, 0) << "empty buckets next to a primitive";
    if (std::string(filter).find("18") == std::string::npos) {
      EXPECT_GT(blank, 0) << "empty buckets far from any";
    }
  }
}

TEST(Invariants, BucketSizeChangesOnlyRounding) {
  const FilmImage reference = render(1, 8);
  for (int size : {5, 16, 33}) {
    const FilmImage other = render(2, size);
    ASSERT_EQ(other.rgba.size(), reference.rgba.size());
    float worst = 0;
    for (size_t k = 0; k < reference.rgba.size(); ++k)
      worst = std::max(worst, std::abs(reference.rgba[k] - other.rgba[k]));
    EXPECT_LE(worst, 1e-5f) << "bucket size " << size;
  }
}

}  // namespace
}  // namespace reyes
