#include "core/render/sample_pattern.h"

#include "core/render/frame_context.h"

#include <gtest/gtest.h>

#include <set>

namespace reyes {
namespace {

TEST(SamplePattern, StratifiedOnTheGridAndInEachAxis) {
  for (auto [nx, ny] : {std::pair{4, 4}, std::pair{3, 5}, std::pair{8, 8}, std::pair{1, 1}}) {
    SamplePattern pattern(nx, ny, 0, false, false);
    for (int px = 0; px < 20; ++px) {
      std::set<int> columns, rows, cells, fineX, fineY;
      for (int k = 0; k < nx * ny; ++k) {
        const glm::vec2 o = pattern.sample(px, 7, k).offset;
        ASSERT_GE(o.x, 0.0f);
        ASSERT_LT(o.x, 1.0f);
        ASSERT_GE(o.y, 0.0f);
        ASSERT_LT(o.y, 1.0f);
        cells.insert(int(o.y * ny) * nx + int(o.x * nx));
        fineX.insert(int(o.x * nx * ny));
        fineY.insert(int(o.y * nx * ny));
      }
      EXPECT_EQ(int(cells.size()), nx * ny) << "one sample per grid cell";
      EXPECT_EQ(int(fineX.size()), nx * ny) << "one sample per column stratum";
      EXPECT_EQ(int(fineY.size()), nx * ny) << "one sample per row stratum";
    }
  }
}

TEST(SamplePattern, APureFunctionOfPixelAndFrame) {
  SamplePattern a(4, 4, 3, false, false), b(4, 4, 3, false, false), c(4, 4, 4, false, false);
  int differ = 0;
  for (int k = 0; k < 16; ++k) {
    EXPECT_EQ(a.sample(10, 20, k).offset, b.sample(10, 20, k).offset);
    differ += a.sample(10, 20, k).offset != c.sample(10, 20, k).offset;
  }
  EXPECT_GT(differ, 8) << "another frame gets another pattern";
  // Neighbouring pixels are decorrelated.
  int same = 0;
  for (int k = 0; k < 16; ++k) same += a.sample(10, 20, k).offset == a.sample(11, 20, k).offset;
  EXPECT_EQ(same, 0);
}

TEST(SamplePattern, NoTimeOrLensUnlessAsked) {
  SamplePattern p(4, 4, 0, false, false);
  for (int k = 0; k < 16; ++k) {
    EXPECT_EQ(p.sample(1, 2, k).time, 0.0f);
    EXPECT_EQ(p.sample(1, 2, k).lens, glm::vec2(0));
  }
  SamplePattern q(4, 4, 0, true, true);
  std::set<int> times;
  for (int k = 0; k < 16; ++k) {
    const PixelSample s = q.sample(1, 2, k);
    times.insert(int(s.time * 16));
    EXPECT_LE(glm::length(s.lens), 1.0f + 1e-6f);
  }
  EXPECT_EQ(times.size(), 16u) << "time is stratified";
}

}  // namespace
}  // namespace reyes

