#include "core/render/hider.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <limits>

#include "core/render/micropolygon.h"

namespace reyes {

namespace {

using Clock = std::chrono::steady_clock;
constexpr float kInfinity = std::numeric_limits<float>::infinity();

float cross(const glm::vec2& u, const glm::vec2& v) { return u.x * v.y - u.y * v.x; }

// A convex polygon of up to four edges and the triangle(s) used to interpolate.
struct Triangle {
  int k0, k1, k2;  // vertex indices into the grid
  glm::vec2 p0, e1, e2;
  float invArea = 0;  // 0: degenerate
  void set(int a, int b, int c, const glm::vec2& pa, const glm::vec2& pb, const glm::vec2& pc) {
    k0 = a, k1 = b, k2 = c;
    p0 = pa, e1 = pb - pa, e2 = pc - pa;
    const float area = cross(e1, e2);
    invArea = area != 0 ? 1.0f / area : 0.0f;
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

// Lane k of a mask as bit k.
int laneBits(EdgeQuad::Mask m) {
#if defined(__SSE2__)
  return __builtin_ia32_movmskps(reinterpret_cast<EdgeQuad::Lanes>(m));  // one instruction, not twelve
#else
  const EdgeQuad::Mask bits = m & EdgeQuad::Mask{1, 2, 4, 8};
  return bits[0] | bits[1] | bits[2] | bits[3];
#endif
}

}  // namespace

BucketHider::BucketHider(const FrameContext& frame, int bucket)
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
  position_ = std::make_unique_for_overwrite<glm::vec2[]>(samples);
  cellPixel_ = std::make_unique_for_overwrite<uint32_t[]>(samples);
  cellSample_ = std::make_unique_for_overwrite<uint32_t[]>(samples);
  nearestZ_.assign(samples, kInfinity);
  nearest_.assign(samples, glm::vec4(0));
  firstFragment_.assign(samples, -1);
  pixelMaxZ_.assign(pixels, kInfinity);
  pixelDirty_.assign(pixels, 0);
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
          position[cell] = glm::vec2(placeInCell(float(x), pixel[k].offset.x, ox, nx, floatNx, cellX + st.x),
                                     placeInCell(float(y), pixel[k].offset.y, oy, ny, floatNy, cellY + st.y));
        } else {
          // Sample k takes the pixel's cell k; bounds visit the whole pixel.
          cell = pixelCells + size_t(k / nx) * columns + size_t(k % nx);
          position[cell] = glm::vec2(float(x) + pixel[k].offset.x, float(y) + pixel[k].offset.y);
        }
        cellPixel[cell] = pixelIndex;
        cellSample[cell] = first + uint32_t(k);
      }
    }
  }
}

