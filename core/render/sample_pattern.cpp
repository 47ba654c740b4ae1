#include "core/render/sample_pattern.h"

#include <algorithm>
#include <cmath>

namespace reyes {

uint32_t hashMix(uint32_t x) {
  // A well-mixing bijection on 32 bits (xorshift-multiply rounds).
  x ^= x >> 16;
  x *= 0x7feb352dU;
  x ^= x >> 15;
  x *= 0x846ca68bU;
  x ^= x >> 16;
  return x;
}

namespace {

// A pseudo-random permutation of [0, n) indexed by i, chosen by seed: a keyed
// bijection on the next power of two, cycle-walked back into range.
uint32_t permute(uint32_t i, uint32_t n, uint32_t seed) {
  if (n <= 1) return 0;
  uint32_t mask = n - 1;
  mask |= mask >> 1, mask |= mask >> 2, mask |= mask >> 4, mask |= mask >> 8, mask |= mask >> 16;
  do {
    // Each step is a bijection on [0, mask]: xor with key, odd multiply, xorshift.
    i ^= seed & mask;
    i = (i * (seed | 1U)) & mask;
    i ^= (i & mask) >> 3;
    i = (i * 0x2c1b3c6dU) & mask;
    i ^= seed >> 16 & mask;
    i = (i * 0x297a2d39U) & mask;
    i ^= (i & mask) >> 5;
  } while (i >= n);
  return i;
}

float unitFloat(uint32_t x) { return float(hashMix(x) >> 8) * (1.0f / 16777216.0f); }

// Owen's nested uniform scramble of the top 24 bits (all a float keeps): bit b
// flips by a coin that depends only on the seed and the bits above b, so every
// elementary interval of the input maps onto an elementary interval of the
// same shape and the scrambled points keep their net properties.
uint32_t owenScramble(uint32_t v, uint32_t seed) {
  uint32_t out = v;
  const uint32_t key = hashMix(seed ^ 0x5851f42dU);
  for (int level = 0; level < 24; ++level) {
    const uint32_t node = (1U << level) | (level == 0 ? 0U : v >> (32 - level));  // this bit's tree node
    if (hashMix(hashMix(node) ^ key) >> 31) out ^= 0x80000000U >> level;
  }
  return out;
}

// The first two dimensions of the Sobol sequence as 32-bit fractions: the
// van der Corput radical inverse, and the dimension whose direction numbers
// follow from the primitive polynomial x + 1 (v_j = v_{j-1} ^ v_{j-1} >> 1).
uint32_t sobol0(uint32_t i) {
  i = (i << 16) | (i >> 16);
  i = ((i & 0x00ff00ffU) << 8) | ((i & 0xff00ff00U) >> 8);
  i = ((i & 0x0f0f0f0fU) << 4) | ((i & 0xf0f0f0f0U) >> 4);
  i = ((i & 0x33333333U) << 2) | ((i & 0xccccccccU) >> 2);
  return ((i & 0x55555555U) << 1) | ((i & 0xaaaaaaaaU) >> 1);
}

uint32_t sobol1(uint32_t i) {
  uint32_t out = 0;
  for (uint32_t v = 0x80000000U; i != 0; i >>= 1, v ^= v >> 1)
    if (i & 1) out ^= v;
  return out;
}

float fraction24(uint32_t v) { return float(v >> 8) * (1.0f / 16777216.0f); }

}  // namespace

SamplePattern::SamplePattern(int xSamples, int ySamples, int frame, bool needTime, bool needLens, SampleKind kind,
                             uint32_t seed, uint32_t patterns)
    : nx_(xSamples < 1 ? 1 : xSamples),
      ny_(ySamples < 1 ? 1 : ySamples),
      kind_(kind),
      patterns_(std::max(1U, patterns)),
      // Seed 0 leaves the frame's scrambling as it always was (hashMix(0) == 0).
      frameSeed_(hashMix(uint32_t(frame) * 0x9e3779b9U + 0x632be5abU) ^ hashMix(seed * 0x2545f491U)),
      needTime_(needTime),
      needLens_(needLens) {
  const int spp = nx_ * ny_;
  table_.resize(size_t(patterns_) * size_t(spp));
  strata_.resize(table_.size());
  std::vector<uint8_t> taken(static_cast<size_t>(spp));
  for (uint32_t p = 0; p < patterns_; ++p) {
    std::fill(taken.begin(), taken.end(), 0);
    for (int k = 0; k < spp; ++k) {
      const PixelSample s = generate(hashMix(p ^ frameSeed_), k);
      table_[size_t(p) * size_t(spp) + size_t(k)] = s;
      // The same cell rule as the hider's.
      const int cx = std::min(nx_ - 1, int(s.offset.x * float(nx_)));
      const int cy = std::min(ny_ - 1, int(s.offset.y * float(ny_)));
      strata_[size_t(p) * size_t(spp) + size_t(k)] = {uint16_t(cx), uint16_t(cy)};
      uint8_t& t = taken[size_t(cy) * size_t(nx_) + size_t(cx)];
      if (t) stratifiedOnGrid_ = false;
      t = 1;
    }
  }
}

glm::vec2 SamplePattern::correlatedMultiJitter(uint32_t pixelSeed, uint32_t s) const {
  const uint32_t m = uint32_t(nx_), n = uint32_t(ny_);
  // Column s % m, row s / m, each shuffled by its own key.
  const uint32_t sx = permute(s % m, m, pixelSeed * 0xa511e9b3U);
  const uint32_t sy = permute(s / m, n, pixelSeed * 0x63d83595U);
  const float jx = unitFloat(s ^ pixelSeed * 0xa399d265U);
  const float jy = unitFloat(s ^ pixelSeed * 0x711ad6a5U);
  glm::vec2 o;
  o.x = (float(s % m) + (float(sy) + jx) / float(n)) / float(m);
  o.y = (float(s / m) + (float(sx) + jy) / float(m)) / float(n);
  // Keep the stratification's row/column decorrelated between pixels too.
  const uint32_t flip = pixelSeed >> 30;
  if (flip & 1) o.x = 1.0f - o.x - 1e-7f;
  if (flip & 2) o.y = 1.0f - o.y - 1e-7f;
  return o;
}

glm::vec2 SamplePattern::jittered(uint32_t pixelSeed, uint32_t s) const {
  const uint32_t m = uint32_t(nx_), n = uint32_t(ny_);
  return {(float(s % m) + unitFloat(s ^ pixelSeed * 0xa399d265U)) / float(m),
          (float(s / m) + unitFloat(s ^ pixelSeed * 0x711ad6a5U)) / float(n)};
}

glm::vec2 SamplePattern::random(uint32_t pixelSeed, uint32_t s) const {
  return {unitFloat(s ^ pixelSeed * 0xa399d265U), unitFloat(s ^ pixelSeed * 0x711ad6a5U)};
}

glm::vec2 SamplePattern::sobolOwen(uint32_t pixelSeed, uint32_t s) const {
  // The pixel's first nx*ny Sobol points, each dimension scrambled by its own
  // key: for 4^k samples a (0,2k,2)-net, stratified on every 2^a x 2^b grid
  // of that many cells (nx x ny included when both are powers of two).
  return {fraction24(owenScramble(sobol0(s), pixelSeed * 0xa511e9b3U)),
          fraction24(owenScramble(sobol1(s), pixelSeed * 0x63d83595U))};
}

PixelSample SamplePattern::generate(uint32_t pixelSeed, int k) const {
  const uint32_t m = uint32_t(nx_), n = uint32_t(ny_), s = uint32_t(k);
  PixelSample out;
  switch (kind_) {
    case SampleKind::CorrelatedMultiJitter:
      out.offset = correlatedMultiJitter(pixelSeed, s);
      break;
    case SampleKind::Jittered:
      out.offset = jittered(pixelSeed, s);
      break;
    case SampleKind::Random:
      out.offset = random(pixelSeed, s);
      break;
    case SampleKind::SobolOwen:
      out.offset = sobolOwen(pixelSeed, s);
      break;
  }
  out.offset = glm::clamp(out.offset, glm::vec2(0.0f), glm::vec2(0.99999994f));
  // Time and lens stay stratified for every pattern: the patterns compete on
  // the image plane, where the renderer spends its samples today.
  if (needTime_) {
    // Stratified time, shuffled independently of position.
    const uint32_t st = permute(s, m * n, pixelSeed * 0x1b873593U);
    out.time = (float(st) + unitFloat(s ^ pixelSeed * 0xcc9e2d51U)) / float(m * n);
    // Rounding may leave the time in a neighbouring stratum: step it back.
    for (int guard = 0; guard < 64 && timeStratum(out.time, int(m * n)) != int(st); ++guard)
      out.time = std::nextafter(out.time, timeStratum(out.time, int(m * n)) > int(st) ? 0.0f : 1.0f);
  }
  if (needLens_) {
    const uint32_t sl = permute(s, m * n, pixelSeed * 0xe6546b64U);
    const float a = (float(sl % m) + unitFloat(s ^ pixelSeed * 0x85ebca6bU)) / float(m);
    const float b = (float(sl / m) + unitFloat(s ^ pixelSeed * 0xc2b2ae35U)) / float(n);
    // Concentric map of the stratified square to the unit disk (Shirley-Chiu).
    const float u = 2 * a - 1, v = 2 * b - 1;
    float r, phi;
    if (u == 0 && v == 0) {
      r = 0, phi = 0;
    } else if (std::abs(u) > std::abs(v)) {
      r = u, phi = float(M_PI / 4) * (v / u);
    } else {
      r = v, phi = float(M_PI / 2) - float(M_PI / 4) * (u / v);
    }
    out.lens = {r * std::cos(phi), r * std::sin(phi)};
  }
  return out;
}

}  // namespace reyes