namespace reyes {
namespace {

const SampleKind kAllKinds[] = {SampleKind::CorrelatedMultiJitter, SampleKind::Jittered, SampleKind::Random,
                                SampleKind::SobolOwen};

// The number of distinct cells of an a-by-b grid that pixel (px, py)'s samples fall in.
int cellsHit(const SamplePattern& p, int px, int py, int a, int b) {
  std::set<int> cells;
  for (int k = 0; k < p.samplesPerPixel(); ++k) {
    const glm::vec2 o = p.sample(px, py, k).offset;
    cells.insert(int(o.y * float(b)) * a + int(o.x * float(a)));
  }
  return int(cells.size());
}

TEST(SamplePattern, EveryKindStaysInsideThePixel) {
  for (SampleKind kind : kAllKinds) {
    SamplePattern p(5, 3, 1, true, true, kind);
    for (const PixelSample& s : p.all()) {
      ASSERT_GE(s.offset.x, 0.0f);
      ASSERT_LT(s.offset.x, 1.0f);
      ASSERT_GE(s.offset.y, 0.0f);
      ASSERT_LT(s.offset.y, 1.0f);
      ASSERT_GE(s.time, 0.0f);
      ASSERT_LT(s.time, 1.0f);
      ASSERT_LE(glm::length(s.lens), 1.0f + 1e-6f);
    }
  }
}

TEST(SamplePattern, JitteredPutsOneSamplePerGridCellButDoesNotStratifyTheAxes) {
  int unstratifiedX = 0;
  for (auto [nx, ny] : {std::pair{4, 4}, std::pair{3, 5}, std::pair{8, 8}}) {
    SamplePattern p(nx, ny, 0, false, false, SampleKind::Jittered);
    for (int px = 0; px < 50; ++px) {
      EXPECT_EQ(cellsHit(p, px, 3, nx, ny), nx * ny);
      unstratifiedX += cellsHit(p, px, 3, nx * ny, 1) < nx * ny;
    }
  }
  EXPECT_GT(unstratifiedX, 100) << "plain jitter leaves fine x strata empty (that is what CMJ adds)";
}

TEST(SamplePattern, RandomIsUniformButNotStratified) {
  SamplePattern p(4, 4, 0, false, false, SampleKind::Random);
  // Over many pixels each of the 16 cells gets about 1/16 of the samples:
  // a chi-square test with 15 degrees of freedom (p = 0.001 at 37.7).
  std::vector<int> counts(16, 0);
  const int pixels = 1000;
  int unstratified = 0;
  for (int px = 0; px < pixels; ++px) {
    for (int k = 0; k < 16; ++k) {
      const glm::vec2 o = p.sample(px, 9, k).offset;
      ++counts[size_t(int(o.y * 4) * 4 + int(o.x * 4))];
    }
    unstratified += cellsHit(p, px, 9, 4, 4) < 16;
  }
  double chi2 = 0, expected = pixels * 16 / 16.0;
  for (int c : counts) chi2 += (c - expected) * (c - expected) / expected;
  EXPECT_LT(chi2, 37.7);
  // 16 independent points fill all 16 cells with probability 16!/16^16 ~ 1e-6.
  EXPECT_GT(unstratified, pixels - 5);
}

TEST(SamplePattern, SobolOwenIsANetOnEveryElementaryGrid) {
  // 2^m Owen-scrambled Sobol points: one in each cell of every 2^a x 2^(m-a) grid.
  for (auto [nx, ny] :
       {std::pair{1, 2}, std::pair{2, 2}, std::pair{2, 4}, std::pair{4, 4}, std::pair{8, 8}, std::pair{16, 16}}) {
    SamplePattern p(nx, ny, 2, false, false, SampleKind::SobolOwen);
    const int n = nx * ny;
    for (int px = 0; px < 20; ++px)
      for (int a = 1; a <= n; a *= 2) EXPECT_EQ(cellsHit(p, px, 5, a, n / a), n) << nx << "x" << ny << " grid " << a;
  }
}

TEST(SamplePattern, CorrelatedMultiJitterIsStratifiedOnTheGridAndTheFineAxes) {
  SamplePattern p(4, 4, 0, false, false, SampleKind::CorrelatedMultiJitter);
  for (int px = 0; px < 50; ++px) {
    EXPECT_EQ(cellsHit(p, px, 1, 4, 4), 16);
    EXPECT_EQ(cellsHit(p, px, 1, 16, 1), 16);
    EXPECT_EQ(cellsHit(p, px, 1, 1, 16), 16);
  }
}

TEST(SamplePattern, EveryKindIsAPureFunctionOfPixelFrameAndSeed) {
  for (SampleKind kind : kAllKinds) {
    SamplePattern a(4, 4, 3, false, false, kind), b(4, 4, 3, false, false, kind);
    SamplePattern otherFrame(4, 4, 4, false, false, kind), otherSeed(4, 4, 3, false, false, kind, 7);
    int frameDiffers = 0, seedDiffers = 0, neighbourSame = 0;
    for (int k = 0; k < 16; ++k) {
      EXPECT_EQ(a.sample(10, 20, k).offset, b.sample(10, 20, k).offset);
      frameDiffers += a.sample(10, 20, k).offset != otherFrame.sample(10, 20, k).offset;
      seedDiffers += a.sample(10, 20, k).offset != otherSeed.sample(10, 20, k).offset;
      neighbourSame += a.sample(10, 20, k).offset == a.sample(11, 20, k).offset;
    }
    EXPECT_GT(frameDiffers, 8) << nameOf(kind);
    EXPECT_GT(seedDiffers, 8) << nameOf(kind);
    EXPECT_EQ(neighbourSame, 0) << nameOf(kind);
  }
}

TEST(SamplePattern, TheKindsPlaceDifferentSamples) {
  for (SampleKind x : kAllKinds)
    for (SampleKind y : kAllKinds) {
      if (x == y) continue;
      SamplePattern a(4, 4, 0, false, false, x), b(4, 4, 0, false, false, y);
      int same = 0;
      for (int k = 0; k < 16; ++k) same += a.sample(2, 2, k).offset == b.sample(2, 2, k).offset;
      EXPECT_LT(same, 4) << nameOf(x) << " vs " << nameOf(y);
    }
}

TEST(SampleKind, NamesRoundTrip) {
  for (auto& [name, kind] : sampleKindNames()) {
    EXPECT_EQ(sampleKindNamed(name), kind);
    EXPECT_EQ(nameOf(kind), name);
  }
  EXPECT_EQ(sampleKindNamed("halton"), std::nullopt);
}

}  // namespace
}  // namespace reyes