void BucketHider::hit(size_t s, float z, const glm::vec3& color, const glm::vec3& opacity, const RasterGrid& grid) {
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

void BucketHider::rasterize(const RasterGrid& grid, RenderStats& stats) {
  const auto start = Clock::now();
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

          const glm::vec2 a(ra), b(rb), c(rc), d(rd);
          // Edge functions and interpolation triangles are set up only once a
          // sample passes the cheap depth and bound tests: most micropolygons of
          // a deep scene are hidden and never need them.
          bool prepared = false;
          bool convex = false;
          float sign = 1;
          ConvexPart parts[2];  // set by prepare()
          Triangle tris[2];
          int partCount = 0;
          glm::vec3 flatC(0), flatO(0);
          glm::vec4 flatOpaque(0);  // flatC with alpha 1, or 0 for matte
          auto prepare = [&]() -> bool {
            prepared = true;
            // Twice the signed area, from differences: raster coordinates are
            // large and a micropolygon small, so the shoelace sum of absolute
            // coordinates would lose the sign to cancellation.
            const float winding = cross(b - a, c - a) + cross(c - a, d - a);
            if (winding == 0) return false;  // no area
            if (grid.cullBackFaces && winding * grid.frontSign < 0) return false;
            // The far side of an opaque closed convex surface is behind its near side.
            if (opaque && grid.cullHiddenBackFaces && winding * grid.outsideSign < 0) return false;
            // Convex: one part with four edges. Otherwise two triangles split at
            // the diagonal through the reflex vertex.
            sign = winding > 0 ? 1.0f : -1.0f;
            const float turnA = cross(a - d, b - a) * sign, turnB = cross(b - a, c - b) * sign;
            const float turnC = cross(c - b, d - c) * sign, turnD = cross(d - c, a - d) * sign;
            convex = turnA >= 0 && turnB >= 0 && turnC >= 0 && turnD >= 0;
            if (convex) {
              partCount = 1;
              parts[0].edges[0] = EdgeFunction::make(a, b, winding);
              parts[0].edges[1] = EdgeFunction::make(b, c, winding);
              parts[0].edges[2] = EdgeFunction::make(c, d, winding);
              parts[0].edges[3] = EdgeFunction::make(d, a, winding);
              parts[0].empty = false;
              // Edges on the grid's boundary lie on seams shared with other grids.
              constexpr float kSeamSlack = 2e-4f;  // pixels: a few float ulps at raster scale
              if (j == 0) parts[0].edges[0].widen(kSeamSlack);
              if (i + 2 == nu) parts[0].edges[1].widen(kSeamSlack);
              if (j + 2 == grid.nv) parts[0].edges[2].widen(kSeamSlack);
              if (i == 0) parts[0].edges[3].widen(kSeamSlack);
              parts[0].pack();
              tris[0].set(ka, kb, kc, a, b, c);
              tris[1].set(ka, kc, kd, a, c, d);
            } else {
              partCount = 2;
              if (turnB < 0 || turnD < 0) {
                tris[0].set(ka, kb, kd, a, b, d);
                tris[1].set(kb, kc, kd, b, c, d);
              } else {
                tris[0].set(ka, kb, kc, a, b, c);
                tris[1].set(ka, kc, kd, a, c, d);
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
            }
            // Flat shading uses the micropolygon's mean colour.
            if (!grid.smooth) {
              flatC = 0.25f * (grid.Ci[ka] + grid.Ci[kb] + grid.Ci[kc] + grid.Ci[kd]);
              flatO = 0.25f * (grid.Oi[ka] + grid.Oi[kb] + grid.Oi[kc] + grid.Oi[kd]);
              flatOpaque = grid.matte ? glm::vec4(0) : glm::vec4(flatC, 1.0f);
            }
            return true;
          };

          // The cells (strata) the bound touches.
          int cx0 = cellOf(std::max(minX, bx0), bx0, nx_);
          int cx1 = std::min(cellColumns_ - 1, cellOf(std::min(maxX, bx1), bx0, nx_));
          int cy0 = cellOf(std::max(minY, by0), by0, ny_);
          int cy1 = std::min(cellRows_ - 1, cellOf(std::min(maxY, by1), by0, ny_));
          if (!stratified_) {  // whole pixels: a sample may lie anywhere in its pixel
            cx0 -= cx0 % nx_, cy0 -= cy0 % ny_;
            cx1 = std::min(cellColumns_ - 1, cx1 - cx1 % nx_ + nx_ - 1);
            cy1 = std::min(cellRows_ - 1, cy1 - cy1 % ny_ + ny_ - 1);
          }
          // A sample that passed the depth, bound and inside tests: interpolate
          // in the triangle that holds it and keep it if it is nearer.
          auto sample = [&](size_t s, int part) {
            const glm::vec2 p = position_[s];
            const Triangle* tri = &tris[part];
            if (convex) {
              const float side = cross(c - a, p - a) * sign;  // > 0: the (a, c, d) half
              tri = (side > 0 && tris[1].invArea != 0) || tris[0].invArea == 0 ? &tris[1] : &tris[0];
            }
            if (tri->invArea == 0) return;
            float beta, gamma;
            tri->weights(p, &beta, &gamma);
            const float alpha = 1.0f - beta - gamma;
            const float z =
                alpha * grid.raster[tri->k0].z + beta * grid.raster[tri->k1].z + gamma * grid.raster[tri->k2].z;
            if (z >= nearestZ_[s]) return;
            if (opaque && !grid.smooth) {
              // The common case, written out: the nearest opaque point so far.
              nearestZ_[s] = z;
              nearest_[s] = flatOpaque;
              pixelDirty_[cellPixel_[s]] = 1;
              bucketDirty_ = true;
              return;
            }
            if (grid.smooth) {
              const glm::vec3 C = alpha * grid.Ci[tri->k0] + beta * grid.Ci[tri->k1] + gamma * grid.Ci[tri->k2];
              const glm::vec3 O = alpha * grid.Oi[tri->k0] + beta * grid.Oi[tri->k1] + gamma * grid.Oi[tri->k2];
              hit(s, z, C, O, grid);
            } else {
              hit(s, z, flatC, flatO, grid);
            }
          };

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
                for (int t = 0; t < partCount; ++t)
                  if (parts[t].inside(p.x, p.y)) {
                    sample(s, t);
                    break;
                  }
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
              int bits = laneBits(candidates);
              if (!bits) continue;
              if (!prepared && !prepare()) goto nextMicropolygon;
              const Mask in0 = parts[0].insideLanes(x, y);
              const Mask in1 = partCount > 1 ? parts[1].insideLanes(x, y) : Mask{};
              const int bits0 = laneBits(in0);
              bits &= bits0 | laneBits(in1);
              for (; bits; bits &= bits - 1) {  // in cell order
                const int k = __builtin_ctz(unsigned(bits));
                sample(s0 + size_t(k), (bits0 >> k) & 1 ? 0 : 1);
              }
            }
          }
        nextMicropolygon:;
        }
      }
    }
  stats.sampleSeconds += std::chrono::duration<double>(Clock::now() - start).count();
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
    const Fragment* previous = nullptr;
    for (auto& [z, f] : order) {
      const Fragment& frag = fragments_[size_t(f)];
      // A surface covers a point once: the same surface at the same depth
      // is one point seen from both grids along a seam.
      if (previous && previous->surface == frag.surface &&
          std::abs(frag.z - previous->z) <= 1e-5f * std::max(1.0f, std::abs(frag.z)))
        continue;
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
    nearestZ_[s] = depth;
  }
}

