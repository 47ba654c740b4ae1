#include "core/render/piece.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "core/geometry/surface_motion.h"
#include "core/render/area_loss.h"
#include "core/render/detail_level.h"
#include "core/render/displace.h"

namespace reyes {

namespace {

using Clock = std::chrono::steady_clock;

constexpr int kLattice = 5;         // points per side of the dicing-rate estimate
constexpr int kMaxSplitDepth = 48;  // beyond this a piece is diced as it is

int nextPowerOfTwo(double x) {
  if (!(x > 1)) return 1;
  if (x > 1 << 20) return 1 << 20;
  int n = 1;
  while (n < x) n <<= 1;
  return n;
}

// The power of two nearest to x on a log scale: micropolygon edges come out
// between 1/sqrt(2) and sqrt(2) times the shading rate's edge, about one
// shading-rate area on average (rounding up would give twice as many).
int nearestPowerOfTwo(double x) {
  const int up = nextPowerOfTwo(x);
  return up > 1 && x * x < 0.5 * double(up) * double(up) ? up / 2 : up;
}

// The parameter a fraction f of the way from a to b, and whether it lies
// strictly between them: once float resolution is used up, a split would make
// a child equal to its parent and the split tree would never end.
float splitValue(float a, float b, float f) { return a + f * (b - a); }
bool splittable(float a, float b, float f) {
  const float m = splitValue(a, b, f);
  return m > a && m < b;
}

// Where to eye-split along u (or v): where the lattice lines cross the near
// plane (their mean), kept 1/16 of the piece from its ends so every split
// makes progress; the midpoint when no lattice line crosses. Splitting at the
// crossing leaves one side (nearly) clear of the plane, where splitting at the
// midpoint may never separate the visible part from the part behind the eye.
float eyeSplitFraction(const glm::vec3* P, bool alongU, float nearClip) {
  double sum = 0;
  int crossings = 0;
  for (int line = 0; line < kLattice; ++line)
    for (int k = 0; k + 1 < kLattice; ++k) {
      const float za = alongU ? P[line * kLattice + k].z : P[k * kLattice + line].z;
      const float zb = alongU ? P[line * kLattice + k + 1].z : P[(k + 1) * kLattice + line].z;
      if ((za < nearClip) == (zb < nearClip)) continue;
      sum += (k + double(nearClip - za) / double(zb - za)) / (kLattice - 1);
      ++crossings;
      break;
    }
  if (crossings == 0) return 0.5f;
  return float(std::clamp(sum / crossings, 1.0 / 16, 15.0 / 16));
}

// The fewest segments (powers of two) along u and v that keep each
// segment's turning within kMaxTurn (core/render/area_loss.h), from the
// lattice P in camera space: the largest angle between the normals of
// neighbouring lattice cells (across their diagonals) is how far the
// surface turns over one lattice interval (exactly, on a sphere), and the
// piece is diced evenly. The surface's turning, not its parameter lines':
// a flat disk or a camera-facing ribbon loses no area inside, however its
// lines curve; a sphere seen from its side folds at a silhouette between
// lattice lines that look straight on screen. Cells of no area turn nowhere.
void turningSegments(const glm::vec3* P, int& nu, int& nv) {
  constexpr int kCells = kLattice - 1;
  glm::dvec3 normal[kCells * kCells];
  for (int j = 0; j < kCells; ++j)
    for (int i = 0; i < kCells; ++i) {
      auto at = [&](int di, int dj) { return glm::dvec3(P[(j + dj) * kLattice + i + di]); };
      const glm::dvec3 n = glm::cross(at(1, 1) - at(0, 0), at(0, 1) - at(1, 0));
      const double length = glm::length(n);
      normal[j * kCells + i] = length > 0 ? n / length : glm::dvec3(0);
    }
  // The smallest cosine between neighbours along u and along v (a cell of
  // no area gives 0 and is left out).
  double cosU = 1, cosV = 1;
  for (int j = 0; j < kCells; ++j)
    for (int i = 0; i < kCells; ++i) {
      const glm::dvec3& n = normal[j * kCells + i];
      if (n == glm::dvec3(0)) continue;
      if (i + 1 < kCells && normal[j * kCells + i + 1] != glm::dvec3(0))
        cosU = std::min(cosU, glm::dot(n, normal[j * kCells + i + 1]));
      if (j + 1 < kCells && normal[(j + 1) * kCells + i] != glm::dvec3(0))
        cosV = std::min(cosV, glm::dot(n, normal[(j + 1) * kCells + i]));
    }
  auto segments = [](double cosine) {
    return nextPowerOfTwo(kCells * std::acos(std::clamp(cosine, -1.0, 1.0)) / kMaxTurn);
  };
  nu = segments(cosU);
  nv = segments(cosV);
}

int splitDepth(const UvRect& uv) {
  // Each split halves one parametric direction; the depth follows from the sizes.
  const float du = uv.u1 - uv.u0, dv = uv.v1 - uv.v0;
  return int(std::lround(-std::log2(std::max(du, 1e-30f)) - std::log2(std::max(dv, 1e-30f))));
}

}  // namespace

namespace {

// The raster box (x0, y0, x1, y1) of the part of a camera-space bound in
// front of the near plane.
glm::vec4 rasterBox(const Bound3& bound, const Camera& camera) {
  Bound3 seen = bound;
  seen.min.z = std::max(seen.min.z, camera.nearClip());
  glm::vec4 box(INFINITY, INFINITY, -INFINITY, -INFINITY);
  for (int c = 0; c < 8; ++c) {
    const glm::vec3 p((c & 1) ? seen.max.x : seen.min.x, (c & 2) ? seen.max.y : seen.min.y,
                      (c & 4) ? seen.max.z : seen.min.z);
    const glm::vec3 r = camera.rasterFromCamera(p);
    box = glm::vec4(std::min(box.x, r.x), std::min(box.y, r.y), std::max(box.z, r.x), std::max(box.w, r.y));
  }
  return box;
}

}  // namespace

Piece::Bounds Piece::boundsOf(const Surface& surface, const UvRect& uv) {
  // Linear motion between keys stays inside the union of the keys' bounds.
  Bounds b;
  b.first = b.last = b.all = surface.bound(uv);
  if (const SurfaceMotion* m = surface.motion())
    for (const auto& key : m->later) {
      b.last = key->bound(uv);
      b.all.extend(b.last);
    }
  return b;
}

std::unique_ptr<Piece> Piece::make(const Surface& surface, const UvRect& uv, const Bounds& bounds, int eyeSplits,
                                   const FrameContext& frame) {
  const Bound3& bound = bounds.all;
  const Camera& camera = frame.camera;
  if (bound.empty() || !(bound.max.z >= camera.nearClip()) || !(bound.min.z <= camera.farClip())) return nullptr;
  // Trimmed away entirely: no sample of it would be kept.
  if (surface.trimCover(uv) == TrimCurves::Cover::None) return nullptr;
  // Only the part in front of the near plane can be seen: project that box.
  Bound3 seen = bound;
  seen.min.z = std::max(seen.min.z, camera.nearClip());
  float minX = INFINITY, minY = INFINITY, maxX = -INFINITY, maxY = -INFINITY;
  for (int c = 0; c < 8; ++c) {
    const glm::vec3 p((c & 1) ? seen.max.x : seen.min.x, (c & 2) ? seen.max.y : seen.min.y,
                      (c & 4) ? seen.max.z : seen.min.z);
    const glm::vec3 r = camera.rasterFromCamera(p);
    minX = std::min(minX, r.x), maxX = std::max(maxX, r.x);
    minY = std::min(minY, r.y), maxY = std::max(maxY, r.y);
  }
  float across = std::max(maxX - minX, maxY - minY);
  if (frame.lens.active) {  // out of focus, the piece spreads over its circle of confusion
    const glm::vec2 c = frame.lens.confusion(std::max(seen.min.z, camera.nearClip()), seen.max.z);
    minX -= c.x, maxX += c.x, minY -= c.y, maxY += c.y;
  }
  if (!std::isfinite(minX) || !std::isfinite(minY) || !std::isfinite(maxX) || !std::isfinite(maxY)) {
    // Projected beyond float range: the piece covers the whole frame as far as we know.
    const PixelRect& crop = frame.layout.crop();
    minX = float(crop.x0), minY = float(crop.y0), maxX = float(crop.x1), maxY = float(crop.y1);
    if (!std::isfinite(across)) across = std::max(maxX - minX, maxY - minY);
  }
  int i0, j0, i1, j1;
  if (!frame.layout.range(minX, minY, maxX, maxY, &i0, &j0, &i1, &j1)) return nullptr;
  std::unique_ptr<Piece> piece(new Piece(surface, uv, bound, eyeSplits));
  piece->rasterMinX = minX, piece->rasterMinY = minY, piece->rasterMaxX = maxX, piece->rasterMaxY = maxY;
  piece->rasterAcross = across;
  // Two keys, at shutter open and close: the grid's raster keys are the
  // keys' own positions (projectMotion()), inside each key's bound.
  const SurfaceMotion* motion = surface.motion();
  if (motion && frame.motionBlur && !frame.lens.active && motion->times.size() == 2 &&
      motion->times[0] == double(frame.options.shutterOpen) && motion->times[1] == double(frame.options.shutterClose)) {
    const glm::vec4 open = rasterBox(bounds.first, camera), close = rasterBox(bounds.last, camera);
    if (std::isfinite(open.x) && std::isfinite(open.y) && std::isfinite(open.z) && std::isfinite(open.w) &&
        std::isfinite(close.x) && std::isfinite(close.y) && std::isfinite(close.z) && std::isfinite(close.w)) {
      piece->sweeps = true;
      piece->openRaster = open, piece->closeRaster = close;
    }
  }
  piece->bucketI0 = i0, piece->bucketJ0 = j0, piece->bucketI1 = i1, piece->bucketJ1 = j1;
  piece->pendingBuckets_.store((i1 - i0 + 1) * (j1 - j0 + 1), std::memory_order_relaxed);
  return piece;
}

std::unique_ptr<Piece> Piece::makeRoot(const Surface& surface, const FrameContext& frame) {
  // A level of detail this frame does not show is never bound or diced.
  if (detailLevel(surface.attributes(), frame.camera, frame.options.relativeDetail).importance <= 0) return nullptr;
  auto piece = make(surface, UvRect{}, boundsOf(surface, UvRect{}), 0, frame);
  if (piece) piece->needsOuterSeams_ = true;
  return piece;
}

Piece::Action Piece::action(const FrameContext& frame, RenderStats& stats) {
  decided_.call([&] { decide(frame, stats); });
  return action_;
}

void Piece::decide(const FrameContext& frame, RenderStats& stats) {
  const auto start = Clock::now();
  const double detail = double(rasterMaxX - rasterMinX) * double(rasterMaxY - rasterMinY);
  if (const auto* expanded = surface_->expand(detail, frame.diagnostics)) {
    action_ = Action::Split;
    adoptExpansion(*expanded, frame);
    stats.splitDiceSeconds += std::chrono::duration<double>(Clock::now() - start).count();
    return;
  }
  // A cluster of points is one grid, one vertex per point, whatever its size
  // on screen: each is a disc of its own (Surface::discLayout).
  if (const Surface::DiscLayout discs = surface_->discLayout(); discs.points > 0) {
    action_ = Action::Dice;
    nu_ = discs.nu;
    nv_ = discs.nv;
    stats.splitDiceSeconds += std::chrono::duration<double>(Clock::now() - start).count();
    return;
  }
  const Camera& camera = frame.camera;
  const float nearClip = camera.nearClip();

  // Estimate the raster lengths of the piece along u and v from a lattice.
  float us[kLattice], vs[kLattice];
  for (int k = 0; k < kLattice; ++k) {
    us[k] = Surface::latticeValue(uv_.u0, uv_.u1, k, kLattice);
    vs[k] = Surface::latticeValue(uv_.v0, uv_.v1, k, kLattice);
  }
  glm::vec3 P[kLattice * kLattice];
  surface_->evaluateLatticePositions(us, kLattice, vs, kLattice, P);
  // Extreme displacement: measure the surface as the shader leaves it, so
  // that what it stretches is diced finer (and split where it crosses the
  // eye plane).
  if (surface_->attributes().extremeDisplacement && displaces(*surface_))
    for (int j = 0; j < kLattice; ++j)
      for (int i = 0; i < kLattice; ++i)
        P[j * kLattice + i] = displacedSurfacePoint(*surface_, us[i], vs[j], &frame.diagnostics);

  bool finite = true;
  glm::vec3 R[kLattice * kLattice];
  bool projectable[kLattice * kLattice];
  for (int k = 0; k < kLattice * kLattice; ++k) {
    finite = finite && std::isfinite(P[k].x) && std::isfinite(P[k].y) && std::isfinite(P[k].z);
    projectable[k] = P[k].z >= nearClip;
    R[k] = projectable[k] ? camera.rasterFromCamera(P[k]) : glm::vec3(0);
  }
  auto length = [&](int a, int b) {
    if (!projectable[a] || !projectable[b]) return 0.0f;
    return glm::length(glm::vec2(R[b]) - glm::vec2(R[a]));
  };
  float lenU = 0, lenV = 0, dzU = 0, dzV = 0;
  for (int j = 0; j < kLattice; ++j) {
    float row = 0, column = 0;
    for (int i = 0; i + 1 < kLattice; ++i) {
      row += length(j * kLattice + i, j * kLattice + i + 1);
      column += length(i * kLattice + j, (i + 1) * kLattice + j);
    }
    lenU = std::max(lenU, row);
    lenV = std::max(lenV, column);
    // The range of depth along the line, not its change end to end: a closed
    // sweep (a whole sphere's u) returns to its start.
    float loU = INFINITY, hiU = -INFINITY, loV = INFINITY, hiV = -INFINITY;
    for (int i = 0; i < kLattice; ++i) {
      loU = std::min(loU, P[j * kLattice + i].z), hiU = std::max(hiU, P[j * kLattice + i].z);
      loV = std::min(loV, P[i * kLattice + j].z), hiV = std::max(hiV, P[i * kLattice + j].z);
    }
    dzU = std::max(dzU, hiU - loU);
    dzV = std::max(dzV, hiV - loV);
  }

  // The micropolygon edge, chosen at the root and shared by every piece of
  // the surface (its seams need one metric): a blurred primitive is shaded
  // more coarsely (GeometricApproximation "motionfactor").
  if (needsOuterSeams_) {
    edge_ = std::sqrt(std::max(surface_->attributes().shadingRate, 1e-4f) * blurShadingFactor(P, R, projectable, frame));
    // Its size in focus: the blur spreads the area its seams keep (counting
    // the blur, a 1-pixel disk out of focus would get 16 chords and lose
    // 2.5% of its light).
    small_ = rasterAcross < kSmallAcross * edge_;
    // Made here rather than in makeRoot: only the process that renders the
    // piece pays for them, and every use of the seams comes after decide().
    Seam::ofSurface(*surface_, small_, seams_, &frame.diagnostics);
  }
  const bool spansEyePlane = camera.perspective() ? bound_.min.z < nearClip : false;
  const int depth = splitDepth(uv_);
  const bool canSplitU = splittable(uv_.u0, uv_.u1, 0.5f), canSplitV = splittable(uv_.v0, uv_.v1, 0.5f);
  const bool eyeSplitU = canSplitU && (dzU >= dzV || !canSplitV);
  const float eyeFraction = eyeSplitFraction(P, eyeSplitU, nearClip);
  const bool canEyeSplit = eyeSplitU ? splittable(uv_.u0, uv_.u1, eyeFraction) : splittable(uv_.v0, uv_.v1, eyeFraction);
  if (!finite) {
    action_ = Action::Cull;
    stats.culled++;
    frame.diagnostics.warnOnce("non-finite " + surface_->loc().toString(), surface_->loc(), surface_->request(),
                               "primitive has non-finite positions; it was skipped");
  } else if (spansEyePlane && eyeSplits_ < frame.eyeSplitLimit && depth < kMaxSplitDepth && canEyeSplit) {
    // Split where the piece crosses the eye plane, along the direction in which depth varies most.
    action_ = Action::Split;
    stats.split++;
    stats.eyeSplits++;
    splitInto(eyeSplitU, eyeFraction, /*eyeSplit=*/true, frame);
  } else {
    const float edge = edge_;
    // The ShadingRate's edge length, and enough segments to keep the area
    // of a primitive small on screen (only more: not needed where the piece
    // is split for its length anyway).
    int nuSeg = nearestPowerOfTwo(lenU / edge);
    int nvSeg = nearestPowerOfTwo(lenV / edge);
    bool fits = double(nuSeg) * double(nvSeg) <= double(frame.gridSize);
    if (fits) {
      int nuTurn, nvTurn;
      turningSegments(P, nuTurn, nvTurn);
      nuSeg = std::max(nuSeg, nuTurn);
      nvSeg = std::max(nvSeg, nvTurn);
      fits = double(nuSeg) * double(nvSeg) <= double(frame.gridSize);
    }
    if (fits && seams_[0]) {
      // A vertex at every bisection point of the seams around the piece, so
      // its boundary is the same polyline as its neighbours'.
      const SeamMetric metric{*surface_, camera, edge};
      const int most = frame.gridSize;
      nuSeg = std::max({nuSeg, seams_[0]->segmentsNeeded(metric, uv_.u0, uv_.u1, most),
                        seams_[1]->segmentsNeeded(metric, uv_.u0, uv_.u1, most)});
      nvSeg = std::max({nvSeg, seams_[2]->segmentsNeeded(metric, uv_.v0, uv_.v1, most),
                        seams_[3]->segmentsNeeded(metric, uv_.v0, uv_.v1, most)});
      fits = double(nuSeg) * double(nvSeg) <= double(frame.gridSize);
    }
    if (!fits && depth < kMaxSplitDepth && (canSplitU || canSplitV)) {
      action_ = Action::Split;
      stats.split++;
      splitInto(canSplitU && (nuSeg >= nvSeg || !canSplitV), 0.5f, /*eyeSplit=*/false, frame);
    } else if (spansEyePlane && !fits) {  // at the eye-split limit, or split as far as floats allow
      action_ = Action::Cull;
      stats.eyeSplitDropped++;
      frame.diagnostics.warnOnce("eye-split limit", surface_->loc(), surface_->request(),
                                 "primitive spans the eye plane and could not be split clear of it within the "
                                 "eye-split limit; the part that could not be diced was dropped");
    } else {
      if (!fits) {  // at the split-depth limit: dice as coarsely as the grid size allows
        const int side = std::max(1, int(std::sqrt(double(frame.gridSize))));
        nuSeg = std::min(nuSeg, side);
        nvSeg = std::min(nvSeg, side);
      }
      action_ = Action::Dice;
      nu_ = nuSeg + 1;
      nv_ = nvSeg + 1;
    }
  }
  stats.splitDiceSeconds += std::chrono::duration<double>(Clock::now() - start).count();
}

float Piece::blurShadingFactor(const glm::vec3* P, const glm::vec3* R, const bool* projectable,
                               const FrameContext& frame) const {
  // PRMan's GeometricApproximation "motionfactor": the shading rate grows by
  // motionfactor times the blur in units of 16 pixels.
  const float factor = surface_->attributes().motionFactor;
  if (!(factor > 0)) return 1;
  const SurfaceMotion* motion = surface_->motion();
  float blur = 0;
  if (motion && frame.motionBlur) {
    float us[kLattice], vs[kLattice];
    for (int k = 0; k < kLattice; ++k) {
      us[k] = Surface::latticeValue(uv_.u0, uv_.u1, k, kLattice);
      vs[k] = Surface::latticeValue(uv_.v0, uv_.v1, k, kLattice);
    }
    glm::vec3 Q[kLattice * kLattice];
    for (const auto& key : motion->later) {
      key->evaluateLatticePositions(us, kLattice, vs, kLattice, Q);
      for (int k = 0; k < kLattice * kLattice; ++k) {
        if (!projectable[k] || !(Q[k].z >= frame.camera.nearClip())) continue;
        const glm::vec2 r(frame.camera.rasterFromCamera(Q[k]));
        blur = std::max(blur, glm::length(r - glm::vec2(R[k])));  // how far the key moved it
      }
    }
  }
  if (frame.lens.active) {
    float z0 = INFINITY, z1 = 0;
    for (int k = 0; k < kLattice * kLattice; ++k)
      if (projectable[k]) z0 = std::min(z0, P[k].z), z1 = std::max(z1, P[k].z);
    if (z0 <= z1) {
      const glm::vec2 c = frame.lens.confusion(z0, z1);
      blur += 2 * std::max(c.x, c.y);
    }
  }
  return 1 + factor * blur / 16;
}

void Piece::splitInto(bool alongU, float fraction, bool eyeSplit, const FrameContext& frame) {
  UvRect a = uv_, b = uv_;
  // The split line is a new seam; its ends lie on this piece's seams.
  const SeamMetric metric{*surface_, frame.camera, edge_, &frame.diagnostics};
  std::shared_ptr<const Seam> seamsA[4] = {seams_[0], seams_[1], seams_[2], seams_[3]};
  std::shared_ptr<const Seam> seamsB[4] = {seams_[0], seams_[1], seams_[2], seams_[3]};
  // Split along u at u = mid: the new seam runs in v, its ends lie on the
  // v = v0 and v = v1 seams (0, 1), and it is a's u1 side (3) and b's u0 side
  // (2). Along v, the same with u and v swapped.
  const float mid = alongU ? splitValue(uv_.u0, uv_.u1, fraction) : splitValue(uv_.v0, uv_.v1, fraction);
  (alongU ? a.u1 : a.v1) = mid;
  (alongU ? b.u0 : b.v0) = mid;
  const int ends = alongU ? 0 : 2;
  glm::vec3 p0, p1;
  seams_[ends]->positions(metric, &mid, 1, &p0);
  seams_[ends + 1]->positions(metric, &mid, 1, &p1);
  // Displaced, the new seam's ends are where the seams they lie on put them.
  glm::vec3 d0 = p0, d1 = p1;
  if (displaces(*surface_)) {
    seams_[ends]->displacedPositions(metric, &mid, 1, &d0);
    seams_[ends + 1]->displacedPositions(metric, &mid, 1, &d1);
  }
  const auto seam = alongU ? std::make_shared<const Seam>(false, mid, uv_.v0, uv_.v1, p0, p1, d0, d1, small_)
                           : std::make_shared<const Seam>(true, mid, uv_.u0, uv_.u1, p0, p1, d0, d1, small_);
  seamsA[alongU ? 3 : 1] = seam;
  seamsB[alongU ? 2 : 0] = seam;
  std::vector<std::unique_ptr<Piece>> made;
  for (int side = 0; side < 2; ++side) {
    const UvRect& r = side == 0 ? a : b;
    Bounds childBounds = boundsOf(*surface_, r);
    childBounds.all = childBounds.all.intersect(bound_);
    auto child = make(*surface_, r, childBounds, eyeSplits_ + (eyeSplit ? 1 : 0), frame);
    if (!child) continue;
    for (int k = 0; k < 4; ++k) child->seams_[k] = side == 0 ? seamsA[k] : seamsB[k];
    child->dyadic_ = dyadic_ && fraction == 0.5f;
    child->edge_ = edge_;
    child->small_ = small_;
    // A child touches no bucket its parent does not (bounds nest).
    child->bucketI0 = std::max(child->bucketI0, bucketI0);
    child->bucketJ0 = std::max(child->bucketJ0, bucketJ0);
    child->bucketI1 = std::min(child->bucketI1, bucketI1);
    child->bucketJ1 = std::min(child->bucketJ1, bucketJ1);
    if (child->bucketI0 > child->bucketI1 || child->bucketJ0 > child->bucketJ1) continue;
    made.push_back(std::move(child));
  }
  // Nearest first, so occlusion culling sees the front pieces first.
  std::sort(made.begin(), made.end(),
            [](const std::unique_ptr<Piece>& x, const std::unique_ptr<Piece>& y) { return x->zMin() < y->zMin(); });
  adoptChildren(std::move(made));
}

void Piece::adoptExpansion(const std::vector<std::unique_ptr<Surface>>& surfaces, const FrameContext& frame) {
  std::vector<std::unique_ptr<Piece>> made;
  for (const auto& surface : surfaces) {
    auto child = makeRoot(*surface, frame);
    if (!child) continue;
    // Only the buckets that listed the procedural visit its surfaces (its
    // bound is the user's promise that they lie within it).
    child->bucketI0 = std::max(child->bucketI0, bucketI0);
    child->bucketJ0 = std::max(child->bucketJ0, bucketJ0);
    child->bucketI1 = std::min(child->bucketI1, bucketI1);
    child->bucketJ1 = std::min(child->bucketJ1, bucketJ1);
    if (child->bucketI0 > child->bucketI1 || child->bucketJ0 > child->bucketJ1) continue;
    made.push_back(std::move(child));
  }
  // Nearest first; ties keep the procedural's order, in every process alike.
  std::stable_sort(made.begin(), made.end(), [](const std::unique_ptr<Piece>& x, const std::unique_ptr<Piece>& y) {
    return x->zMin() < y->zMin();
  });
  adoptChildren(std::move(made));
}

void Piece::adoptChildren(std::vector<std::unique_ptr<Piece>> made) {
  auto buckets = [](const Piece& p) { return (p.bucketI1 - p.bucketI0 + 1) * (p.bucketJ1 - p.bucketJ0 + 1); };
  if (!abandoned_) {
    for (auto& child : made) child->pendingBuckets_.store(buckets(*child), std::memory_order_relaxed);
    children_ = std::move(made);
    return;
  }
  // Published under the mutex: an abandon() either comes first, and the
  // children never count its bucket, or after, and walks them.
  std::lock_guard lock(abandoned_->mutex());
  for (auto& child : made) {
    child->abandoned_ = abandoned_;
    const int pending = abandoned_->pendingIn(child->bucketI0, child->bucketJ0, child->bucketI1, child->bucketJ1);
    child->pendingBuckets_.store(pending, std::memory_order_relaxed);
  }
  children_ = std::move(made);
}

std::shared_ptr<const RasterGrid> Piece::grid(const FrameContext& frame, RenderStats& stats) {
  gridMade_.call([&] { grid_ = makeRasterGrid(*surface_, uv_, nu_, nv_, seams_, !dyadic_, edge_, frame, stats); });
  return grid_;
}

void Piece::release() {
  if (pendingBuckets_.fetch_sub(1, std::memory_order_acq_rel) == 1) {
    // No bucket will visit this piece again: its seams' bisections go with
    // the last piece along them.
    grid_.reset();
    children_.clear();
    for (auto& seam : seams_) seam.reset();
  }
}

size_t Piece::holding() const {
  size_t n = grid_ || !children_.empty() ? 1 : 0;
  for (const auto& child : children_) n += child->holding();
  return n;
}

void Piece::abandon(int i, int j) {
  // The bucket keeps this piece and its children alive until here: their
  // counts include it, so no render can free them under the walk.
  for (const auto& child : children_)
    if (child->touchesBucket(i, j)) child->abandon(i, j);
  release();
}

}  // namespace reyes