namespace reyes {
namespace {

TEST(SamplePattern, KnowsWhetherItIsStratifiedOnTheGrid) {
  EXPECT_TRUE(SamplePattern(4, 4, 0, false, false, SampleKind::CorrelatedMultiJitter).stratifiedOnGrid());
  EXPECT_TRUE(SamplePattern(3, 5, 0, false, false, SampleKind::CorrelatedMultiJitter).stratifiedOnGrid());
  EXPECT_TRUE(SamplePattern(3, 5, 0, false, false, SampleKind::Jittered).stratifiedOnGrid());
  EXPECT_TRUE(SamplePattern(8, 8, 0, false, false, SampleKind::SobolOwen).stratifiedOnGrid());
  EXPECT_TRUE(SamplePattern(2, 8, 0, false, false, SampleKind::SobolOwen).stratifiedOnGrid());
  EXPECT_FALSE(SamplePattern(3, 3, 0, false, false, SampleKind::SobolOwen).stratifiedOnGrid());
  EXPECT_FALSE(SamplePattern(4, 4, 0, false, false, SampleKind::Random).stratifiedOnGrid());
  EXPECT_TRUE(SamplePattern(1, 1, 0, false, false, SampleKind::Random).stratifiedOnGrid()) << "one cell, one sample";
}

}  // namespace
}  // namespace reyes