Tile BucketHider::finish(RenderStats& stats) {
  const auto start = Clock::now();
  Tile tile;
  tile.bucket = bucket_;
  tile.bucketRect = rect_;
  tile.rect = frame_.layout.tileRect(bucket_);
  const size_t tilePixels = size_t(tile.rect.width()) * size_t(tile.rect.height());
  tile.weightedColor.assign(tilePixels * 4, 0.0f);
  tile.weight.assign(tilePixels, 0.0f);

  // Each sample's value (nearest_) and depth (nearestZ_) after compositing.
  if (!fragments_.empty()) composite();
  if (frame_.taps.available())
    filterWithTaps(tile);
  else
    filterDirect(tile);
  if (frame_.wantDepth) {
    tile.depth.assign(size_t(rect_.width()) * size_t(rect_.height()), kInfinity);
    for (size_t s = 0; s < samples_; ++s) {
      float& d = tile.depth[pixelOf(s)];
      d = std::min(d, nearestZ_[s]);
    }
  }
  stats.samples += samples_;
  stats.filterSeconds += std::chrono::duration<double>(Clock::now() - start).count();
  return tile;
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
        if (!clip && t.columns == 2 && t.rows == 2) {  // the common case, written out
          const size_t pixel = size_t(y0 - out.y0) * width + size_t(x0 - out.x0);
          add(pixel, t.wx[0] * t.wy[0]);
          add(pixel + 1, t.wx[1] * t.wy[0]);
          add(pixel + width, t.wx[0] * t.wy[1]);
          add(pixel + width + 1, t.wx[1] * t.wy[1]);
          continue;
        }
        int c0 = 0, c1 = t.columns, r0 = 0, r1 = t.rows;
        if (clip) {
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
