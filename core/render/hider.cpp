#include "core/render/hider.h"

#include <algorithm>
#include <atomic>
#include <cassert>
#include <chrono>
#include <cmath>
#include <cstring>
#include <limits>
#include <numeric>

#include "core/render/micropolygon.h"
#include "core/render/moving_quad.h"
#include "core/render/simd_lanes.h"

// The moving hider's 8-lane code is always inlined into its AVX2 function:
// see simd_lanes.h on why GCC's ABI note is silenced.
#pragma GCC diagnostic ignored "-Wpsabi"

namespace reyes {

namespace {

using Clock = std::chrono::steady_clock;
constexpr float kInfinity = std::numeric_limits<float>::infinity();

float cross(const glm::vec2& u, const glm::vec2& v) { return u.x * v.y - u.y * v.x; }

// Pixels: a few float ulps at raster scale. A grid's outer edges lie on
// seams, where the grid on the other side places its vertices on the same
// line only up to rounding; they are widened by this much.
constexpr float kSeamSlack = 2e-4f;

// An interpolation triangle of a micropolygon: three of its corners.
struct Triangle {
  int k0, k1, k2;    // vertex indices into the grid (for colours)
  float z0, z1, z2;  // the corners' depths
  glm::vec2 p0, e1, e2;
  float invArea = 0;  // 0: degenerate
  void set(int a, int b, int c, const glm::vec3& pa, const glm::vec3& pb, const glm::vec3& pc) {
    k0 = a, k1 = b, k2 = c;
    z0 = pa.z, z1 = pb.z, z2 = pc.z;
    p0 = glm::vec2(pa), e1 = glm::vec2(pb) - p0, e2 = glm::vec2(pc) - p0;
    const float area = cross(e1, e2);
    invArea = area != 0 ? 1.0f / area : 0.0f;
  }
  // How much the depth changes over `distance` pixels (at most, any direction).
  float depthChange(float distance) const {
    const float gx = ((z1 - z0) * e2.y - (z2 - z0) * e1.y) * invArea;
    const float gy = ((z2 - z0) * e1.x - (z1 - z0) * e2.x) * invArea;
    return distance * (std::abs(gx) + std::abs(gy));
  }
  // Barycentric weights of the second and third vertex.
  void weights(const glm::vec2& p, float* beta, float* gamma) const {
    const glm::vec2 d = p - p0;
    *beta = std::clamp(cross(d, e2) * invArea, 0.0f, 1.0f);
    *gamma = std::clamp(cross(e1, d) * invArea, 0.0f, 1.0f);
  }
};

// The cell (stratum) holding raster coordinate v >= origin, counted from
// pixel `origin`, with n strata per pixel. Monotonic in v, and the same
// function places samples and bounds, so a sample inside a bound always lies
// in a cell of the bound's range.
int cellOf(float v, float origin, int n) { return int((v - origin) * float(n)); }
int cellOf(float v, float origin, float n) { return int((v - origin) * n); }  // n converted once

// v nudged (by an ulp or two) until cellOf() puts it in cell `cell`. Out
// of line: it is rare, and its calls would make the sample loop spill.
[[gnu::noinline]] float nudgeIntoCell(float v, float origin, int n, int cell) {
  for (int guard = 0; guard < 64; ++guard) {
    const int c = cellOf(v, origin, n);
    if (c == cell) break;
    v = c < cell ? std::nextafter(v, INFINITY) : std::nextafter(v, -INFINITY);
  }
  return v;
}

// pixel + offset, nudged (rarely) so that cellOf() puts it in cell `cell`:
// rounding could push it into the neighbouring one.
float placeInCell(float pixel, float offset, float origin, int n, float floatN, int cell) {
  const float v = pixel + offset;
  return cellOf(v, origin, floatN) == cell ? v : nudgeIntoCell(v, origin, n, cell);
}

struct ConvexPart {
  EdgeFunction edges[4];  // a triangle's fourth edge is degenerate (always passes)
  bool empty;             // a degenerate triangle: never inside
  EdgeQuad packed;        // the edges, packed by pack() once they are final
  void pack() { packed = EdgeQuad::make(edges); }
  bool inside(float x, float y) const { return !empty && packed.inside(x, y); }
  EdgeQuad::Mask insideLanes(EdgeQuad::Lanes x, EdgeQuad::Lanes y) const {
    return empty ? EdgeQuad::Mask{} : packed.insideLanes(x, y);
  }
};

// Lanes of four floats (EdgeQuad::Lanes): bits of masks, min and max.
using Four = SimdLanes<4>;

// For the four lanes' bits (bit k: lane k passed): the passing lanes'
// indices in order, and how many.
constexpr int kPassedLanes[16][4] = {{0, 0, 0, 0}, {0, 0, 0, 0}, {1, 0, 0, 0}, {0, 1, 0, 0}, {2, 0, 0, 0}, {0, 2, 0, 0},
                                     {1, 2, 0, 0}, {0, 1, 2, 0}, {3, 0, 0, 0}, {0, 3, 0, 0}, {1, 3, 0, 0}, {0, 1, 3, 0},
                                     {2, 3, 0, 0}, {0, 2, 3, 0}, {1, 2, 3, 0}, {0, 1, 2, 3}};
constexpr int kPassedCount[16] = {0, 1, 1, 2, 1, 2, 2, 3, 1, 2, 2, 3, 2, 3, 3, 4};

// Pixels: rounding may put a point at a sample's time a hair outside its
// interval's bound.
constexpr float kBoundPad = 1e-3f;
// The samples a linear sweep's row buffers before testing them against each
// micropolygon of the row.
constexpr int kSweepBuffer = 64;

std::atomic<bool> wideLanesAllowed{true};

}  // namespace

bool wideLanesInUse() {
#if defined(__x86_64__)
  static const bool available = __builtin_cpu_supports("avx2");
  return available && wideLanesAllowed.load(std::memory_order_relaxed);
#else
  return false;
#endif
}

void allowWideLanes(bool allowed) { wideLanesAllowed.store(allowed, std::memory_order_relaxed); }

BucketHider::BucketHider(const FrameContext& frame, int bucket) : BucketHider(frame, bucket, /*placeSamples=*/true) {}

BucketHider::BucketHider(const FrameContext& frame, int bucket, bool placeSamples)
    : frame_(frame),
      bucket_(bucket),
      rect_(frame.layout.bucketRect(bucket)),
      nx_(std::max(1, frame.options.xSamples)),
      ny_(std::max(1, frame.options.ySamples)),
      cellColumns_(rect_.width() * nx_),
      cellRows_(rect_.height() * ny_),
      stratified_(frame.pattern.stratifiedOnGrid()) {
  const size_t pixels = size_t(rect_.width()) * size_t(rect_.height());
  const size_t samples = size_t(cellColumns_) * size_t(cellRows_);
  // Every cell is written below: no zeroing first.
  samples_ = samples;
  cellSample_ = std::make_unique_for_overwrite<uint32_t[]>(samples);
  if (placeSamples) {
    position_ = std::make_unique_for_overwrite<glm::vec2[]>(samples);
    cellPixel_ = std::make_unique_for_overwrite<uint32_t[]>(samples);
    nearestZ_.assign(samples, kInfinity);
    nearest_.assign(samples, glm::vec4(0));
    firstFragment_.assign(samples, -1);
    pixelMaxZ_.assign(pixels, kInfinity);
    pixelDirty_.assign(pixels, 0);
  }
  // Locals, not members, in the loop: the compiler must otherwise reload
  // members after every uint32_t store (they may alias the ints).
  const int nx = nx_, ny = ny_, spp = nx * ny, x0 = rect_.x0, y0 = rect_.y0;
  const size_t columns = size_t(cellColumns_);
  const bool stratified = stratified_;
  const float ox = float(x0), oy = float(y0), floatNx = float(nx), floatNy = float(ny);
  const SamplePattern& pattern = frame.pattern;
  const PixelSample* table = pattern.all().data();
  const SamplePattern::Stratum* strata = pattern.strata();
  glm::vec2* const position = position_.get();
  uint32_t* const cellPixel = cellPixel_.get();
  uint32_t* const cellSample = cellSample_.get();
  uint32_t pixelIndex = 0;
  for (int y = y0; y < rect_.y1; ++y) {
    const int cellY = (y - y0) * ny;  // the pixel's first cell row
    for (int x = x0; x < rect_.x1; ++x, ++pixelIndex) {
      const uint32_t first = pattern.firstSample(x, y);
      const PixelSample* pixel = table + first;
      const int cellX = (x - x0) * nx;  // the pixel's first cell column
      const size_t pixelCells = size_t(cellY) * columns + size_t(cellX);
      for (int k = 0; k < spp; ++k) {
        size_t cell;
        if (stratified) {
          // The pattern puts one sample in each of the pixel's nx x ny strata.
          const SamplePattern::Stratum st = strata[first + uint32_t(k)];
          cell = pixelCells + size_t(st.y) * columns + st.x;
          if (placeSamples)
            position[cell] = glm::vec2(placeInCell(float(x), pixel[k].offset.x, ox, nx, floatNx, cellX + st.x),
                                       placeInCell(float(y), pixel[k].offset.y, oy, ny, floatNy, cellY + st.y));
        } else {
          // Sample k takes the pixel's cell k; bounds visit the whole pixel.
          cell = pixelCells + size_t(k / nx) * columns + size_t(k % nx);
          if (placeSamples) position[cell] = glm::vec2(float(x) + pixel[k].offset.x, float(y) + pixel[k].offset.y);
        }
        if (placeSamples) cellPixel[cell] = pixelIndex;
        cellSample[cell] = first + uint32_t(k);
      }
    }
  }
  if (placeSamples && (frame.motionBlur || frame.lens.active)) orderByTime(pixels);
}

namespace {

// The bucket's tile with every sum and weight zero.
Tile zeroTile(const FrameContext& frame, int bucket) {
  Tile tile;
  tile.bucket = bucket;
  tile.bucketRect = frame.layout.bucketRect(bucket);
  tile.rect = frame.layout.tileRect(bucket);
  const size_t tilePixels = size_t(tile.rect.width()) * size_t(tile.rect.height());
  tile.weightedColor.assign(tilePixels * 4, 0.0f);
  tile.weight.assign(tilePixels, 0.0f);
  return tile;
}

}  // namespace

Tile BucketHider::emptyTile(const FrameContext& frame, int bucket, RenderStats& stats) {
  if (!frame.taps.available()) return BucketHider(frame, bucket).finish(stats);
  const auto start = Clock::now();
  const BucketHider hider(frame, bucket, /*placeSamples=*/false);
  Tile tile = zeroTile(frame, bucket);
  hider.filterWeightsOnly(tile);
  if (frame.wantDepth) tile.depth.assign(size_t(hider.rect_.width()) * size_t(hider.rect_.height()), kInfinity);
  stats.samples += hider.samples_;
  stats.filterSeconds += std::chrono::duration<double>(Clock::now() - start).count();
  return tile;
}

void BucketHider::orderByTime(size_t pixels) {
  if (frame_.motionBlur) {
    const PixelSample* table = frame_.pattern.all().data();
    // The pattern puts each pixel's samples one in each of its shutter
    // intervals (SamplePattern::timeStratum()), so each (pixel, interval)
    // slot holds exactly one: the order is a placement, and slot k starts at k.
    const int intervals = nx_ * ny_;
    timeIntervals_ = intervals;
    timeStart_.resize(samples_ + 1);
    std::iota(timeStart_.begin(), timeStart_.end(), 0u);
    timeOrder_.resize(samples_);
    slotX_.assign(samples_ + 3, 0.0f);
    slotY_.assign(samples_ + 3, 0.0f);
    slotTime_.assign(samples_ + 3, 0.0f);
    for (size_t s = 0; s < samples_; ++s) {
      const float time = table[cellSample_[s]].time;
      const size_t slot =
          size_t(cellPixel_[s]) * size_t(intervals) + size_t(SamplePattern::timeStratum(time, intervals));
      timeOrder_[slot] = uint32_t(s);
      slotX_[slot] = position_[s].x, slotY_[slot] = position_[s].y, slotTime_[slot] = time;
    }
    return;
  }
  // Depth of field alone: one interval, each pixel's samples in cell order
  // (a counting sort).
  timeIntervals_ = 1;
  timeStart_.assign(pixels + 1, 0);
  for (size_t s = 0; s < samples_; ++s) ++timeStart_[cellPixel_[s] + 1];
  for (size_t k = 1; k < timeStart_.size(); ++k) timeStart_[k] += timeStart_[k - 1];
  timeOrder_.resize(samples_);
  std::vector<uint32_t> next(timeStart_.begin(), timeStart_.end() - 1);
  for (size_t s = 0; s < samples_; ++s) timeOrder_[next[cellPixel_[s]]++] = uint32_t(s);
}

float BucketHider::dissolveNumber(size_t s) const {
  // The pixel's coordinates and the sample's place in the pattern table.
  const uint32_t pixel = cellPixel_[s], width = uint32_t(rect_.width());
  const uint32_t x = uint32_t(rect_.x0) + pixel % width, y = uint32_t(rect_.y0) + pixel / width;
  const uint32_t h = hashMix(x * 0x9e3779b1U ^ hashMix(y * 0x85ebca77U ^ hashMix(cellSample_[s] + 0x27d4eb2fU)));
  return float(h >> 8) * (1.0f / 16777216.0f);
}

void BucketHider::hit(size_t s, float z, const glm::vec3& color, const glm::vec3& opacity, const RasterGrid& grid,
                      float winding) {
  if (grid.opaque) {
    nearestZ_[s] = z;
    nearest_[s] = grid.matte ? glm::vec4(0) : glm::vec4(color, 1.0f);
    pixelDirty_[pixelOf(s)] = 1;
    bucketDirty_ = true;
    return;
  }
  fragments_.push_back({z, color, opacity, grid.matte, grid.surface, firstFragment_[s]});
  firstFragment_[s] = int(fragments_.size() - 1);
}

void BucketHider::solidHit(size_t s, float z, const glm::vec3& color, const glm::vec3& opacity, const RasterGrid& grid,
                           float winding, float zSlack) {
  if (firstSolidHit_.empty()) firstSolidHit_.assign(samples_, -1);
  // Front-facing as shaded, and so for the leaf itself unless its orientation was reversed.
  const bool front = winding * grid.frontSign > 0;
  const int index = int(solidHits_.size());
  solidHits_.push_back({z, color, opacity, grid.solid, grid.surface, front != grid.solid->reversed,
                        grid.surface->attributes().sides == 2, grid.matte, index, zSlack});
  solidNext_.push_back(firstSolidHit_[s]);
  firstSolidHit_[s] = index;
}

void BucketHider::resolveSolids() {
  SolidResolver resolver;
  std::vector<SolidHit> hits, visible;
  for (size_t s = 0; s < samples_; ++s) {
    hits.clear();
    // Behind the nearest opaque point nothing shows, and nothing in front depends on it.
    for (int h = firstSolidHit_[s]; h >= 0; h = solidNext_[size_t(h)])
      if (solidHits_[size_t(h)].z < nearestZ_[s]) hits.push_back(solidHits_[size_t(h)]);
    if (hits.empty()) continue;
    resolver.resolve(hits, visible);
    for (const SolidHit& v : visible) {
      if (v.opacity.x >= 1 && v.opacity.y >= 1 && v.opacity.z >= 1) {  // hides what lies behind it
        nearestZ_[s] = v.z;
        nearest_[s] = v.matte ? glm::vec4(0) : glm::vec4(v.color, 1.0f);
        pixelDirty_[pixelOf(s)] = 1;
        bucketDirty_ = true;
        break;
      }
      fragments_.push_back({v.z, v.color, v.opacity, v.matte, v.surface, firstFragment_[s]});
      firstFragment_[s] = int(fragments_.size() - 1);
    }
  }
}

// One micropolygon (corners a, b, c, d: a to b along u, a to d along v) as
// the point tests see it: one convex part with four edges, or two triangles
// split at the diagonal through the reflex vertex, and the triangles that
// interpolate depth and colour. A still micropolygon is set up once; a
// moving or defocused one again at each sample's time and lens position,
// with the same code.
struct BucketHider::Micropolygon {
  int i, j;       // its place in the grid: edges on the grid's border lie on seams
  int k[4];       // vertex indices of a, b, c, d
  glm::vec3 r[4];  // raster corners (z: depth)
  bool convex = false;
  float sign = 1;
  int partCount = 0;
  ConvexPart parts[2];
  Triangle tris[2];
  glm::vec3 flatC{0}, flatO{0};  // flat shading: the micropolygon's mean colour and opacity
  glm::vec4 flatOpaque{0};       // flatC with alpha 1, or 0 for matte