namespace reyes {
namespace {

// The hider cuts the shutter into samplesPerPixel() intervals and looks up
// one sample per pixel and interval: every pattern kind must put exactly one
// sample of each pixel in each (by timeStratum(), the hider's own rule).
TEST(SamplePattern, EachPixelHasOneSamplePerTimeStratum) {
  for (SampleKind kind :
       {SampleKind::CorrelatedMultiJitter, SampleKind::Jittered, SampleKind::Random, SampleKind::SobolOwen})
    for (auto [nx, ny] : {std::pair{1, 1}, std::pair{2, 3}, std::pair{4, 4}, std::pair{8, 8}}) {
      SamplePattern p(nx, ny, 3, true, true, kind);
      const int spp = nx * ny;
      for (int py = 0; py < 12; ++py)
        for (int px = 0; px < 12; ++px) {
          std::vector<int> count(size_t(spp), 0);
          for (int k = 0; k < spp; ++k) {
            const float t = p.sample(px, py, k).time;
            ASSERT_GE(t, 0.0f);
            ASSERT_LT(t, 1.0f);
            ++count[size_t(SamplePattern::timeStratum(t, spp))];
          }
          for (int c : count) ASSERT_EQ(c, 1) << nx << "x" << ny << " pixel " << px << "," << py;
        }
    }
}

TEST(SamplePattern, SmallFramesMakeFewerPatternsButNeverReuseOneMoreThanA128SquareFrame) {
  EXPECT_EQ(SamplePattern::patternsFor(128 * 128), SamplePattern::kMaxPatterns);
  EXPECT_EQ(SamplePattern::patternsFor(1920 * 1080), SamplePattern::kMaxPatterns);
  EXPECT_EQ(SamplePattern::patternsFor(64 * 64), 512u);
  EXPECT_EQ(SamplePattern::patternsFor(1), SamplePattern::kMinPatterns);
  for (int64_t pixels : {64 * 64, 100 * 37, 128 * 128}) EXPECT_LE(pixels / SamplePattern::patternsFor(pixels), 8);
  // Every pixel of a small frame still draws from all of its patterns.
  const SamplePattern pattern(2, 2, 0, false, false, SampleKind::CorrelatedMultiJitter, 0, SamplePattern::patternsFor(64 * 64));
  std::vector<int> used(pattern.patterns());
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x) used[pattern.firstSample(x, y) / 4]++;
  EXPECT_GT(std::count_if(used.begin(), used.end(), [](int n) { return n > 0; }), int(pattern.patterns()) * 9 / 10);
}

TEST(SamplePattern, ManySamplesPerPixelMakeFewerPatternsSoTheTableStaysSmall) {
  // Up to 2x2 samples a large frame keeps every pattern.
  EXPECT_EQ(SamplePattern::patternsFor(1920 * 1080, 4), SamplePattern::kMaxPatterns);
  EXPECT_EQ(SamplePattern::patternsFor(1920 * 1080, 16), 1024u);
  EXPECT_EQ(SamplePattern::patternsFor(1920 * 1080, 64), 256u);
  EXPECT_EQ(SamplePattern::patternsFor(1920 * 1080, 256), SamplePattern::kMinPatterns);
  EXPECT_EQ(SamplePattern::patternsFor(1920 * 1080, 64 * 64), SamplePattern::kMinPatterns);
  // A small frame's own limit still applies.
  EXPECT_EQ(SamplePattern::patternsFor(32 * 32, 4), 128u);
  EXPECT_EQ(SamplePattern::patternsFor(64 * 64, 64), 256u);
  for (int spp : {1, 4, 16, 64, 100, 256})
    EXPECT_LE(int64_t(SamplePattern::patternsFor(1920 * 1080, spp)) * spp,
              std::max<int64_t>(SamplePattern::kMaxTableSamples, int64_t(SamplePattern::kMinPatterns) * spp));
  // The frame's pattern is made with that count, and its pixels still use
  // nearly all of them.
  const SamplePattern pattern(8, 8, 0, false, false, SampleKind::CorrelatedMultiJitter, 0,
                              SamplePattern::patternsFor(1920 * 1080, 64));
  EXPECT_EQ(pattern.all().size(), size_t(256 * 64));
  std::vector<int> used(pattern.patterns());
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x) used[pattern.firstSample(x, y) / 64]++;
  EXPECT_GT(std::count_if(used.begin(), used.end(), [](int n) { return n > 0; }), int(pattern.patterns()) * 9 / 10);
}

TEST(SamplePattern, ARequestedCountIsHeldToATableOfLimitedSize) {
  EXPECT_EQ(SamplePattern::patternsAllowed(300, 64), 300u);
  EXPECT_EQ(SamplePattern::patternsAllowed(16384, 256), 16384u);
  EXPECT_EQ(SamplePattern::patternsAllowed(16384, 256 * 256), 256u);
  EXPECT_EQ(SamplePattern::patternsAllowed(16384, 4096), 4096u);
  EXPECT_EQ(SamplePattern::patternsAllowed(7, 1), 7u);
}

TEST(SamplePattern, TheFrameMakesTheRequestedCountOrItsOwn) {
  DiagnosticSink sink;
  Options options;  // 640x480, 2x2 samples
  EXPECT_EQ(FrameContext(options, 0, sink).pattern.patterns(), SamplePattern::patternsFor(640 * 480, 4));
  options.xSamples = options.ySamples = 8;
  EXPECT_EQ(FrameContext(options, 0, sink).pattern.patterns(), 256u);
  options.samplePatterns = 300;
  EXPECT_EQ(FrameContext(options, 0, sink).pattern.patterns(), 300u);
  EXPECT_EQ(sink.warningCount(), 0);
}

}  // namespace
}  // namespace reyes
