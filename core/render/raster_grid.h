#pragma once
// A grid ready for the hider: diced, shaded and projected to raster space.
// Made once per diced piece and shared by every bucket the piece touches.
#include <glm/glm.hpp>
#include <cmath>
#include <memory>
#include <vector>

#include "core/geometry/surface.h"
#include "core/render/frame_context.h"
#include "core/render/render_stats.h"
#include "core/render/seam.h"
#include "core/scene/solid.h"

namespace reyes {

struct RasterGrid {
  const Surface* surface = nullptr;  // what was diced (identifies its fragments)
  int nu = 0, nv = 0;
  std::vector<glm::vec3> raster;  // x, y in pixels, z = camera depth; NaN x where clipped
  std::vector<glm::vec3> Ci, Oi;  // premultiplied colour and opacity
  bool opaque = true;             // every Oi is 1: only the nearest point per sample matters
  bool matte = false;             // occludes, but adds neither colour nor alpha
  bool clipped = false;           // some vertex is clipped (its raster x is NaN)
  bool smooth = false;            // ShadingInterpolation "smooth"
  bool cullBackFaces = false;     // Sides 1 (never for a solid: its back faces are where rays leave it)
  // A surface of a solid (SolidBegin "primitive"): every point a sample sees
  // is kept, front and back, and the solid's tree decides which show
  // (core/render/solid_hits.h). Such a grid is never `opaque`.
  const SolidLeaf* solid = nullptr;
  float frontSign = 1;            // raster winding sign of a front-facing micropolygon
  // A closed convex surface seen from outside: when the grid is opaque, its
  // micropolygons facing away (winding * outsideSign < 0) are hidden behind
  // its own front and are skipped.
  bool cullHiddenBackFaces = false;
  float outsideSign = 1;
  // DetailRange: the share of samples this level keeps (1: all) and whether
  // it is fading in. Sample s, with a number u in [0, 1) that depends on its
  // pixel and place alone, is kept by a level fading out when u < importance
  // and by one fading in when u >= 1 - importance: two levels whose
  // transitions meet (importances summing to 1) share every sample once.
  float detailImportance = 1;
  bool detailFadingIn = false;
  bool dissolved() const { return detailImportance < 1; }
  bool keeps(float u) const { return detailFadingIn ? u >= 1 - detailImportance : u < detailImportance; }
  // TrimCurve, where it passes through the grid: each vertex's (u, v) in the
  // trim curves' space, interpolated at each sample a micropolygon covers;
  // the sample is not covered where the curves cut the surface away. Null
  // (and no trimUv) when the grid is kept whole.
  const TrimCurves* trim = nullptr;
  std::vector<glm::vec2> trimUv;
  // Points: each of the first discRadii.size() vertices is a disc of its
  // own, centred on it, of these raster radii in x and y (0: nothing), at
  // its centre's depth; no micropolygons join the vertices. Empty for
  // every other grid.
  std::vector<glm::vec2> discRadii;
  bool discs() const { return !discRadii.empty(); }
  // Moving points: each disc's raster radii at each time key (keyTimes),
  // linear between them, as its centre moves (a width that changes between
  // motion samples, or a depth that does); keyDiscRadii[0] is discRadii.
  // Empty while the grid does not move.
  std::vector<std::vector<glm::vec2>> keyDiscRadii;
  // Motion blur: the vertices' raster positions at each time key, as
  // fractions of the shutter (0 first, 1 last, increasing), linear between
  // them; keyRaster[0] is raster. Empty while the grid does not move. A
  // vertex clipped at any key is clipped at all (NaN x in every key).
  std::vector<float> keyTimes;
  std::vector<std::vector<glm::vec3>> keyRaster;
  // Each vertex's least and most raster coordinates over its keys (x, y and
  // depth): the box its motion stays in. Made once per grid, where every
  // bucket the grid reaches would gather them from every key.
  std::vector<glm::vec3> sweptLo, sweptHi;
  bool moving() const { return !keyTimes.empty(); }
  // The hider takes a grid's micropolygons in blocks of kBlock x kBlock
  // (fewer at the grid's far edges), row by row. For a grid that moves or
  // is seen through a lens (the hider's blurred path), each block's
  // unclipped vertices: the box of their sweeps (sweptLo, sweptHi; a still
  // grid's raster positions) and their raster x, y boxes at the first and
  // the last key. Made once per grid when it is projected, where every
  // bucket the grid reaches would gather them again; empty for other grids.
  static constexpr int kBlock = 4;
  struct BlockBound {
    glm::vec3 sweptLo{INFINITY}, sweptHi{-INFINITY};
    glm::vec2 firstLo{INFINITY}, firstHi{-INFINITY}, lastLo{INFINITY}, lastHi{-INFINITY};
  };
  std::vector<BlockBound> blocks;
  size_t blockCount() const { return size_t((nu - 1 + kBlock - 1) / kBlock) * size_t((nv - 1 + kBlock - 1) / kBlock); }
};

// Dices piece `uv` of `surface` into an nu x nv grid, places its boundary on
// the piece's seams (v = v0, v = v1, u = u0, u = u1; snapping its vertices to
// their bisection points when the piece was cut off a midpoint; `edge` is the
// micropolygon edge the seams were made for), shades it
// and projects it. Returns nullptr when nothing of it can be seen (all back-facing under
// Sides 1, or all clipped).
std::shared_ptr<const RasterGrid> makeRasterGrid(const Surface& surface, const UvRect& uv, int nu, int nv,
                                                 const std::shared_ptr<const Seam> seams[4], bool snapToSeams,
                                                 float edge, const FrameContext& frame, RenderStats& stats);

}  // namespace reyes