  // The winding, whether the micropolygon is drawn at all (false: no area,
  // or a back face that is culled), its sign and whether it is convex.
  __attribute__((always_inline)) bool orient(const RasterGrid& grid, float& winding, float& turnB, float& turnD) {
    const glm::vec2 a(r[0]), b(r[1]), c(r[2]), d(r[3]);
    // Twice the signed area, from differences: raster coordinates are
    // large and a micropolygon small, so the shoelace sum of absolute
    // coordinates would lose the sign to cancellation.
    winding = cross(b - a, c - a) + cross(c - a, d - a);
    if (winding == 0) return false;  // no area
    if (grid.cullBackFaces && winding * grid.frontSign < 0) return false;
    // The far side of an opaque closed convex surface is behind its near side.
    if (grid.opaque && grid.cullHiddenBackFaces && winding * grid.outsideSign < 0) return false;
    sign = winding > 0 ? 1.0f : -1.0f;
    const float turnA = cross(a - d, b - a) * sign;
    turnB = cross(b - a, c - b) * sign;
    const float turnC = cross(c - b, d - c) * sign;
    turnD = cross(d - c, a - d) * sign;
    convex = turnA >= 0 && turnB >= 0 && turnC >= 0 && turnD >= 0;
    return true;
  }

  // Sets up the point tests; false when nothing of it is drawn (no area, or
  // a back face that is culled). `forOnePoint`: a moving micropolygon set up
  // for one sample: a convex one gets only its edges (tested one by one with
  // inside(), the same answers as the packed test), and its triangles only
  // once the sample is inside (setTriangles()).
  bool setup(const RasterGrid& grid, bool forOnePoint = false) {
    float winding, turnB, turnD;
    if (!orient(grid, winding, turnB, turnD)) return false;
    const glm::vec2 a(r[0]), b(r[1]), c(r[2]), d(r[3]);
    if (convex) {
      partCount = 1;
      parts[0].edges[0] = EdgeFunction::make(a, b, winding);
      parts[0].edges[1] = EdgeFunction::make(b, c, winding);
      parts[0].edges[2] = EdgeFunction::make(c, d, winding);
      parts[0].edges[3] = EdgeFunction::make(d, a, winding);
      parts[0].empty = false;
      // Edges on the grid's boundary lie on seams shared with other grids.
      if (j == 0) parts[0].edges[0].widen(kSeamSlack);
      if (i + 2 == grid.nu) parts[0].edges[1].widen(kSeamSlack);
      if (j + 2 == grid.nv) parts[0].edges[2].widen(kSeamSlack);
      if (i == 0) parts[0].edges[3].widen(kSeamSlack);
      if (forOnePoint) return true;
      parts[0].pack();
      setTriangles();
      return true;
    }
    partCount = 2;
    if (turnB < 0 || turnD < 0) {
      tris[0].set(k[0], k[1], k[3], r[0], r[1], r[3]);
      tris[1].set(k[1], k[2], k[3], r[1], r[2], r[3]);
    } else {
      tris[0].set(k[0], k[1], k[2], r[0], r[1], r[2]);
      tris[1].set(k[0], k[2], k[3], r[0], r[2], r[3]);
    }
    for (int t = 0; t < 2; ++t) {
      const glm::vec2 p0 = tris[t].p0, p1 = p0 + tris[t].e1, p2 = p0 + tris[t].e2;
      const float w = cross(tris[t].e1, tris[t].e2);
      parts[t].edges[0] = EdgeFunction::make(p0, p1, w);
      parts[t].edges[1] = EdgeFunction::make(p1, p2, w);
      parts[t].edges[2] = EdgeFunction::make(p2, p0, w);
      parts[t].edges[3] = EdgeFunction::make(p0, p0, w);
      parts[t].empty = w == 0;
      parts[t].pack();
    }
    return true;
  }

  // A convex micropolygon's interpolation triangles: split at a to c.
  void setTriangles() {
    tris[0].set(k[0], k[1], k[2], r[0], r[1], r[2]);
    tris[1].set(k[0], k[2], k[3], r[0], r[2], r[3]);
  }
  // setTriangles() for triangleIndexAt(p, 0) alone: the triangle on p's
  // side of the diagonal, and the other only when that one is degenerate;
  // its index. The side picks the corners by index, not by a branch: it is
  // a coin toss for the branch predictor.
  int setTriangleFor(const glm::vec2& p) {
    const glm::vec2 a(r[0]), c(r[2]);
    const int t = cross(c - a, p - a) * sign > 0;  // triangleIndexAt()'s side: 1, the (a, c, d) half
    tris[t].set(k[0], k[1 + t], k[2 + t], r[0], r[1 + t], r[2 + t]);
    if (tris[t].invArea != 0) return t;
    const int o = 1 - t;
    tris[o].set(k[0], k[1 + o], k[2 + o], r[0], r[1 + o], r[2 + o]);
    return o;
  }

  // setup(grid, true), then partHoldingOnePoint(p): the part holding p, or
  // -1. A convex micropolygon's edges are made and tested one at a time, and
  // those after the first that p is outside are never made (the same edges
  // and tests, so the same answer).
  int setUpForPoint(const RasterGrid& grid, const glm::vec2& p) {
    float winding, turnB, turnD;
    if (!orient(grid, winding, turnB, turnD)) return -1;
    if (!convex) {
      if (!setup(grid, /*forOnePoint=*/true)) return -1;  // its two triangles
      return partHoldingOnePoint(p);
    }
    partCount = 1;
    const glm::vec2 a(r[0]), b(r[1]), c(r[2]), d(r[3]);
    const glm::vec2* ends[5] = {&a, &b, &c, &d, &a};
    // Edges on the grid's boundary lie on seams shared with other grids.
    const bool seam[4] = {j == 0, i + 2 == grid.nu, j + 2 == grid.nv, i == 0};
    for (int e = 0; e < 4; ++e) {
      EdgeFunction edge = EdgeFunction::make(*ends[e], *ends[e + 1], winding);
      if (seam[e]) edge.widen(kSeamSlack);
      if (!edge.inside(p.x, p.y)) return -1;
    }
    return 0;
  }

  // Whether p is inside, part by part, with the scalar edge tests (after
  // setup(grid, true)): the part holding it, or -1.
  int partHoldingOnePoint(const glm::vec2& p) const {
    for (int t = 0; t < partCount; ++t) {
      if (partCount > 1 && parts[t].empty) continue;
      const EdgeFunction* e = parts[t].edges;
      if (e[0].inside(p.x, p.y) && e[1].inside(p.x, p.y) && e[2].inside(p.x, p.y) && e[3].inside(p.x, p.y))
        return t;
    }
    return -1;
  }

