#pragma once
// Where a pixel's samples lie. The default is correlated multi-jittered
// sampling (Kensler, Pixar Technical Memo 13-01): stratified in x, in y and on
// the nx-by-ny grid at once. Jittered, uniform random and Owen-scrambled Sobol
// patterns can be chosen instead (Option "sampling" "pattern"), for comparison.
// Every pattern is scrambled per pixel by a hash of the pixel's coordinates,
// the frame and the sampling seed, so a sample's position never depends on a
// running counter, a thread or the bucket being rendered. All of them are
// precomputed into one table: the per-sample cost is the same for each.
#include <algorithm>
#include <cstdint>
#include <glm/glm.hpp>
#include <vector>

#include "core/scene/sample_kind.h"

namespace reyes {

// A 32-bit integer hash (a mixing bijection).
uint32_t hashMix(uint32_t x);

struct PixelSample {
  glm::vec2 offset;   // in [0,1)^2 within the pixel
  float time = 0;     // in [0,1) across the shutter; 0 while nothing moves
  glm::vec2 lens{0};  // on the unit disk; 0 while there is no depth of field
};

class SamplePattern {
 public:
  // `patterns`: how many independently scrambled patterns the pixels choose
  // from (patternsFor() gives a frame's count).
  SamplePattern(int xSamples, int ySamples, int frame, bool needTime, bool needLens,
                SampleKind kind = SampleKind::CorrelatedMultiJitter, uint32_t seed = 0,
                uint32_t patterns = kMaxPatterns);

  // Each pixel uses one of the patterns, chosen by a hash of its coordinates
  // and the frame: computing a pattern costs hundreds of hash rounds, choosing
  // one a single hash. kMaxPatterns of them for a frame of 128x128 pixels or
  // more; a smaller frame makes one per 8 pixels (at least kMinPatterns), so
  // no frame reuses a pattern more often than a 128x128 one, and a thumbnail
  // does not spend its start-up on patterns it would use once or twice.
  // More samples per pixel than 2x2 make fewer patterns, so that the table
  // (and the filter taps of each of its samples) holds at most
  // kMaxTableSamples, about 1 MB: at 8x8, 2048 patterns took 8 MB and 74 M
  // instructions to make, in every process (each farm server makes its
  // own), for an error against a converged image no smaller than 256 give
  // (tests/bench/sample_table_quality.py). Each pixel still has its own
  // nx x ny stratified samples.
  static constexpr uint32_t kMaxPatterns = 2048;
  static constexpr uint32_t kMinPatterns = 64;
  static constexpr uint32_t kMaxTableSamples = 16384;
  static uint32_t patternsFor(int64_t pixels, int samplesPerPixel = 1) {
    const int64_t byTable = std::max<int64_t>(kMinPatterns, kMaxTableSamples / std::max(1, samplesPerPixel));
    return uint32_t(std::min(std::clamp<int64_t>(pixels / 8, kMinPatterns, kMaxPatterns), byTable));
  }
  // Option "sampling" "patterns": a requested count, held to a table of
  // kMaxRequestedTable samples.
  static constexpr int64_t kMaxRequestedTable = int64_t(1) << 24;
  static uint32_t patternsAllowed(uint32_t requested, int samplesPerPixel) {
    return uint32_t(std::clamp<int64_t>(kMaxRequestedTable / std::max(1, samplesPerPixel), 1, requested));
  }
  uint32_t patterns() const { return patterns_; }
  SampleKind kind() const { return kind_; }
  // Every pixel's samples lie one in each cell of its nx x ny grid (checked on
  // the table, not assumed): the hider then looks samples up by cell.
  bool stratifiedOnGrid() const { return stratifiedOnGrid_; }
  int samplesPerPixel() const { return nx_ * ny_; }
  // Sample k (0 <= k < samplesPerPixel) of pixel (px, py).
  PixelSample sample(int px, int py, int k) const {
    return table_[size_t(patternOf(px, py)) * size_t(nx_ * ny_) + size_t(k)];
  }
  // The pixel's samples, samplesPerPixel() of them.
  const PixelSample* pixel(int px, int py) const { return &table_[size_t(patternOf(px, py)) * size_t(nx_ * ny_)]; }
  // Every sample of every pattern: the pixel's samples are
  // all()[firstSample(px, py) + k].
  const std::vector<PixelSample>& all() const { return table_; }
  uint32_t firstSample(int px, int py) const { return patternOf(px, py) * uint32_t(nx_ * ny_); }
  // The cell (stratum) of the pixel's nx x ny grid that table sample s lies
  // in: min(n - 1, int(offset * n)) in x and y, the hider's cell rule.
  struct Stratum {
    uint16_t x, y;
  };
  Stratum stratum(uint32_t s) const { return strata_[s]; }
  const Stratum* strata() const { return strata_.data(); }  // stratum(s) is strata()[s]

  // The time stratum, of `strata` equal intervals of the shutter, that a
  // sample's time lies in. With time samples, each pixel has exactly one
  // sample in each of its samplesPerPixel() strata (generate() makes sure of
  // it with this very function), which the hider relies on.
  static int timeStratum(float time, int strata) { return std::min(strata - 1, int(time * float(strata))); }

  // A pattern scrambled by `seed`, computed directly (the table holds these).
  PixelSample generate(uint32_t seed, int k) const;

 private:
  uint32_t patternOf(int px, int py) const {
    return hashMix(uint32_t(px) * 0x8da6b343U ^ hashMix(uint32_t(py) * 0xd8163841U ^ frameSeed_)) % patterns_;
  }

  glm::vec2 correlatedMultiJitter(uint32_t pixelSeed, uint32_t s) const;
  glm::vec2 jittered(uint32_t pixelSeed, uint32_t s) const;
  glm::vec2 random(uint32_t pixelSeed, uint32_t s) const;
  glm::vec2 sobolOwen(uint32_t pixelSeed, uint32_t s) const;

  int nx_, ny_;
  SampleKind kind_;
  uint32_t patterns_;
  uint32_t frameSeed_;
  bool needTime_, needLens_;
  bool stratifiedOnGrid_ = true;
  std::vector<PixelSample> table_;
  std::vector<Stratum> strata_;  // one per table sample
};

}  // namespace reyes
