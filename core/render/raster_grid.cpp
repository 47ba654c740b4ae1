#include "core/render/raster_grid.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include "core/geometry/surface_motion.h"
#include "core/render/detail_level.h"
#include "core/render/displace.h"
#include "core/shading/shader.h"
#include "core/util/quote.h"

namespace reyes {

namespace {

using Clock = std::chrono::steady_clock;
double secondsSince(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

bool finite(const glm::vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

// Shaded values beyond this count as non-finite: a pixel sums at most about a
// million weighted samples, and 1e30 times that still fits in a float, so no
// finite colour can overflow to Inf in the filter.
constexpr float kMaxShadedValue = 1e30f;
bool usable(const glm::vec3& v) {
  return finite(v) && std::max({std::abs(v.x), std::abs(v.y), std::abs(v.z)}) <= kMaxShadedValue;
}

// Signed area (twice) of micropolygon (i, j) in raster space.
float windingOf(const std::vector<glm::vec3>& r, int nu, int i, int j) {
  const glm::vec3& a = r[size_t(j) * nu + i];
  const glm::vec3& b = r[size_t(j) * nu + i + 1];
  const glm::vec3& c = r[size_t(j + 1) * nu + i + 1];
  const glm::vec3& d = r[size_t(j + 1) * nu + i];
  // From differences, not absolute coordinates (see the hider).
  const float abx = b.x - a.x, aby = b.y - a.y, acx = c.x - a.x, acy = c.y - a.y, adx = d.x - a.x, ady = d.y - a.y;
  return (abx * acy - aby * acx) + (acx * ady - acy * adx);
}

// The parameters of a grid's boundary vertices along its four seams (v = v0,
// v = v1, u = u0, u = u1): lattice values, snapped to the seams' bisection
// points for a piece cut off a midpoint.
struct SeamParameters {
  std::vector<float> ts[4];
};

void seamParameters(const UvRect& uv, int nu, int nv, const std::shared_ptr<const Seam> seams[4], bool snap,
                    const SeamMetric& metric, SeamParameters& out) {
  for (int side = 0; side < 4; ++side) {
    const bool alongU = side < 2;
    const int count = alongU ? nu : nv;
    const float t0 = alongU ? uv.u0 : uv.v0, t1 = alongU ? uv.u1 : uv.v1;
    std::vector<float>& ts = out.ts[side];
    ts.resize(size_t(count));
    for (int k = 0; k < count; ++k) ts[size_t(k)] = Surface::latticeValue(t0, t1, k, count);
    if (snap) seams[side]->snap(metric, ts.data(), count);
  }
}

size_t boundaryIndex(const ShadingGrid& grid, int side, int k) {
  switch (side) {
    case 0: return grid.index(k, 0);
    case 1: return grid.index(k, grid.nv - 1);
    case 2: return grid.index(0, k);
    default: return grid.index(grid.nu - 1, k);
  }
}

// Moves the grid's boundary vertices onto the piece's seams, so that grids
// diced at different rates on either side of a seam meet without cracks:
// onto the seams of the undisplaced surface, or (displaced) of the displaced one.
void placeOnSeams(const std::shared_ptr<const Seam> seams[4], const SeamParameters& params, const SeamMetric& metric,
                  bool displaced, ShadingGrid& grid) {
  thread_local std::vector<glm::vec3> ps;
  for (int side = 0; side < 4; ++side) {
    const std::vector<float>& ts = params.ts[side];
    const int count = int(ts.size());
    ps.resize(ts.size());
    if (displaced) seams[side]->displacedPositions(metric, ts.data(), count, ps.data());
    else seams[side]->positions(metric, ts.data(), count, ps.data());
    for (int k = 0; k < count; ++k) grid.P[boundaryIndex(grid, side, k)] = ps[size_t(k)];
  }
}

// The lights that may reach the grid (a ball around its vertices): a light
// that reaches nothing costs nothing.
const std::vector<std::shared_ptr<const LightShader>>& lightsReaching(
    const std::vector<std::shared_ptr<const LightShader>>& lights, const ShadingGrid& grid) {
  thread_local std::vector<std::shared_ptr<const LightShader>> reaching;
  glm::vec3 lo(INFINITY), hi(-INFINITY);
  for (size_t k = 0, n = grid.size(); k < n; ++k) {
    lo = glm::min(lo, grid.P[k]);
    hi = glm::max(hi, grid.P[k]);
  }
  const glm::vec3 centre = 0.5f * (lo + hi);
  const float radius = 0.5f * glm::length(hi - lo) * 1.0001f;
  reaching.clear();
  for (const auto& light : lights)
    if (light->mayReach(centre, radius)) reaching.push_back(light);
  return reaching;
}

// A moving surface's vertices: how far each key has moved each vertex from
// where the first key put it (at the grid's (u, v), so the diced, seamed and
// shaded vertices move with the surface). Offsets at the key times.
struct MotionOffsets {
  std::vector<double> times;                   // RIB times, one per key
  std::vector<std::vector<glm::vec3>> offset;  // [key][vertex]; key 0 is zero
  // Where a time falls between the keys: found once for all of a grid's
  // vertices, not for each.
  struct Span {
    size_t key = 0;       // the key at or before the time
    bool between = false;  // false: at that key (before the first or after the last)
    float f = 0;          // between: the fraction of the way to key + 1
  };
  Span spanAt(double t) const {
    if (t <= times.front()) return {};
    for (size_t k = 1; k < times.size(); ++k)
      if (t <= times[k]) return {k - 1, true, float((t - times[k - 1]) / (times[k] - times[k - 1]))};
    return {times.size() - 1, false, 0};
  }
  glm::vec3 at(const Span& s, size_t v) const {
    if (!s.between) return offset[s.key][v];
    return offset[s.key][v] + s.f * (offset[s.key + 1][v] - offset[s.key][v]);
  }
};

MotionOffsets motionOffsets(const Surface& surface, const SurfaceMotion& motion, const UvRect& uv, int nu, int nv) {
  std::vector<float> us(static_cast<size_t>(nu)), vs(static_cast<size_t>(nv));
  for (int i = 0; i < nu; ++i) us[size_t(i)] = Surface::latticeValue(uv.u0, uv.u1, i, nu);
  for (int j = 0; j < nv; ++j) vs[size_t(j)] = Surface::latticeValue(uv.v0, uv.v1, j, nv);
  const size_t n = size_t(nu) * size_t(nv);
  MotionOffsets out;
  out.times.assign(motion.times.begin(), motion.times.end());
  std::vector<glm::vec3> first(n), key(n);
  surface.evaluateLatticePositions(us.data(), nu, vs.data(), nv, first.data());
  out.offset.emplace_back(n, glm::vec3(0));
  for (const auto& later : motion.later) {
    later->evaluateLatticePositions(us.data(), nu, vs.data(), nv, key.data());
    for (size_t v = 0; v < n; ++v) key[v] -= first[v];
    out.offset.push_back(key);
  }
  return out;
}

// RasterGrid::blocks, from the keys and the swept boxes (a still grid: its
// one raster position).
void blockBounds(RasterGrid& out) {
  constexpr int kBlock = RasterGrid::kBlock;
  const int nu = out.nu, nv = out.nv;
  out.blocks.assign(out.blockCount(), {});
  const bool moving = out.moving();
  const std::vector<glm::vec3>&first = moving ? out.keyRaster.front() : out.raster;
  const std::vector<glm::vec3>&last = moving ? out.keyRaster.back() : out.raster;
  const std::vector<glm::vec3>&sweptLo = moving ? out.sweptLo : out.raster;
  const std::vector<glm::vec3>&sweptHi = moving ? out.sweptHi : out.raster;
  size_t b = 0;
  for (int bj = 0; bj + 1 < nv; bj += kBlock)
    for (int bi = 0; bi + 1 < nu; bi += kBlock, ++b) {
      RasterGrid::BlockBound& block = out.blocks[b];
      const int iEnd = std::min(bi + kBlock, nu - 1), jEnd = std::min(bj + kBlock, nv - 1);
      for (int j = bj; j <= jEnd; ++j)
        for (int i = bi; i <= iEnd; ++i) {
          const size_t k = size_t(j) * size_t(nu) + size_t(i);
          if (std::isnan(first[k].x)) continue;
          block.sweptLo = glm::min(block.sweptLo, sweptLo[k]);
          block.sweptHi = glm::max(block.sweptHi, sweptHi[k]);
          block.firstLo = glm::min(block.firstLo, glm::vec2(first[k]));
          block.firstHi = glm::max(block.firstHi, glm::vec2(first[k]));
          block.lastLo = glm::min(block.lastLo, glm::vec2(last[k]));
          block.lastHi = glm::max(block.lastHi, glm::vec2(last[k]));
        }
    }
}

// The grid's raster positions at its time keys over the shutter: its open
// and close, and every key time between. grid.P is the position at shutter
// open. Returns the number of vertices visible at every key.
size_t projectMotion(const MotionOffsets& motion, const ShadingGrid& grid, const FrameContext& frame, RasterGrid& out) {
  const double open = frame.options.shutterOpen, close = frame.options.shutterClose;
  std::vector<double> times{open};
  for (double t : motion.times)
    if (t > open && t < close) times.push_back(t);
  times.push_back(close);
  const size_t n = grid.size();
  const Camera& camera = frame.camera;
  const float nearClip = camera.nearClip(), farClip = camera.farClip();
  out.keyTimes.clear();
  out.keyRaster.assign(times.size(), std::vector<glm::vec3>(n));
  std::vector<uint8_t> clipped(n, 0);
  const MotionOffsets::Span opened = motion.spanAt(open);
  // The usual motion: the shutter opens at the first key, whose offsets are
  // zero. The grid is then where project() put it at shutter open, and each
  // vertex at a key is grid.P plus that key's offset: the same sums as the
  // general case's, without finding the spans again for every vertex.
  const bool openAtFirstKey = !opened.between && opened.key == 0;
  for (size_t key = 0; key < times.size(); ++key) {
    out.keyTimes.push_back(key + 1 == times.size() ? 1.0f : frame.shutterFraction(times[key]));
    std::vector<glm::vec3>& raster = out.keyRaster[key];
    if (key == 0 && openAtFirstKey) {
      for (size_t k = 0; k < n; ++k) {
        if (std::isnan(out.raster[k].x))
          clipped[k] = 1;
        else
          raster[k] = out.raster[k];
      }
      continue;
    }
    auto place = [&](size_t k, const glm::vec3& p) {
      if (!(p.z >= nearClip) || !(p.z <= farClip) || !finite(p))
        clipped[k] = 1;
      else
        raster[k] = camera.rasterFromCamera(p);
    };
    const MotionOffsets::Span then = motion.spanAt(times[key]);
    if (openAtFirstKey && !then.between) {
      const std::vector<glm::vec3>& offset = motion.offset[then.key];
      for (size_t k = 0; k < n; ++k) place(k, grid.P[k] + offset[k]);
    } else {
      for (size_t k = 0; k < n; ++k) place(k, grid.P[k] + (motion.at(then, k) - motion.at(opened, k)));
    }
  }
  size_t visible = 0;
  for (size_t k = 0; k < n; ++k) {
    if (!clipped[k]) {
      ++visible;
      continue;
    }
    for (auto& r : out.keyRaster) r[k].x = std::numeric_limits<float>::quiet_NaN();
    out.clipped = true;
  }
  out.raster = out.keyRaster[0];
  out.sweptLo = out.keyRaster[0];
  out.sweptHi = out.keyRaster[0];
  for (size_t key = 1; key < out.keyRaster.size(); ++key)
    for (size_t k = 0; k < n; ++k) {
      out.sweptLo[k] = glm::min(out.sweptLo[k], out.keyRaster[key][k]);
      out.sweptHi[k] = glm::max(out.sweptHi[k], out.keyRaster[key][k]);
    }
  return visible;
}

// The (u, v) of each vertex in the trim curves' space: the surface's
// mapped parameters at the lattice dice() uses.
void trimParameters(const Surface& surface, const UvRect& uv, int nu, int nv, RasterGrid& out) {
  const Surface::ParameterMap& m = surface.parameterMap();
  out.trim = surface.trimCurves();
  out.trimUv.resize(size_t(nu) * size_t(nv));
  for (int j = 0; j < nv; ++j) {
    const float v = m.vOffset + m.vScale * Surface::latticeValue(uv.v0, uv.v1, j, nv);
    for (int i = 0; i < nu; ++i)
      out.trimUv[size_t(j) * size_t(nu) + size_t(i)] =
          glm::vec2(m.uOffset + m.uScale * Surface::latticeValue(uv.u0, uv.u1, i, nu), v);
  }
}

// ---- The steps, in PRMan's order (Advanced RenderMan, section 6.2) ----

// 1. Dice: the piece's vertices, its boundary on its seams.
void dice(const Surface& surface, const UvRect& uv, int nu, int nv, const std::shared_ptr<const Seam> seams[4],
          const SeamParameters& params, const SeamMetric& metric, ShadingGrid& grid) {
  surface.dice(uv, nu, nv, grid);
  if (seams[0]) placeOnSeams(seams, params, metric, /*displaced=*/false, grid);
}

// 2. Displace: the displacement shader moves P (and may set N); the boundary
// is then put on the displaced seams, which both grids along a seam share, so
// a split stays closed; then N and Ng follow the displaced P.
void displace(const Surface& surface, const std::shared_ptr<const Seam> seams[4], const SeamParameters& params,
              const SeamMetric& metric, const FrameContext& frame, MessageBoard& board, ShadingGrid& grid) {
  thread_local std::vector<glm::vec3> before;
  before = grid.P.values;
  const bool setN = runDisplacement(surface, grid, board, frame.diagnostics);
  if (seams[0]) placeOnSeams(seams, params, metric, /*displaced=*/true, grid);
  normalsAfterDisplacement(surface, setN, grid);
  checkDisplacementBound(surface, before, grid.P.values, frame.diagnostics);
}

// 3. Project: raster positions (at every time key of a moving grid);
// vertices in front of the near plane or behind the far plane clip their
// micropolygons. Returns the number of vertices that can be seen.
size_t project(const Surface& surface, const ShadingGrid& grid, const MotionOffsets& motion, const FrameContext& frame,
               RasterGrid& out) {
  const Camera& camera = frame.camera;
  const size_t n = grid.size();
  out.raster.resize(n);
  const float nearClip = camera.nearClip(), farClip = camera.farClip();
  size_t visible = 0;
  for (size_t k = 0; k < n; ++k) {
    const glm::vec3& p = grid.P[k];
    if (!(p.z >= nearClip) || !(p.z <= farClip) || !finite(p)) {
      out.raster[k] = glm::vec3(std::numeric_limits<float>::quiet_NaN(), 0, p.z);
      out.clipped = true;
      continue;
    }
    out.raster[k] = camera.rasterFromCamera(p);
    ++visible;
  }
  if (surface.motion() && frame.motionBlur) visible = projectMotion(motion, grid, frame, out);
  if (out.moving() || frame.lens.active) blockBounds(out);  // the hider's blurred path reads them
  return visible;
}

// A point's camera-space radius at RIB time t: linear between the radii its
// motion keys give it (a width that changes, or a moving scale).
float discRadiusAt(const Surface& surface, size_t k, double t) {
  const SurfaceMotion* motion = surface.motion();
  if (!motion || t <= motion->times.front()) return surface.discRadius(k);
  auto keyRadius = [&](size_t key) { return key == 0 ? surface.discRadius(k) : motion->later[key - 1]->discRadius(k); };
  for (size_t key = 1; key < motion->times.size(); ++key)
    if (t <= motion->times[key]) {
      const double t0 = motion->times[key - 1], t1 = motion->times[key];
      const float f = t1 > t0 ? float((t - t0) / (t1 - t0)) : 1.0f;
      return keyRadius(key - 1) + f * (keyRadius(key) - keyRadius(key - 1));
    }
  return keyRadius(motion->times.size() - 1);
}

// 3b. Points: each disc's raster radii, from its camera-space radius at its
// centre's depth (a disc parallel to the image plane projects to an exact
// circle, an ellipse on non-square pixels), at shutter open and, for a
// moving grid, at each of its time keys; the padding vertices past the last
// point are clipped.
void projectDiscs(const Surface& surface, size_t points, const FrameContext& frame, RasterGrid& out) {
  const Camera& camera = frame.camera;
  // Raster units per camera unit at depth 1 (perspective) or at any depth.
  const glm::vec2 perUnit(std::abs(camera.xScale()), std::abs(camera.yScale()));
  auto radii = [&](const std::vector<glm::vec3>& raster, double t) {
    std::vector<glm::vec2> r(points, glm::vec2(0));
    for (size_t k = 0; k < points; ++k) {
      if (std::isnan(raster[k].x)) continue;
      const float depth = camera.perspective() ? raster[k].z : 1.0f;
      r[k] = discRadiusAt(surface, k, t) / depth * perUnit;
    }
    return r;
  };
  const double open = frame.options.shutterOpen, close = frame.options.shutterClose;
  out.discRadii = radii(out.raster, open);
  out.keyDiscRadii.clear();
  for (size_t key = 0; key < out.keyRaster.size(); ++key)
    out.keyDiscRadii.push_back(key == 0 ? out.discRadii : radii(out.keyRaster[key], open + out.keyTimes[key] * (close - open)));
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (size_t k = points; k < out.raster.size(); ++k) {
    out.raster[k].x = nan;
    for (auto& key : out.keyRaster) key[k].x = nan;
  }
}

// 4. Cull what faces away: Sides 1 culls it; so does an opaque closed surface
// seen from outside, whose far side is hidden by its near side. As in PRMan
// this comes before surface shading, which a culled grid never pays for.
// True when no micropolygon is left facing the eye.
bool facesAway(const Surface& surface, const ShadingGrid& grid, const FrameContext& frame, RasterGrid& out) {
  const Attributes& attrs = surface.attributes();
  if (out.solid) return false;  // where a solid's surface faces away the ray leaves it: the hider needs that
  if (out.discs()) return false;  // points face the camera
  // Displaced, the surface is no longer convex: a micropolygon folded over a
  // bump's crest can wind backwards where its other half is in front.
  float outsideWinding;
  if (!frame.seesBehindTheNearest() && !displaces(surface) && surface.closedConvex(&outsideWinding) &&
      (!frame.camera.perspective() || surface.eyeOutside(glm::dvec3(0.0)))) {
    out.cullHiddenBackFaces = true;
    out.outsideSign = outsideWinding;
  }
  // Will the shader leave the grid opaque? The standard shaders set Oi = Os.
  bool opaqueForSure = attrs.surface->opacityIsOs() && !attrs.atmosphere;
  for (size_t k = 0; opaqueForSure && k < grid.Os.values.size(); ++k)
    opaqueForSure = grid.Os.values[k].x >= 1 && grid.Os.values[k].y >= 1 && grid.Os.values[k].z >= 1;
  const bool cullFacingAway = out.cullBackFaces || (out.cullHiddenBackFaces && opaqueForSure);
  if (!cullFacingAway) return false;
  const float awaySign = out.cullBackFaces ? out.frontSign : out.outsideSign;
  const int nu = grid.nu, nv = grid.nv;
  // A moving grid may turn to face the eye during the shutter.
  std::vector<const std::vector<glm::vec3>*> keys{&out.raster};
  for (size_t key = 1; key < out.keyRaster.size(); ++key) keys.push_back(&out.keyRaster[key]);
  for (const std::vector<glm::vec3>* r : keys)
    for (int j = 0; j + 1 < nv; ++j)
      for (int i = 0; i + 1 < nu; ++i)
        if (windingOf(*r, nu, i, j) * awaySign > 0) return false;
  return true;
}

// 5. The surface shader, with the lights that may reach the grid. Returns
// the number of non-finite values it replaced itself.
size_t shadeSurface(const Surface& surface, ShadingGrid& grid, const FrameContext& frame, MessageBoard& board) {
  const Attributes& attrs = surface.attributes();
  const size_t n = grid.size();
  if (frame.camera.perspective()) {
    grid.I.values = grid.P.values;
  } else {
    grid.I.setVarying(n);
    for (size_t k = 0; k < n; ++k) grid.I[k] = glm::vec3(0, 0, grid.P[k].z);
  }
  ShadingContext ctx(grid, lightsReaching(attrs.lights, grid));
  ctx.setMessageBoard(&board);
  ctx.setPrimitive(&attrs, &surface.cameraFromObject());
  attrs.surface->shade(ctx);
  for (const auto& e : ctx.errors()) frame.diagnostics.error(e.loc, "", e.message);
  return ctx.nonFiniteCount();
}

// 6. The atmosphere (a volume shader between the surface and the eye):
// changes Ci and Oi.
size_t shadeAtmosphere(const Surface& surface, ShadingGrid& grid, const FrameContext& frame, MessageBoard& board) {
  const VolumeShader* atmosphere = surface.attributes().atmosphere.get();
  if (!atmosphere) return 0;
  ShadingContext ctx(grid, lightsReaching(surface.attributes().lights, grid));
  ctx.setMessageBoard(&board);
  ctx.setPrimitive(&surface.attributes(), &surface.cameraFromObject());
  atmosphere->shade(ctx);
  for (const auto& e : ctx.errors()) frame.diagnostics.error(e.loc, "", e.message);
  return ctx.nonFiniteCount();
}

// 7. Bust: the shaded colours into the grid the hider samples, with the NaN
// guard. Returns whether any value was not usable.
bool bust(const ShadingGrid& grid, RasterGrid& out) {
  const size_t n = grid.size();
  out.Ci.resize(n);
  out.Oi.resize(n);
  bool nonFinite = false;
  for (size_t k = 0; k < n; ++k) {
    glm::vec3 c = grid.Ci[k], o = grid.Oi[k];
    if (!usable(c) || !usable(o)) {
      nonFinite = true;
      c = glm::vec3(0);
      o = usable(o) ? o : glm::vec3(1);
    }
    o = glm::clamp(o, glm::vec3(0), glm::vec3(1));
    out.Ci[k] = c;
    out.Oi[k] = o;
    if (o.x < 1 || o.y < 1 || o.z < 1) out.opaque = false;
  }
  return nonFinite;
}

}  // namespace

std::shared_ptr<const RasterGrid> makeRasterGrid(const Surface& surface, const UvRect& uv, int nu, int nv,
                                                 const std::shared_ptr<const Seam> seams[4], bool snapToSeams,
                                                 float edge, const FrameContext& frame, RenderStats& stats) {
  auto start = Clock::now();
  const Attributes& attrs = surface.attributes();
  // One grid per thread, reused: dice() resets every variable it fills, and
  // reusing the arrays saves allocating and clearing them for every grid.
  thread_local ShadingGrid grid;
  thread_local SeamParameters params;
  const SeamMetric metric{surface, frame.camera, edge, &frame.diagnostics};
  if (seams[0]) seamParameters(uv, std::max(nu, 2), std::max(nv, 2), seams, snapToSeams, metric, params);
  dice(surface, uv, nu, nv, seams, params, metric, grid);
  const size_t n = grid.size();
  // Points are shaded once, at their centres: u = v = 0.5 on each disc, and
  // no derivatives across them.
  const Surface::DiscLayout discs = surface.discLayout();
  grid.independentVertices = discs.points > 0;
  grid.centeredDerivatives = attrs.centeredDerivatives;
  grid.extrapolatedDerivatives = attrs.extrapolatedDerivatives;
  if (grid.independentVertices) {
    grid.u.setUniform(0.5f);
    grid.v.setUniform(0.5f);
    grid.du = grid.dv = 0;
  }

  // Message passing: what the grid's shaders read of each other, in the order they run.
  MessageBoard board = messageBoard(surface);
  if (displaces(surface)) {
    stats.splitDiceSeconds += secondsSince(start);
    start = Clock::now();
    displace(surface, seams, params, metric, frame, board, grid);
    stats.shadeSeconds += secondsSince(start);
    start = Clock::now();
  } else if (attrs.displacement) {
    runDisplacement(surface, grid, board, frame.diagnostics);  // a shader that only sets N (a bump)
  }

  // A moving surface is shaded where it is when the shutter opens; its
  // displacement moves with it.
  MotionOffsets motion;
  if (surface.motion()) {
    motion = motionOffsets(surface, *surface.motion(), uv, nu, nv);
    const MotionOffsets::Span opened = motion.spanAt(frame.options.shutterOpen);
    for (size_t k = 0; k < n; ++k) grid.P[k] += motion.at(opened, k);
  }

  auto out = std::make_shared<RasterGrid>();
  out->surface = &surface;
  out->nu = nu;
  out->nv = nv;
  out->matte = attrs.matte;
  const DetailLevel level = detailLevel(attrs, frame.camera, frame.options.relativeDetail);
  out->detailImportance = level.importance;
  out->detailFadingIn = level.fadingIn;
  out->smooth = attrs.smoothShading;
  if (surface.trimCover(uv) == TrimCurves::Cover::Part) trimParameters(surface, uv, nu, nv, *out);
  out->cullBackFaces = attrs.sides == 1 && !attrs.solid;
  // With outward normals (no orientation flip) a front-facing micropolygon
  // winds positively in raster space (y down); the flip reverses that.
  out->frontSign = surface.rightHanded() ? -1.0f : 1.0f;
  out->solid = attrs.solid.get();

  const size_t visible = project(surface, grid, motion, frame, *out);
  if (discs.points > 0) {
    out->cullBackFaces = false;
    projectDiscs(surface, discs.points, frame, *out);
  }
  if (visible == 0 || facesAway(surface, grid, frame, *out)) {
    stats.culled++;
    stats.splitDiceSeconds += secondsSince(start);
    return nullptr;
  }
  stats.diced++;
  stats.micropolygons += discs.points > 0 ? uint64_t(discs.points) : uint64_t(nu - 1) * uint64_t(nv - 1);
  stats.splitDiceSeconds += secondsSince(start);

  const auto shadeStart = Clock::now();
  size_t replaced = shadeSurface(surface, grid, frame, board);
  replaced += shadeAtmosphere(surface, grid, frame, board);
  stats.shadedVertices += n;
  // A shader may have replaced non-finite values itself (and said so).
  const bool nonFinite = bust(grid, *out) || replaced > 0;
  if (out->solid) out->opaque = false;
  if (frame.seesBehindTheNearest()) out->opaque = false;
  if (nonFinite) {
    stats.nonFiniteShading++;
    frame.diagnostics.warnOnce(
        "non-finite shading " + surface.loc().toString(), surface.loc(), surface.request(),
        "shader " + quote(attrs.surface->name()) + " produced NaN or Inf; those values were replaced by 0");
  }
  stats.shadeSeconds += secondsSince(shadeStart);
  return out;
}

}  // namespace reyes