  void setFlatColor(const RasterGrid& grid) {
    flatC = 0.25f * (grid.Ci[k[0]] + grid.Ci[k[1]] + grid.Ci[k[2]] + grid.Ci[k[3]]);
    flatO = 0.25f * (grid.Oi[k[0]] + grid.Oi[k[1]] + grid.Oi[k[2]] + grid.Oi[k[3]]);
    flatOpaque = grid.matte ? glm::vec4(0) : glm::vec4(flatC, 1.0f);
  }

  // The part holding point p, or -1.
  int partHolding(const glm::vec2& p) const {
    for (int t = 0; t < partCount; ++t)
      if (parts[t].inside(p.x, p.y)) return t;
    return -1;
  }

  // The triangle to interpolate in for point p of part `part`: its index in tris.
  int triangleIndexAt(const glm::vec2& p, int part) const {
    if (!convex) return part;
    const glm::vec2 a(r[0]), c(r[2]);
    const float side = cross(c - a, p - a) * sign;  // > 0: the (a, c, d) half
    // Bitwise, not short-circuit: no branch.
    return int(((side > 0) & (tris[1].invArea != 0)) | (tris[0].invArea == 0));
  }
};

// A sample that passed the depth, bound and inside tests: interpolate in the
// triangle that holds it and keep it if it is nearer. Shared by still and
// moving micropolygons.
inline void BucketHider::sample(size_t s, const Micropolygon& mp, int part, const RasterGrid& grid) {
  sampleInTriangle(s, mp, mp.triangleIndexAt(position_[s], part), grid);
}

// sample() in mp's triangle `triangle`, the one that holds the sample.
inline void BucketHider::sampleInTriangle(size_t s, const Micropolygon& mp, int triangle, const RasterGrid& grid) {
  if (grid.dissolved() && !grid.keeps(dissolveNumber(s))) return;
  const glm::vec2 p = position_[s];
  const Triangle& tri = mp.tris[triangle];
  if (tri.invArea == 0) return;
  float beta, gamma;
  tri.weights(p, &beta, &gamma);
  const float alpha = 1.0f - beta - gamma;
  const float z = alpha * tri.z0 + beta * tri.z1 + gamma * tri.z2;
  if (z >= nearestZ_[s]) return;
  if (grid.trim) {  // the surface's (u, v) at the sample, against the trim curves
    const glm::vec2 uv =
        alpha * grid.trimUv[size_t(tri.k0)] + beta * grid.trimUv[size_t(tri.k1)] + gamma * grid.trimUv[size_t(tri.k2)];
    if (!grid.trim->keeps(uv.x, uv.y)) return;
  }
  if (grid.opaque && !grid.smooth) {
    // The common case, written out: the nearest opaque point so far.
    nearestZ_[s] = z;
    nearest_[s] = mp.flatOpaque;
    pixelDirty_[cellPixel_[s]] = 1;
    bucketDirty_ = true;
    return;
  }
  glm::vec3 C = mp.flatC, O = mp.flatO;
  if (grid.smooth) {
    C = alpha * grid.Ci[tri.k0] + beta * grid.Ci[tri.k1] + gamma * grid.Ci[tri.k2];
    O = alpha * grid.Oi[tri.k0] + beta * grid.Oi[tri.k1] + gamma * grid.Oi[tri.k2];
  }
  // A solid's grid is never opaque: more than its nearest point matters. Its
  // depth may be off by what a seam's slack moves it.
  if (grid.solid)
    solidHit(s, z, C, O, grid, mp.sign, tri.depthChange(2 * kSeamSlack));
  else
    hit(s, z, C, O, grid, mp.sign);
}

// Inlined into the one-sample tests of moving and defocused micropolygons.
__attribute__((always_inline)) inline void BucketHider::sampleAtItsTime(size_t s, glm::vec2 p, Micropolygon& mp,
                                                                       const RasterGrid& grid) {
  if (p.x < std::min(std::min(mp.r[0].x, mp.r[1].x), std::min(mp.r[2].x, mp.r[3].x)) ||
      p.x > std::max(std::max(mp.r[0].x, mp.r[1].x), std::max(mp.r[2].x, mp.r[3].x)) ||
      p.y < std::min(std::min(mp.r[0].y, mp.r[1].y), std::min(mp.r[2].y, mp.r[3].y)) ||
      p.y > std::max(std::max(mp.r[0].y, mp.r[1].y), std::max(mp.r[2].y, mp.r[3].y)))
    return;
  const int part = mp.setUpForPoint(grid, p);
  if (part < 0) return;
  sampleInTriangle(s, mp, mp.convex ? mp.setTriangleFor(p) : part, grid);
}

void BucketHider::rasterize(const RasterGrid& grid, RenderStats& stats) {
  const auto start = Clock::now();
  // Invariant 6: a frame with no motion and no depth of field never takes
  // the blurred path.
  if (grid.discs())
    rasterizeDiscs(grid, stats);
  else if (grid.moving() || frame_.lens.active)
    rasterizeBlurred(grid, stats);
  else
    rasterizeStill(grid, stats);
  stats.sampleSeconds += std::chrono::duration<double>(Clock::now() - start).count();
}

// Inlined: the still path calls it for every micropolygon.
__attribute__((always_inline)) inline void BucketHider::cellsTouched(float minX, float minY, float maxX, float maxY,
                                                                    int& cx0, int& cy0, int& cx1, int& cy1) const {
  const float bx0 = float(rect_.x0), bx1 = float(rect_.x1), by0 = float(rect_.y0), by1 = float(rect_.y1);
  cx0 = cellOf(std::max(minX, bx0), bx0, nx_);
  cx1 = std::min(cellColumns_ - 1, cellOf(std::min(maxX, bx1), bx0, nx_));
  cy0 = cellOf(std::max(minY, by0), by0, ny_);
  cy1 = std::min(cellRows_ - 1, cellOf(std::min(maxY, by1), by0, ny_));
  if (!stratified_) {  // whole pixels: a sample may lie anywhere in its pixel
    cx0 -= cx0 % nx_, cy0 -= cy0 % ny_;
    cx1 = std::min(cellColumns_ - 1, cx1 - cx1 % nx_ + nx_ - 1);
    cy1 = std::min(cellRows_ - 1, cy1 - cy1 % ny_ + ny_ - 1);
  }
}

// Still micropolygons: each is set up once (on its first candidate sample)
// and tested against the cells its bound touches, four cells at a time.
void BucketHider::rasterizeStill(const RasterGrid& grid, RenderStats& stats) {
  const int nu = grid.nu;
  const float bx0 = float(rect_.x0), bx1 = float(rect_.x1), by0 = float(rect_.y0), by1 = float(rect_.y1);
  const bool opaque = grid.opaque;

  // Blocks of micropolygons are first tested as a whole: a block outside the
  // bucket, or hidden behind opaque samples nearer than all of it, is skipped
  // without looking at its micropolygons (the back of a closed surface).
  constexpr int kBlock = 4;
  const int nv = grid.nv;
  for (int bj = 0; bj + 1 < nv; bj += kBlock)
    for (int bi = 0; bi + 1 < nu; bi += kBlock) {
      const int iEnd = std::min(bi + kBlock, nu - 1), jEnd = std::min(bj + kBlock, nv - 1);
      float bMinX = INFINITY, bMinY = INFINITY, bMaxX = -INFINITY, bMaxY = -INFINITY, bMinZ = INFINITY;
      for (int j = bj; j <= jEnd; ++j)
        for (int i = bi; i <= iEnd; ++i) {
          const glm::vec3& r = grid.raster[size_t(j) * size_t(nu) + size_t(i)];
          if (std::isnan(r.x)) continue;
          bMinX = std::min(bMinX, r.x), bMaxX = std::max(bMaxX, r.x);
          bMinY = std::min(bMinY, r.y), bMaxY = std::max(bMaxY, r.y);
          bMinZ = std::min(bMinZ, r.z);
        }
      if (bMaxX < bx0 || bMinX >= bx1 || bMaxY < by0 || bMinY >= by1) continue;
      if (occluded(bMinX, bMinY, bMaxX, bMaxY, bMinZ)) {
        stats.occludedBlocks++;
        continue;
      }
      stats.testedBlocks++;
      for (int j = bj; j < jEnd; ++j) {
        for (int i = bi; i < iEnd; ++i) {
          const int ka = j * nu + i, kb = ka + 1, kd = ka + nu, kc = kd + 1;
          const glm::vec3 &ra = grid.raster[ka], &rb = grid.raster[kb], &rc = grid.raster[kc], &rd = grid.raster[kd];
          if (grid.clipped && (std::isnan(ra.x) || std::isnan(rb.x) || std::isnan(rc.x) || std::isnan(rd.x)))
            continue;  // a vertex was clipped
          const float minX = std::min(std::min(ra.x, rb.x), std::min(rc.x, rd.x));
          const float maxX = std::max(std::max(ra.x, rb.x), std::max(rc.x, rd.x));
          const float minY = std::min(std::min(ra.y, rb.y), std::min(rc.y, rd.y));
          const float maxY = std::max(std::max(ra.y, rb.y), std::max(rc.y, rd.y));
          if (maxX < bx0 || minX >= bx1 || maxY < by0 || minY >= by1) continue;
          const float minZ = std::min(std::min(ra.z, rb.z), std::min(rc.z, rd.z));

          // Edge functions and interpolation triangles are set up only once a
          // sample passes the cheap depth and bound tests: most micropolygons of
          // a deep scene are hidden and never need them.
          bool prepared = false;
          Micropolygon mp;
          auto prepare = [&]() -> bool {
            prepared = true;
            mp.i = i, mp.j = j;
            mp.k[0] = ka, mp.k[1] = kb, mp.k[2] = kc, mp.k[3] = kd;
            mp.r[0] = ra, mp.r[1] = rb, mp.r[2] = rc, mp.r[3] = rd;
            if (!mp.setup(grid)) return false;
            if (!grid.smooth) mp.setFlatColor(grid);
            return true;
          };

          // The cells (strata) the bound touches.
          int cx0, cy0, cx1, cy1;
          cellsTouched(minX, minY, maxX, maxY, cx0, cy0, cx1, cy1);

          using Lanes = EdgeQuad::Lanes;
          using Mask = EdgeQuad::Mask;
          for (int cy = cy0; cy <= cy1; ++cy) {
            const size_t rowBase = size_t(cy) * size_t(cellColumns_);
            if (cellColumns_ < 4) {  // a bucket narrower than four cells: one cell at a time
              for (int cx = cx0; cx <= cx1; ++cx) {
                const size_t s = rowBase + size_t(cx);
                if (opaque && minZ >= nearestZ_[s]) continue;
                const glm::vec2 p = position_[s];
                if (p.x < minX || p.x > maxX || p.y < minY || p.y > maxY) continue;
                if (!prepared && !prepare()) goto nextMicropolygon;
                const int part = mp.partHolding(p);
                if (part >= 0) sample(s, mp, part, grid);
              }
              continue;
            }
            // Four cells of the row at a time, with the same tests as one at
            // a time but one branch per four cells (each test alone is poorly
            // predicted). The last group is shifted left to stay in the row;
            // lanes outside [cx0, cx1] or already visited are masked off.
            for (int g = cx0; g <= cx1; g += 4) {
              const int first = std::min(g, cellColumns_ - 4);
              const size_t s0 = rowBase + size_t(first);
              Lanes z, xy0, xy1;
              std::memcpy(&z, &nearestZ_[s0], sizeof z);
              std::memcpy(&xy0, &position_[s0], sizeof xy0);
              std::memcpy(&xy1, &position_[s0 + 2], sizeof xy1);
              const Lanes x = __builtin_shufflevector(xy0, xy1, 0, 2, 4, 6);
              const Lanes y = __builtin_shufflevector(xy0, xy1, 1, 3, 5, 7);
              const Mask cell = Mask{0, 1, 2, 3} + first;
              Mask candidates = (cell >= g) & (cell <= cx1);
              if (opaque) candidates &= ~(minZ >= z);
              candidates &= ~((x < minX) | (x > maxX) | (y < minY) | (y > maxY));
              int bits = Four::bits(candidates);
              if (!bits) continue;
              if (!prepared && !prepare()) goto nextMicropolygon;
              const Mask in0 = mp.parts[0].insideLanes(x, y);
              const Mask in1 = mp.partCount > 1 ? mp.parts[1].insideLanes(x, y) : Mask{};
              const int bits0 = Four::bits(in0);
              bits &= bits0 | Four::bits(in1);
              for (; bits; bits &= bits - 1) {  // in cell order
                const int k = __builtin_ctz(unsigned(bits));
                sample(s0 + size_t(k), mp, (bits0 >> k) & 1 ? 0 : 1, grid);
              }
            }
          }
        nextMicropolygon:;
        }
      }
    }
}

namespace {

// Where a grid's keys put a time t of the shutter: between key `key` and
// key + 1, a fraction f of the way.
struct KeySpan {
  int key;
  float f;
};

KeySpan spanAt(const std::vector<float>& keyTimes, float t) {
  int key = 0;
  while (key + 2 < int(keyTimes.size()) && t > keyTimes[size_t(key) + 1]) ++key;
  const float t0 = keyTimes[size_t(key)], t1 = keyTimes[size_t(key) + 1];
  return {key, t1 > t0 ? std::clamp((t - t0) / (t1 - t0), 0.0f, 1.0f) : 0.0f};
}

// Vertex k of a moving grid at a time.
glm::vec3 vertexAt(const RasterGrid& grid, int k, KeySpan span) {
  const glm::vec3& a = grid.keyRaster[size_t(span.key)][size_t(k)];
  const glm::vec3& b = grid.keyRaster[size_t(span.key) + 1][size_t(k)];
  return a + span.f * (b - a);
}

// A moving micropolygon's bounds, cheaply: over each span between keys its
// corners move linearly, so at a fraction f of the span each lies in the box
// [lo + f dlo, hi + f dhi], lo and hi the corners' box at the span's start,
// dlo and dhi the least and most any corner moves along each axis over the
// span. The box is conservative (exact for a translation), so it only
// skips samples the exact test at the sample's time would reject.
struct MicropolygonSweep {
  // With more keys than this, the last span covers all the rest, in which
  // the corners are anywhere in [lo + min(0, dlo), hi + max(0, dhi)].
  static constexpr int kSpans = 8;
  int spans = 0;
  bool lastWidened = false;
  glm::vec3 lo[kSpans], hi[kSpans], dlo[kSpans], dhi[kSpans];

  void set(const RasterGrid& grid, const int (&k)[4]) {
    const int keys = int(grid.keyRaster.size());
    spans = std::min(keys - 1, kSpans);
    lastWidened = keys - 1 > kSpans;
    for (int j = 0; j < spans; ++j) {
      const auto& a = grid.keyRaster[size_t(j)];
      const int endKey = j + 1 == spans ? keys - 1 : j + 1;
      lo[j] = hi[j] = a[size_t(k[0])];
      dlo[j] = glm::vec3(INFINITY), dhi[j] = glm::vec3(-INFINITY);
      for (int c = 0; c < 4; ++c) {
        const glm::vec3& start = a[size_t(k[c])];
        lo[j] = glm::min(lo[j], start), hi[j] = glm::max(hi[j], start);
        for (int key = j + 1; key <= endKey; ++key) {
          const glm::vec3 d = grid.keyRaster[size_t(key)][size_t(k[c])] - start;
          dlo[j] = glm::min(dlo[j], d), dhi[j] = glm::max(dhi[j], d);
        }
      }
    }
  }
  // The box of span j between its fractions f0 <= f1.
  void spanBox(int j, float f0, float f1, glm::vec3& boxLo, glm::vec3& boxHi) const {
    if (j + 1 == spans && lastWidened) f0 = 0, f1 = 1;
    boxLo = lo[j] + glm::min(f0 * dlo[j], f1 * dlo[j]);
    boxHi = hi[j] + glm::max(f0 * dhi[j], f1 * dhi[j]);
    if (j + 1 == spans && lastWidened) boxLo = glm::min(boxLo, lo[j]), boxHi = glm::max(boxHi, hi[j]);
  }
  // The bound over the shutter fractions [t0, t1].
  void bound(const std::vector<float>& keyTimes, float t0, float t1, float& minX, float& minY, float& minZ,
             float& maxX, float& maxY, float& maxZ) const {
    if (spans == 1 && !lastWidened && keyTimes.front() == 0 && keyTimes.back() == 1) {  // the usual: two keys
      const glm::vec3 boxLo = lo[0] + glm::min(t0 * dlo[0], t1 * dlo[0]);
      const glm::vec3 boxHi = hi[0] + glm::max(t0 * dhi[0], t1 * dhi[0]);
      minX = boxLo.x, minY = boxLo.y, minZ = boxLo.z, maxX = boxHi.x, maxY = boxHi.y, maxZ = boxHi.z;
      return;
    }
    glm::vec3 boxLo(INFINITY), boxHi(-INFINITY);
    for (int j = 0; j < spans; ++j) {
      const float s0 = keyTimes[size_t(j)], s1 = j + 1 == spans ? keyTimes.back() : keyTimes[size_t(j) + 1];
      if (t1 < s0 || t0 > s1) continue;
      const float length = s1 - s0;
      const float f0 = length > 0 ? std::clamp((t0 - s0) / length, 0.0f, 1.0f) : 0.0f;
      const float f1 = length > 0 ? std::clamp((t1 - s0) / length, 0.0f, 1.0f) : 1.0f;
      glm::vec3 l, h;
      spanBox(j, f0, f1, l, h);
      boxLo = glm::min(boxLo, l), boxHi = glm::max(boxHi, h);
    }
    minX = boxLo.x, minY = boxLo.y, minZ = boxLo.z, maxX = boxHi.x, maxY = boxHi.y, maxZ = boxHi.z;
  }
  // Whether raster point p may lie in the micropolygon at a sample's time
  // (its span and fraction, as spanAt() gives them), within `pad`.
  bool mayHold(KeySpan span, const glm::vec2& p, float pad) const {
    const int j = std::min(span.key, spans - 1);
    glm::vec3 l, h;
    spanBox(j, span.f, span.f, l, h);
    return p.x >= l.x - pad && p.x <= h.x + pad && p.y >= l.y - pad && p.y <= h.y + pad;
  }
};

// Whether a micropolygon moving linearly from its corners at key 0 to those
// at key 1 is culled for facing away at every sample's time, so that no
// sample needs the exact test. setup() computes the winding at a fraction f
// in float from corners a + f (b - a); here it is the exact quadratic in f
// (in double), which must stay on the culled side over [0, 1] by more than
// that float computation can be off: each corner by at most 6 u M (u the
// float unit roundoff, M the largest coordinate), the winding then by at
// most u (96 L M + 32 L^2) (L the longest edge extent, at a key since edges
// move linearly); twice that is the margin.
bool facesAwayThroughout(const RasterGrid& grid, const int (&k)[4]) {
  float away;  // culled where winding * away < 0
  if (grid.cullBackFaces)
    away = grid.frontSign;
  else if (grid.opaque && grid.cullHiddenBackFaces)
    away = grid.outsideSign;
  else
    return false;
  const std::vector<glm::vec3>&a = grid.keyRaster[0], &b = grid.keyRaster[1];
  {  // Most micropolygons face the eye at shutter open: done, cheaply.
    const glm::vec2 ra(a[size_t(k[0])]), rb(a[size_t(k[1])]), rc(a[size_t(k[2])]), rd(a[size_t(k[3])]);
    if ((cross(rb - ra, rc - ra) + cross(rc - ra, rd - ra)) * away >= 0) return false;
  }
  glm::dvec2 p0[4], p1[4];  // corners at f = 0 and their motion to f = 1
  double largest = 0, loX = INFINITY, hiX = -INFINITY, loY = INFINITY, hiY = -INFINITY;
  double loX1 = INFINITY, hiX1 = -INFINITY, loY1 = INFINITY, hiY1 = -INFINITY;
  for (int c = 0; c < 4; ++c) {
    const glm::vec3 &ra = a[size_t(k[c])], &rb = b[size_t(k[c])];
    p0[c] = glm::dvec2(ra.x, ra.y);
    p1[c] = glm::dvec2(rb.x, rb.y) - p0[c];
    largest = std::max({largest, std::abs(double(ra.x)), std::abs(double(ra.y)), std::abs(double(rb.x)),
                        std::abs(double(rb.y))});
    loX = std::min(loX, double(ra.x)), hiX = std::max(hiX, double(ra.x));
    loY = std::min(loY, double(ra.y)), hiY = std::max(hiY, double(ra.y));
    loX1 = std::min(loX1, double(rb.x)), hiX1 = std::max(hiX1, double(rb.x));
    loY1 = std::min(loY1, double(rb.y)), hiY1 = std::max(hiY1, double(rb.y));
  }
  const double edge = std::max({hiX - loX, hiY - loY, hiX1 - loX1, hiY1 - loY1});
  constexpr double u = std::numeric_limits<float>::epsilon() / 2;
  const double margin = 2 * u * (96 * edge * largest + 32 * edge * edge);
  // Edges from a, each linear in f: e = e0 + f e1.
  auto cross2 = [](const glm::dvec2& x, const glm::dvec2& y) { return x.x * y.y - x.y * y.x; };
  const glm::dvec2 u0 = p0[1] - p0[0], u1 = p1[1] - p1[0];  // a to b
  const glm::dvec2 v0 = p0[2] - p0[0], v1 = p1[2] - p1[0];  // a to c
  const glm::dvec2 w0 = p0[3] - p0[0], w1 = p1[3] - p1[0];  // a to d
  // winding(f) = alpha + beta f + gamma f^2, times `away`.
  const double alpha = away * (cross2(u0, v0) + cross2(v0, w0));
  const double beta = away * (cross2(u0, v1) + cross2(u1, v0) + cross2(v0, w1) + cross2(v1, w0));
  const double gamma = away * (cross2(u1, v1) + cross2(v1, w1));
  double most = std::max(alpha, alpha + beta + gamma);
  if (gamma < 0) {  // concave: its peak may lie inside
    const double f = -beta / (2 * gamma);
    if (f > 0 && f < 1) most = std::max(most, alpha + f * (beta + f * gamma));
  }
  return most < -margin;
}

}  // namespace

// Moving or defocused micropolygons. Each sample sees the micropolygon where
// its own time and lens position put it. The shutter is cut into as many
// intervals as a pixel has samples (each pixel has exactly one sample in
// each); in each interval a micropolygon visits only the samples of that
// interval inside its bound over the interval, grown by its circle of
// confusion, and is set up again for each.
void BucketHider::rasterizeBlurred(const RasterGrid& grid, RenderStats& stats) {
  const int nu = grid.nu, nv = grid.nv;
  const bool moves = grid.moving();
  const ThinLens& lens = frame_.lens;
  const int intervals = moves ? timeIntervals_ : 1;
  const int width = rect_.width();
  const float bx0 = float(rect_.x0), bx1 = float(rect_.x1), by0 = float(rect_.y0), by1 = float(rect_.y1);
  const bool opaque = grid.opaque;
  const PixelSample* table = frame_.pattern.all().data();
  const bool wideLanes = wideLanesInUse();
  // Vertex k over every key.
  auto addVertex = [&](auto& box, int k) {
    if (moves)
      box.add(grid.sweptLo[size_t(k)], grid.sweptHi[size_t(k)]);
    else
      box.add(grid.raster[size_t(k)]);
  };
  // A bound of raster points grown by the circle of confusion over their depths.
  struct Box {
    float minX = INFINITY, minY = INFINITY, maxX = -INFINITY, maxY = -INFINITY, minZ = INFINITY, maxZ = -INFINITY;
    void add(const glm::vec3& r) { add(r, r); }
    void add(const glm::vec3& lo, const glm::vec3& hi) {
      minX = std::min(minX, lo.x), maxX = std::max(maxX, hi.x);
      minY = std::min(minY, lo.y), maxY = std::max(maxY, hi.y);
      minZ = std::min(minZ, lo.z), maxZ = std::max(maxZ, hi.z);
    }
    void defocus(const ThinLens& lens, float pad) {
      glm::vec2 c(pad);
      if (lens.active) c += lens.confusion(minZ, maxZ);
      minX -= c.x, maxX += c.x, minY -= c.y, maxY += c.y;
    }
  };
  constexpr float kPad = kBoundPad;
  // Locals, not members, in the sample loop: stores through the hider's
  // arrays would otherwise make the compiler reload every member.
  const uint32_t* const timeStart = timeStart_.data();
  const uint32_t* const timeOrder = timeOrder_.data();
  const uint32_t* const cellSample = cellSample_.get();
  const glm::vec2* const position = position_.get();
  const float* const nearestZ = nearestZ_.data();

  MicropolygonSweep sweep;
  const size_t slots = size_t(timeIntervals_);
  // The usual motion: two keys, at shutter open and close, and no lens. A
  // micropolygon then sweeps linearly over the whole shutter, and each pixel
  // its sweep touches is visited once, for the shutter intervals in which it
  // may lie over the pixel (solved from the sweep's bounds), instead of
  // visiting the pixels of each interval's bound in turn.
  const bool linearSweep = moves && !lens.active && grid.keyRaster.size() == 2 && grid.keyTimes.front() == 0 &&
                           grid.keyTimes.back() == 1;
  // The times t in [0, 1] where lo + t * dlo <= hi1 and hi + t * dhi >= lo1
  // (a sweep's extent along one axis overlapping [lo1, hi1]), widened by
  // `pad`. `invDlo`, `invDhi`: 1 / dlo and 1 / dhi, so that a row of pixels
  // needs no division; the product differs from the quotient by an ulp, far
  // inside the kTimePad the times are widened by, so the pixels' candidates
  // are still every sample the bound at its time would pass.
  auto overlapTimes = [](float lo, float dlo, float invDlo, float hi, float dhi, float invDhi, float lo1, float hi1,
                         float pad, float& t0, float& t1) {
    t0 = 0, t1 = 1;
    const float a = hi1 + pad - lo, b = lo1 - pad - hi;  // need t * dlo <= a and t * dhi >= b
    if (dlo > 0) t1 = std::min(t1, a * invDlo);
    else if (dlo < 0) t0 = std::max(t0, a * invDlo);
    else if (a < 0) t1 = -1;
    if (dhi > 0) t0 = std::max(t0, b * invDhi);
    else if (dhi < 0) t1 = std::min(t1, b * invDhi);
    else if (b > 0) t1 = -1;
  };
  using Lanes = EdgeQuad::Lanes;
  using Mask = EdgeQuad::Mask;
  const float* const slotX = slotX_.data();
  const float* const slotY = slotY_.data();
  const float* const slotTime = slotTime_.data();
  // A micropolygon of a linear sweep, waiting to be swept with the others
  // of its row of a block (sweepRow()).
  struct Moving {
    Micropolygon mp;
    glm::vec3 opened[4], travel[4];  // its corners at shutter open, and how far they move
    float loX, loY, hiX, hiY, dloX, dloY, dhiX, dhiY;  // its MicropolygonSweep (one span)
    float minZ;                                        // its nearest depth over the shutter
    MovingQuadLanes quad;
  };
  // Sample s at shutter fraction f, for micropolygon m: where f puts it,
  // its bound there, its edges, its triangles (what test() below does for
  // other motion). Out of line: only samples where m is not convex come here.
  auto testOne = [&](Moving& m, size_t s, const glm::vec2 p, float f) __attribute__((noinline)) {
    Micropolygon& mp = m.mp;
    for (int c = 0; c < 4; ++c) mp.r[c] = m.opened[c] + f * m.travel[c];
    sampleAtItsTime(s, p, mp, grid);
  };
  // Sample s inside convex micropolygon m at fraction f (MovingQuadLanes
  // said so): what testOne() does then, without its tests.
  auto insideOne = [&](Moving& m, size_t s, const glm::vec2 p, float f, bool positive) {
    Micropolygon& mp = m.mp;
    for (int c = 0; c < 4; ++c) mp.r[c] = m.opened[c] + f * m.travel[c];
    mp.sign = positive ? 1.0f : -1.0f;
    mp.convex = true;
    mp.partCount = 1;
    sampleInTriangle(s, mp, mp.setTriangleFor(p), grid);
  };
  // The micropolygons of a linear sweep's row of a block (neighbours, which
  // sweep over nearly the same pixels) swept together, four samples at a
  // time, so that the poorly predicted branch of each test becomes one per
  // four samples. First the slots of each pixel's shutter intervals against
  // the bound of the row's sweeps at their samples' times (contiguous slots:
  // one load each of x, y and time), into a buffer; then, for each buffered
  // sample and each micropolygon in turn, its own sweep's bound at the
  // sample's time (the same test as one at a time), its depth and the
  // micropolygon at the sample's time (MovingQuadLanes). A sample sees the
  // micropolygons in their order, as one at a time (what the samples see
  // does not depend on the order in which the samples are visited), so the
  // image is the same.
  auto sweepRowBody = [&](Moving* row, int members) __attribute__((always_inline)) {
    float loX = row[0].loX, loY = row[0].loY, hiX = row[0].hiX, hiY = row[0].hiY;
    float dloX = row[0].dloX, dloY = row[0].dloY, dhiX = row[0].dhiX, dhiY = row[0].dhiY;
    for (int m = 1; m < members; ++m) {  // the box holding each sweep at every time
      loX = std::min(loX, row[m].loX), loY = std::min(loY, row[m].loY);
      hiX = std::max(hiX, row[m].hiX), hiY = std::max(hiY, row[m].hiY);
      dloX = std::min(dloX, row[m].dloX), dloY = std::min(dloY, row[m].dloY);
      dhiX = std::max(dhiX, row[m].dhiX), dhiY = std::max(dhiY, row[m].dhiY);
    }
    const float minX = loX + std::min(0.0f, dloX) - kPad, maxX = hiX + std::max(0.0f, dhiX) + kPad;
    const float minY = loY + std::min(0.0f, dloY) - kPad, maxY = hiY + std::max(0.0f, dhiY) + kPad;
    if (maxX < bx0 || minX >= bx1 || maxY < by0 || minY >= by1) return;
    const int px0 = int(std::max(minX, bx0)), px1 = std::min(rect_.x1 - 1, int(maxX));
    const int py0 = int(std::max(minY, by0)), py1 = std::min(rect_.y1 - 1, int(maxY));
    const float n = float(intervals);
    constexpr float kTimePad = 1e-4f;  // rounding of the solved times
    const float invDloX = 1.0f / dloX, invDhiX = 1.0f / dhiX, invDloY = 1.0f / dloY, invDhiY = 1.0f / dhiY;
    constexpr int kBuffer = kSweepBuffer;
    uint32_t buffer[kBuffer + 4];  // slots; four more: the last group's unused lanes
    // The buffered samples against each member, N samples at a time.
    // Inlined into flushNarrow() and flushWide() below, one per width (see
    // simd_lanes.h on why GCC's ABI note is silenced in this file).
    auto flushLanes = [&]<int N>(int count) __attribute__((always_inline)) {
      using L = SimdLanes<N>;
      using F = typename L::Float;
      using M = typename L::Int;
      // The buffered samples' positions, times and indices, in lanes' order;
      // N more: the last group's unused lanes.
      alignas(32) float bx[kSweepBuffer + 8], by[kSweepBuffer + 8], bt[kSweepBuffer + 8];
      uint32_t bs[kSweepBuffer + 8];
      const float *const xs = slotX, *const ys = slotY, *const ts = slotTime;
      const uint32_t* const order = timeOrder;
      const float* const depths = nearestZ;  // (read again after each hit: the hits write it)
      const bool hidesBehind = opaque;
      for (int k = 0; k < count + N; ++k) {
        const uint32_t slot = buffer[k < count ? k : 0];
        bx[k] = xs[slot], by[k] = ys[slot], bt[k] = ts[slot], bs[k] = order[slot];
      }
      const M iota = L::iota();
      for (int member = 0; member < members; ++member) {
        Moving& m = row[member];
        // Its sweep's bound at each sample's time (spanAt() and mayHold(),
        // written out for one span): the samples that pass, in order.
        int passed[kSweepBuffer + 8];
        int passing = 0;
        for (int q = 0; q < count; q += N) {
          F x, y, t;
          std::memcpy(&x, bx + q, sizeof x);
          std::memcpy(&y, by + q, sizeof y);
          std::memcpy(&t, bt + q, sizeof t);
          const M outside = (x < m.loX + t * m.dloX - kBoundPad) | (x > m.hiX + t * m.dhiX + kBoundPad) |
                            (y < m.loY + t * m.dloY - kBoundPad) | (y > m.hiY + t * m.dhiY + kBoundPad);
          const int bits = L::bits(((iota + q) < count) & ~outside);
          // Appended without a branch, four lanes at a time.
          for (int h = 0; h < N; h += 4) {
            const int four = (bits >> h) & 15;
            Mask lanes;
            std::memcpy(&lanes, kPassedLanes[four], sizeof lanes);
            lanes += q + h;
            std::memcpy(passed + passing, &lanes, sizeof lanes);
            passing += kPassedCount[four];
          }
        }
        for (int k = 0; k < N; ++k) passed[passing + k] = passed[0];
        // Then their depth and the micropolygon at their times, N at a time.
        for (int q = 0; q < passing; q += N) {
          int lanes = passing - q >= N ? (1 << N) - 1 : (1 << (passing - q)) - 1;
          F x, y, f, z;
          uint32_t s[N];
          for (int k = 0; k < N; ++k) {
            const int b = passed[q + k];
            s[k] = bs[b];
            x[k] = bx[b], y[k] = by[b], f[k] = std::clamp(bt[b], 0.0f, 1.0f);
            z[k] = depths[s[k]];
          }
          if (hidesBehind) lanes &= ~L::bits(m.minZ >= z);
          if (!lanes) continue;
          const MovingQuadLanes::Result r = m.quad.test<N>(x, y, f, lanes);
          for (int todo = r.inside | r.concave; todo; todo &= todo - 1) {
            const int k = __builtin_ctz(unsigned(todo));
            const glm::vec2 p(x[k], y[k]);
            if ((r.concave >> k) & 1)
              testOne(m, s[k], p, f[k]);
            else
              insideOne(m, s[k], p, f[k], (r.positive >> k) & 1);
          }
        }
      }
    };
    // Out of line: they run once per row or so, and inlined they would make
    // the slot loop keep its values in memory.
    auto flushNarrow = [&](int count) __attribute__((noinline)) { flushLanes.template operator()<4>(count); };
#if defined(__x86_64__)
    // The same tests eight at a time, where the processor has AVX2 (no FMA:
    // the same products and sums, so the same image).
    auto flushWide = [&](int count) __attribute__((noinline, target("avx2"))) {
      flushLanes.template operator()<8>(count);
    };
#endif
    auto flush = [&](int count) {
      if (count == 0) return;
#if defined(__x86_64__)
      if (wideLanes) return flushWide(count);
#endif
      flushNarrow(count);
    };
    // Locals for the slot loop (the stores to the buffer would otherwise
    // make the compiler reload them from the closure).
    const float* const xs = slotX;
    const float* const ys = slotY;
    const float* const ts = slotTime;
    const int lastInterval = intervals - 1, bucketX0 = rect_.x0, bucketY0 = rect_.y0;
    const size_t slotsPerPixel = slots, bucketWidth = size_t(width);
    // The bounds in every lane, made once (the same values, so the same sums).
    const Lanes loX4 = Lanes{} + loX, loY4 = Lanes{} + loY, hiX4 = Lanes{} + hiX, hiY4 = Lanes{} + hiY;
    const Lanes dloX4 = Lanes{} + dloX, dloY4 = Lanes{} + dloY, dhiX4 = Lanes{} + dhiX, dhiY4 = Lanes{} + dhiY;
    int count = 0;
    for (int py = py0; py <= py1; ++py) {
      float ty0, ty1;
      overlapTimes(loY, dloY, invDloY, hiY, dhiY, invDhiY, float(py), float(py + 1), kPad, ty0, ty1);
      if (ty0 > ty1) continue;
      const size_t rowSlots = size_t(py - bucketY0) * bucketWidth;
      // Four pixels of the row at a time: overlapTimes() along x, lane by lane.
      for (int px4 = px0; px4 <= px1; px4 += 4) {
        const Lanes left = Lanes{0, 1, 2, 3} + float(px4);  // float(px) for each lane's pixel px
        const Lanes a = (left + 1.0f + kPad) - loX, b = (left - kPad) - hiX;
        Lanes tx0 = Lanes{} + 0.0f, tx1 = Lanes{} + 1.0f;
        if (dloX > 0) tx1 = Four::min(tx1, a * invDloX);
        else if (dloX < 0) tx0 = Four::max(tx0, a * invDloX);
        else tx1 = a < 0 ? Lanes{} - 1.0f : tx1;
        if (dhiX > 0) tx0 = Four::max(tx0, b * invDhiX);
        else if (dhiX < 0) tx1 = Four::min(tx1, b * invDhiX);
        else tx1 = b > 0 ? Lanes{} - 1.0f : tx1;
        const Lanes t0 = Four::max(tx0, Lanes{} + ty0) - kTimePad, t1 = Four::min(tx1, Lanes{} + ty1) + kTimePad;
        int pixels = Four::bits(~(t0 > t1) & ((Mask{0, 1, 2, 3} + px4) <= px1));
        // int(t * n), truncated toward zero, lane by lane; clamped first so
        // that the lanes skipped (whose times may be far outside the
        // shutter) convert too. The lanes kept have -kTimePad <= t0 <= t1 <= 1 + kTimePad.
        const Mask first0 = __builtin_convertvector(Four::min(t0, Lanes{} + 2.0f) * n, Mask);
        const Mask last0 = __builtin_convertvector(Four::max(t1, Lanes{} - 2.0f) * n, Mask);
        for (; pixels; pixels &= pixels - 1) {
          const int k = __builtin_ctz(unsigned(pixels));
          const int i0 = std::max(0, first0[k]), i1 = std::min(lastInterval, last0[k]);
          const size_t first = (rowSlots + size_t(px4 + k - bucketX0)) * slotsPerPixel;
          for (int g = i0; g <= i1; g += 4) {
            // The sweeps' bound at each slot's sample's time.
            const size_t base = first + size_t(g);
            Lanes x, y, t;
            std::memcpy(&x, xs + base, sizeof x);
            std::memcpy(&y, ys + base, sizeof y);
            std::memcpy(&t, ts + base, sizeof t);
            const Mask outside = (x < loX4 + t * dloX4 - kPad) | (x > hiX4 + t * dhiX4 + kPad) |
                                 (y < loY4 + t * dloY4 - kPad) | (y > hiY4 + t * dhiY4 + kPad);
            const int bits = Four::bits(((Mask{0, 1, 2, 3} + g) <= i1) & ~outside);
            // Appended without a branch: the lanes that passed, in order.
            Mask slotsPassed;
            std::memcpy(&slotsPassed, kPassedLanes[bits], sizeof slotsPassed);
            slotsPassed += int(base);
            std::memcpy(buffer + count, &slotsPassed, sizeof slotsPassed);
            count += kPassedCount[bits];
            if (count > kBuffer - 4) flush(count), count = 0;
          }
        }
      }
    }
    flush(count);
  };
  // Out of line (it would crowd the block loop's registers), and compiled a
  // second time for AVX2 where the processor has it: the same four-lane
  // code with three-operand instructions.
  auto sweepRowNarrow = [&](Moving* row, int members) __attribute__((noinline)) { sweepRowBody(row, members); };
#if defined(__x86_64__)
  auto sweepRowWide = [&](Moving* row, int members) __attribute__((noinline, target("avx2"))) {
    sweepRowBody(row, members);
  };
#endif
  auto sweepRow = [&](Moving* row, int members) {
#if defined(__x86_64__)
    if (wideLanes) return sweepRowWide(row, members);
#endif
    sweepRowNarrow(row, members);
  };

  // Micropolygon (i, j) and its bound over the whole shutter and lens;
  // false when it misses the bucket or is culled throughout.
  auto begin = [&](Micropolygon& mp, int i, int j, Box& whole) {
    mp.i = i, mp.j = j;
    mp.k[0] = j * nu + i, mp.k[1] = mp.k[0] + 1, mp.k[3] = mp.k[0] + nu, mp.k[2] = mp.k[3] + 1;
    if (grid.clipped) {
      bool clipped = false;
      for (int c = 0; c < 4; ++c) clipped = clipped || std::isnan(grid.raster[size_t(mp.k[c])].x);
      if (clipped) return false;
    }
    // Most of a block's micropolygons miss a bucket the block touches.
    for (int c = 0; c < 4; ++c) addVertex(whole, mp.k[c]);
    whole.defocus(lens, kPad);
    if (whole.maxX < bx0 || whole.minX >= bx1 || whole.maxY < by0 || whole.minY >= by1) return false;
    if (linearSweep && facesAwayThroughout(grid, mp.k)) return false;
    if (!grid.smooth) mp.setFlatColor(grid);
    return true;
  };

  constexpr int kBlock = RasterGrid::kBlock;
  Moving row[kBlock];  // a linear sweep's micropolygons of one row of a block (made once: they are large)
  // In the order of the loop below, made when the grid was projected (RasterGrid::blocks).
  assert(grid.blocks.size() == grid.blockCount());
  const RasterGrid::BlockBound* bound = grid.blocks.data();
  for (int bj = 0; bj + 1 < nv; bj += kBlock)
    for (int bi = 0; bi + 1 < nu; bi += kBlock, ++bound) {
      const int iEnd = std::min(bi + kBlock, nu - 1), jEnd = std::min(bj + kBlock, nv - 1);
      // The block over the whole shutter and lens, as in the still path.
      Box block;
      block.add(bound->sweptLo, bound->sweptHi);
      block.defocus(lens, kPad);
      if (block.maxX < bx0 || block.minX >= bx1 || block.maxY < by0 || block.minY >= by1) continue;
      // A linear sweep's occlusion in time: then each of the block's
      // micropolygons would fail every sample's depth test. A moving
      // occluder hides the same samples at the same times, where the bound
      // over the whole shutter would also see the pixels it uncovers.
      if (occluded(block.minX, block.minY, block.maxX, block.maxY, block.minZ) ||
          (linearSweep && opaque &&
           occludedThroughShutter(glm::vec4(bound->firstLo, bound->firstHi), glm::vec4(bound->lastLo, bound->lastHi),
                                  block.minZ))) {
        stats.occludedBlocks++;
        continue;
      }
      stats.testedBlocks++;
      for (int j = bj; j < jEnd; ++j) {
        int members = 0;  // of `row`
        for (int i = bi; i < iEnd; ++i) {
          Box whole;
          if (linearSweep) {  // swept with its row of the block (sweepRow())
            // Made in its place in the row (every field it reads is set for
            // it before it is read).
            Moving& m = row[members];
            if (!begin(m.mp, i, j, whole)) continue;
            ++members;
            const Micropolygon& mp = m.mp;
            MovingQuadLanes& quad = m.quad;
            // MicropolygonSweep::set() for one span, written out.
            glm::vec3 lo = grid.keyRaster[0][size_t(mp.k[0])], hi = lo, dlo(INFINITY), dhi(-INFINITY);
            for (int c = 0; c < 4; ++c) {
              m.opened[c] = grid.keyRaster[0][size_t(mp.k[c])];
              m.travel[c] = grid.keyRaster[1][size_t(mp.k[c])] - m.opened[c];
              lo = glm::min(lo, m.opened[c]), hi = glm::max(hi, m.opened[c]);
              dlo = glm::min(dlo, m.travel[c]), dhi = glm::max(dhi, m.travel[c]);
              quad.openX[c] = m.opened[c].x, quad.openY[c] = m.opened[c].y;
              quad.travelX[c] = m.travel[c].x, quad.travelY[c] = m.travel[c].y;
            }
            m.loX = lo.x, m.loY = lo.y, m.hiX = hi.x, m.hiY = hi.y;
            m.dloX = dlo.x, m.dloY = dlo.y, m.dhiX = dhi.x, m.dhiY = dhi.y;
            m.minZ = whole.minZ;
            // Edges on the grid's boundary lie on seams shared with other grids (as setUpForPoint()).
            const bool seam[4] = {j == 0, i + 2 == nu, j + 2 == nv, i == 0};
            for (int e = 0; e < 4; ++e) quad.widen[e] = seam[e] ? kSeamSlack : 0.0f;
            quad.cullFront = grid.cullBackFaces ? grid.frontSign : 0.0f;
            quad.cullOutside = grid.opaque && grid.cullHiddenBackFaces ? grid.outsideSign : 0.0f;
            continue;
          }
          Micropolygon mp;
          if (!begin(mp, i, j, whole)) continue;
          if (moves) sweep.set(grid, mp.k);
          // Sample s, inside a bound of the micropolygon and not hidden:
          // where its own time and lens put the micropolygon. Out of line
          // (few candidates get this far), so the loops keep their registers.
          // `span`: the sample's time (already checked against the sweep's bound there).
          auto test = [&](size_t s, const glm::vec2 p, KeySpan span) __attribute__((noinline)) {
            // The corners at this sample's time and lens position.
            const PixelSample& ps = table[cellSample[s]];
            for (int c = 0; c < 4; ++c) {
              glm::vec3 r = moves ? vertexAt(grid, mp.k[c], span) : grid.raster[size_t(mp.k[c])];
              if (lens.active) {
                const glm::vec2 shift = ps.lens * lens.shift(r.z);
                r.x += shift.x, r.y += shift.y;
              }
              mp.r[c] = r;
            }
            sampleAtItsTime(s, p, mp, grid);
          };
          // Still but defocused: at lens position l each corner c moves by
          // l * shift(z_c), so the micropolygon lies within its corners' box
          // moved by l times the least and most shift, per axis.
          glm::vec2 cornerLo(INFINITY), cornerHi(-INFINITY), shiftLo(INFINITY), shiftHi(-INFINITY);
          if (!moves && lens.active)
            for (int c = 0; c < 4; ++c) {
              const glm::vec3& r = grid.raster[size_t(mp.k[c])];
              const glm::vec2 shift = lens.shift(r.z);
              cornerLo = glm::min(cornerLo, glm::vec2(r)), cornerHi = glm::max(cornerHi, glm::vec2(r));
              shiftLo = glm::min(shiftLo, shift), shiftHi = glm::max(shiftHi, shift);
            }
          auto mayHoldThroughLens = [&](const glm::vec2& p, const glm::vec2& l) {
            const glm::vec2 a = l * shiftLo, b = l * shiftHi;
            const glm::vec2 lo = cornerLo + glm::min(a, b) - kPad, hi = cornerHi + glm::max(a, b) + kPad;
            return p.x >= lo.x && p.x <= hi.x && p.y >= lo.y && p.y <= hi.y;
          };
          for (int interval = 0; interval < intervals; ++interval) {
            // The micropolygon's bound over the interval.
            Box box;
            if (moves) {
              sweep.bound(grid.keyTimes, float(interval) / float(intervals), float(interval + 1) / float(intervals),
                          box.minX, box.minY, box.minZ, box.maxX, box.maxY, box.maxZ);
              box.defocus(lens, kPad);
            } else {
              box = whole;
            }
            if (box.maxX < bx0 || box.minX >= bx1 || box.maxY < by0 || box.minY >= by1) continue;
            // The box overlaps the bucket, so its clamped corners are not
            // negative and truncation is floor.
            const int px0 = int(std::max(box.minX, bx0)), px1 = std::min(rect_.x1 - 1, int(box.maxX));
            const int py0 = int(std::max(box.minY, by0)), py1 = std::min(rect_.y1 - 1, int(box.maxY));
            auto candidate = [&](size_t s) {
              if (opaque && box.minZ >= nearestZ[s]) return;
              const glm::vec2 p = position[s];
              if (p.x < box.minX || p.x > box.maxX || p.y < box.minY || p.y > box.maxY) return;
              const PixelSample& ps = table[cellSample[s]];
              const KeySpan span = moves ? spanAt(grid.keyTimes, ps.time) : KeySpan{0, 0};
              if (moves && !lens.active && !sweep.mayHold(span, p, kPad)) return;
              if (!moves && !mayHoldThroughLens(p, ps.lens)) return;
              test(s, p, span);
            };
            for (int py = py0; py <= py1; ++py) {
              // The pixel's samples in this interval: exactly one when the
              // grid moves, all of them when it does not.
              const size_t first = (size_t(py - rect_.y0) * size_t(width) + size_t(px0 - rect_.x0)) * slots;
              if (moves) {
                const uint32_t* order = timeOrder + first + size_t(interval);
                for (int px = px0; px <= px1; ++px, order += slots) candidate(*order);
              } else {
                for (size_t slot = first, end = first + size_t(px1 - px0 + 1) * slots; slot < end; slot += slots)
                  for (uint32_t o = timeStart[slot]; o < timeStart[slot + slots]; ++o) candidate(timeOrder[o]);
              }
            }
          }
        }
        if (members > 0) sweepRow(row, members);
      }
    }
}

// Points: each vertex a disc at its centre's depth, tested exactly (the
// ellipse of its raster radii) at every sample its bound covers, moved to
// the sample's time and lens position when the grid moves or the lens is
// defocused; a moving disc's radii are its keys' radii, linear between them.
void BucketHider::rasterizeDiscs(const RasterGrid& grid, RenderStats& stats) {
  const bool moves = grid.moving();
  const ThinLens& lens = frame_.lens;
  const bool blurred = moves || lens.active;
  const bool opaque = grid.opaque;
  const float bx0 = float(rect_.x0), bx1 = float(rect_.x1), by0 = float(rect_.y0), by1 = float(rect_.y1);
  const PixelSample* table = frame_.pattern.all().data();
  constexpr float kPad = 1e-3f;  // rounding of a centre at a sample's time
  for (size_t k = 0; k < grid.discRadii.size(); ++k) {
    const glm::vec3& c0 = grid.raster[k];
    const glm::vec2 radii = grid.discRadii[k];
    if (std::isnan(c0.x)) continue;
    // The disc's bound over the shutter and the lens.
    float minX = c0.x, maxX = c0.x, minY = c0.y, maxY = c0.y, minZ = c0.z, maxZ = c0.z;
    glm::vec2 largest = radii;
    const bool growing = moves && !grid.keyDiscRadii.empty();
    for (size_t key = 1; moves && key < grid.keyRaster.size(); ++key) {
      const glm::vec3& c = grid.keyRaster[key][k];
      minX = std::min(minX, c.x), maxX = std::max(maxX, c.x);
      minY = std::min(minY, c.y), maxY = std::max(maxY, c.y);
      minZ = std::min(minZ, c.z), maxZ = std::max(maxZ, c.z);
      if (growing) largest = glm::max(largest, grid.keyDiscRadii[key][k]);
    }
    if (!(largest.x > 0) || !(largest.y > 0)) continue;
    glm::vec2 grow = largest + (blurred ? kPad : 0.0f);
    if (lens.active) grow += lens.confusion(minZ, maxZ);
    minX -= grow.x, maxX += grow.x, minY -= grow.y, maxY += grow.y;
    if (maxX < bx0 || minX >= bx1 || maxY < by0 || minY >= by1) continue;
    if (occluded(minX, minY, maxX, maxY, minZ)) {
      stats.occludedBlocks++;
      continue;
    }
    int cx0, cy0, cx1, cy1;
    cellsTouched(minX, minY, maxX, maxY, cx0, cy0, cx1, cy1);
    const glm::vec2 inverse(1.0f / radii.x, 1.0f / radii.y);
    for (int cy = cy0; cy <= cy1; ++cy)
      for (int cx = cx0; cx <= cx1; ++cx) {
        const size_t s = size_t(cy) * size_t(cellColumns_) + size_t(cx);
        if (opaque && minZ >= nearestZ_[s]) continue;
        glm::vec3 c = c0;
        glm::vec2 scale = inverse;
        if (blurred) {
          const PixelSample& ps = table[cellSample_[s]];
          if (moves) {
            const KeySpan span = spanAt(grid.keyTimes, ps.time);
            c = vertexAt(grid, int(k), span);
            if (growing) {
              const glm::vec2 a = grid.keyDiscRadii[size_t(span.key)][k], b = grid.keyDiscRadii[size_t(span.key) + 1][k];
              const glm::vec2 r = a + span.f * (b - a);
              if (!(r.x > 0) || !(r.y > 0)) continue;
              scale = glm::vec2(1.0f / r.x, 1.0f / r.y);
            }
          }
          if (lens.active) {
            const glm::vec2 shift = ps.lens * lens.shift(c.z);
            c.x += shift.x, c.y += shift.y;
          }
        }
        const glm::vec2 d = (position_[s] - glm::vec2(c)) * scale;
        if (d.x * d.x + d.y * d.y >= 1.0f || (opaque && c.z >= nearestZ_[s])) continue;
        if (grid.dissolved() && !grid.keeps(dissolveNumber(s))) continue;
        hit(s, c.z, grid.Ci[k], grid.Oi[k], grid, grid.frontSign);
      }
  }
}

bool BucketHider::occludedThroughShutter(const glm::vec4& open, const glm::vec4& close, float z) const {
  if (!frame_.motionBlur || frame_.lens.active) return false;
  // Each point moves linearly from its place in `open` to its place in
  // `close`, so at a fraction t of the shutter it lies in the box between.
  // A micropolygon's sample passes its bound check only inside its bound at
  // the sample's time, within kPad (rasterizeBlurred()), and a sample's time
  // lies in its interval up to rounding: the box is padded by more.
  constexpr float kBoxPad = 1e-3f + 1e-2f;
  const glm::vec2 lo(open.x, open.y), hi(open.z, open.w);
  const glm::vec2 dlo = glm::vec2(close.x, close.y) - lo, dhi = glm::vec2(close.z, close.w) - hi;
  const float bx0 = float(rect_.x0), bx1 = float(rect_.x1), by0 = float(rect_.y0), by1 = float(rect_.y1);
  const int intervals = timeIntervals_, width = rect_.width();
  const float n = float(intervals);
  const size_t slots = size_t(intervals);
  for (int interval = 0; interval < intervals; ++interval) {
    const float t0 = float(interval) / n, t1 = float(interval + 1) / n;
    const float minX = lo.x + std::min(t0 * dlo.x, t1 * dlo.x) - kBoxPad;
    const float maxX = hi.x + std::max(t0 * dhi.x, t1 * dhi.x) + kBoxPad;
    const float minY = lo.y + std::min(t0 * dlo.y, t1 * dlo.y) - kBoxPad;
    const float maxY = hi.y + std::max(t0 * dhi.y, t1 * dhi.y) + kBoxPad;
    if (!(maxX >= bx0 && minX < bx1 && maxY >= by0 && minY < by1)) continue;
    const int px0 = int(std::max(minX, bx0)), px1 = std::min(rect_.x1 - 1, int(maxX));
    const int py0 = int(std::max(minY, by0)), py1 = std::min(rect_.y1 - 1, int(maxY));
    for (int py = py0; py <= py1; ++py) {
      const uint32_t* order =
          timeOrder_.data() + (size_t(py - rect_.y0) * size_t(width) + size_t(px0 - rect_.x0)) * slots;
      for (int px = px0; px <= px1; ++px, order += slots)
        if (!(nearestZ_[order[interval]] < z)) return false;
    }
  }
  return true;
}

float BucketHider::recomputePixelMaxZ(size_t pixel) {
  const int width = rect_.width();
  const size_t px = pixel % size_t(width), py = pixel / size_t(width);
  const size_t first = py * size_t(ny_) * size_t(cellColumns_) + px * size_t(nx_);
  float farthest = 0;
  for (int row = 0; row < ny_; ++row)
    for (int col = 0; col < nx_; ++col)
      farthest = std::max(farthest, nearestZ_[first + size_t(row) * size_t(cellColumns_) + size_t(col)]);
  pixelMaxZ_[pixel] = farthest;
  pixelDirty_[pixel] = 0;
  return farthest;
}

bool BucketHider::occluded(float minX, float minY, float maxX, float maxY, float z) {
  // Truncation instead of floor: it differs only below zero, where it can
  // only add a pixel, which keeps the test conservative.
  if (!(maxX >= float(rect_.x0)) || !(maxY >= float(rect_.y0))) return false;
  const int px0 = std::max(rect_.x0, int(std::max(minX, -1.0f))), px1 = std::min(rect_.x1 - 1, int(maxX));
  const int py0 = std::max(rect_.y0, int(std::max(minY, -1.0f))), py1 = std::min(rect_.y1 - 1, int(maxY));
  if (px0 > px1 || py0 > py1) return false;
  const int width = rect_.width();
  // Two levels of the depth hierarchy: the whole bucket, then its pixels.
  if (px0 == rect_.x0 && py0 == rect_.y0 && px1 == rect_.x1 - 1 && py1 == rect_.y1 - 1) {
    if (bucketDirty_) {
      // Positive depths (and +inf) order as their bit patterns do: an
      // integer maximum, which the compiler vectorises.
      uint32_t farthest = 0;
      for (float z : nearestZ_) {
        uint32_t bits;
        std::memcpy(&bits, &z, sizeof bits);
        farthest = std::max(farthest, bits);
      }
      std::memcpy(&bucketMaxZ_, &farthest, sizeof farthest);
      if (farthest >> 31) {  // a negative depth (orthographic, near plane at or behind the eye)
        bucketMaxZ_ = -kInfinity;
        for (float z : nearestZ_) bucketMaxZ_ = std::max(bucketMaxZ_, z);
      }
      bucketDirty_ = false;
    }
    return bucketMaxZ_ < z;
  }
  for (int py = py0; py <= py1; ++py)
    for (int px = px0; px <= px1; ++px)
      if (!(pixelMaxZ(size_t(py - rect_.y0) * size_t(width) + size_t(px - rect_.x0)) < z)) return false;
  return true;
}

void BucketHider::composite() {
  std::vector<std::pair<float, int>> order;  // (z, fragment) of one sample
  const size_t samples = samples_;
  for (size_t s = 0; s < samples; ++s) {
    if (firstFragment_[s] < 0) continue;  // the nearest opaque point (or nothing) is the value
    order.clear();
    for (int f = firstFragment_[s]; f >= 0; f = fragments_[size_t(f)].next)
      if (fragments_[size_t(f)].z < nearestZ_[s]) order.emplace_back(fragments_[size_t(f)].z, f);
    // Equal depths keep the order in which the points arrived (deterministic).
    std::sort(order.begin(), order.end(),
              [](auto& x, auto& y) { return x.first < y.first || (x.first == y.first && x.second < y.second); });
    glm::vec3 color(0), transmit(1);
    float alpha = 0, alphaTransmit = 1, depth = nearestZ_[s];
    float secondDepth = kInfinity;  // of the next surface behind the nearest
    const Fragment* previous = nullptr;
    for (auto& [z, f] : order) {
      const Fragment& frag = fragments_[size_t(f)];
      // A surface covers a point once: the same surface at the same depth
      // is one point seen from both grids along a seam.
      if (previous && previous->surface == frag.surface &&
          std::abs(frag.z - previous->z) <= 1e-5f * std::max(1.0f, std::abs(frag.z)))
        continue;
      if (previous && secondDepth == kInfinity) secondDepth = z;
      previous = &frag;
      const float opacity = (frag.opacity.x + frag.opacity.y + frag.opacity.z) * (1.0f / 3.0f);
      if (!frag.matte) {
        color += transmit * frag.color;
        alpha += alphaTransmit * opacity;
      }
      transmit *= glm::vec3(1) - frag.opacity;
      alphaTransmit *= 1 - opacity;
      depth = std::min(depth, z);
    }
    nearest_[s] = glm::vec4(color + transmit * glm::vec3(nearest_[s]), alpha + alphaTransmit * nearest_[s].w);
    // Midpoint: no surface is opaque to the hider (raster_grid.cpp), so every
    // surface the sample sees is a fragment here.
    nearestZ_[s] = frame_.depthFilter == DepthFilter::Midpoint ? 0.5f * depth + 0.5f * secondDepth : depth;
  }
}

Tile BucketHider::blankTile(const FrameContext& frame, int bucket, RenderStats& stats) {
  Tile tile = zeroTile(frame, bucket);
  if (frame.wantDepth)
    tile.depth.assign(size_t(tile.bucketRect.width()) * size_t(tile.bucketRect.height()), kInfinity);
  stats.samples += size_t(tile.bucketRect.width()) * size_t(tile.bucketRect.height()) *
                   size_t(std::max(1, frame.options.xSamples) * std::max(1, frame.options.ySamples));
  return tile;
}

Tile BucketHider::finish(RenderStats& stats) {
  const auto start = Clock::now();
  Tile tile = zeroTile(frame_, bucket_);
  // Each sample's value (nearest_) and depth (nearestZ_) after compositing.
  if (!solidHits_.empty()) resolveSolids();
  if (!fragments_.empty()) composite();
  if (frame_.taps.available())
    filterWithTaps(tile);
  else
    filterDirect(tile);
  if (frame_.wantDepth) {
    depthOfPixels(tile);
  }
  stats.samples += samples_;
  stats.filterSeconds += std::chrono::duration<double>(Clock::now() - start).count();
  return tile;
}

void BucketHider::depthOfPixels(Tile& tile) const {
  const size_t pixels = size_t(rect_.width()) * size_t(rect_.height());
  switch (frame_.depthFilter) {
    case DepthFilter::Min:
    case DepthFilter::Midpoint:  // composite() left each sample's midpoint
      tile.depth.assign(pixels, kInfinity);
      for (size_t s = 0; s < samples_; ++s) tile.depth[pixelOf(s)] = std::min(tile.depth[pixelOf(s)], nearestZ_[s]);
      break;
    case DepthFilter::Max:
      // A sample that sees nothing is infinitely far.
      tile.depth.assign(pixels, -kInfinity);
      for (size_t s = 0; s < samples_; ++s) tile.depth[pixelOf(s)] = std::max(tile.depth[pixelOf(s)], nearestZ_[s]);
      break;
    case DepthFilter::Average: {
      // Of the samples that see something; infinity where none does.
      std::vector<float> count(pixels, 0.0f);
      tile.depth.assign(pixels, 0.0f);
      for (size_t s = 0; s < samples_; ++s)
        if (nearestZ_[s] < kInfinity) {
          tile.depth[pixelOf(s)] += nearestZ_[s];
          count[pixelOf(s)] += 1.0f;
        }
      for (size_t p = 0; p < pixels; ++p) tile.depth[p] = count[p] > 0 ? tile.depth[p] / count[p] : kInfinity;
      break;
    }
  }
}

// Four lanes of (r, g, b, a) in one SIMD register (GCC and Clang vector
// extensions, so no instruction set is named).
typedef float Float4 __attribute__((vector_size(16)));

// Loops not vectorised by the compiler: a sample reaches two or three pixels
// per row, too few for vector loops to pay for their alias checks (measured:
// 1.5x the instructions). Each tap is one SIMD multiply-add instead.
__attribute__((optimize("no-tree-vectorize"))) void BucketHider::filterWithTaps(Tile& tile) const {
  // Spread each sample over the pixels its filter reaches, with the weights
  // precomputed for its place in the pattern. Samples are visited in cell
  // order, so every pixel sums its contributions in one fixed order.
  const FilterTaps& taps = frame_.taps;
  const PixelRect& out = tile.rect;
  const size_t width = size_t(out.width());
  float* __restrict const sums = tile.weightedColor.data();  // 4 per pixel
  float* __restrict const weights = tile.weight.data();
  const glm::vec4* const values = nearest_.data();
  const uint32_t* const tableSample = cellSample_.get();
  // Only the crop clips a tile: a bucket away from its edge keeps every tap
  // of its samples and skips the clipping.
  const FilterTaps::Reach& reach = taps.reach();
  const bool clip = rect_.x0 + reach.x0 < out.x0 || rect_.x1 - 1 + reach.x1 >= out.x1 ||
                    rect_.y0 + reach.y0 < out.y0 || rect_.y1 - 1 + reach.y1 >= out.y1;
  const int bx0 = rect_.x0, bx1 = rect_.x1, by0 = rect_.y0, nx = nx_, ny = ny_, rows = cellRows_;
  size_t s = 0;
  for (int cy = 0; cy < rows; ++cy) {
    const int py = by0 + cy / ny;
    for (int px = bx0; px < bx1; ++px)
      for (int k = 0; k < nx; ++k, ++s) {
        Float4 value;
        std::memcpy(&value, &values[s], sizeof value);
        auto add = [&](size_t pixel, float w) {
          Float4 sum;
          std::memcpy(&sum, sums + 4 * pixel, sizeof sum);
          sum += w * value;
          std::memcpy(sums + 4 * pixel, &sum, sizeof sum);
          weights[pixel] += w;
        };
        const FilterTaps::Taps t = taps.of(tableSample[s]);
        const int x0 = px + t.x0, y0 = py + t.y0;
        // Near the crop's edge only the samples whose taps leave the tile clip.
        const bool clipped =
            clip && (x0 < out.x0 || y0 < out.y0 || x0 + t.columns > out.x1 || y0 + t.rows > out.y1);
        if (!clipped && t.columns == 2 && t.rows == 2) {  // the common case, written out
          const size_t pixel = size_t(y0 - out.y0) * width + size_t(x0 - out.x0);
          add(pixel, t.wx[0] * t.wy[0]);
          add(pixel + 1, t.wx[1] * t.wy[0]);
          add(pixel + width, t.wx[0] * t.wy[1]);
          add(pixel + width + 1, t.wx[1] * t.wy[1]);
          continue;
        }
        int c0 = 0, c1 = t.columns, r0 = 0, r1 = t.rows;
        if (clipped) {
          c0 = std::max(0, out.x0 - x0), c1 = std::min(t.columns, out.x1 - x0);
          r0 = std::max(0, out.y0 - y0), r1 = std::min(t.rows, out.y1 - y0);
        }
        for (int r = r0; r < r1; ++r) {
          const size_t pixel = size_t(y0 + r - out.y0) * width + size_t(x0 - out.x0);
          for (int c = c0; c < c1; ++c) add(pixel + size_t(c), t.wx[c] * t.wy[r]);
        }
      }
  }
}

__attribute__((optimize("no-tree-vectorize"))) void BucketHider::filterWeightsOnly(Tile& tile) const {
  // filterWithTaps() with every value zero: its sums stay +0 (w * 0 is -0 for
  // a negative lobe, and +0 + -0 is +0), and each pixel adds the same weights
  // in the same order, so the weights are the same bits.
  const FilterTaps& taps = frame_.taps;
  const PixelRect& out = tile.rect;
  const size_t width = size_t(out.width());
  float* const weights = tile.weight.data();
  const uint32_t* const tableSample = cellSample_.get();
  size_t s = 0;
  for (int cy = 0; cy < cellRows_; ++cy) {
    const int py = rect_.y0 + cy / ny_;
    for (int px = rect_.x0; px < rect_.x1; ++px)
      for (int k = 0; k < nx_; ++k, ++s) {
        const FilterTaps::Taps t = taps.of(tableSample[s]);
        const int x0 = px + t.x0, y0 = py + t.y0;
        const int c0 = std::max(0, out.x0 - x0), c1 = std::min(t.columns, out.x1 - x0);
        const int r0 = std::max(0, out.y0 - y0), r1 = std::min(t.rows, out.y1 - y0);
        for (int r = r0; r < r1; ++r) {
          float* const row = weights + size_t(y0 + r - out.y0) * width + size_t(x0 - out.x0);
          for (int c = c0; c < c1; ++c) row[c] += t.wx[c] * t.wy[r];
        }
      }
  }
}

void BucketHider::filterDirect(Tile& tile) const {
  // Non-separable or very wide filters: evaluate the filter per tap.
  const PixelFilter& filter = frame_.filter;
  const float rx = filter.xRadius(), ry = filter.yRadius();
  const PixelRect& out = tile.rect;
  for (size_t s = 0; s < samples_; ++s) {
    const glm::vec4 value = nearest_[s];
    const glm::vec2 p = position_[s];
    const int x0 = std::max(out.x0, int(std::ceil(p.x - rx - 0.5f)));
    const int x1 = std::min(out.x1 - 1, int(std::floor(p.x + rx - 0.5f)));
    const int y0 = std::max(out.y0, int(std::ceil(p.y - ry - 0.5f)));
    const int y1 = std::min(out.y1 - 1, int(std::floor(p.y + ry - 0.5f)));
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) {
        const float w = filter.weight(float(x) + 0.5f - p.x, float(y) + 0.5f - p.y);
        if (w == 0) continue;
        const size_t pixel = size_t(y - out.y0) * size_t(out.width()) + size_t(x - out.x0);
        float* sum = &tile.weightedColor[pixel * 4];
        sum[0] += w * value.x;
        sum[1] += w * value.y;
        sum[2] += w * value.z;
        sum[3] += w * value.w;
        tile.weight[pixel] += w;
      }
  }
}

}  // namespace reyes
