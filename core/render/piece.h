#pragma once
// A piece of a surface in the split tree. Whether a piece is culled, split or
// diced depends only on the piece and the camera, never on the bucket asking,
// so every bucket (in any process) sees the same tree. Children and grids are
// made on first use and freed when the last bucket that overlaps the piece is
// done with it, which keeps memory bounded by the band of active buckets.
#include <atomic>
#include <memory>
#include <vector>

#include "core/geometry/surface.h"
#include "core/render/abandoned_buckets.h"
#include "core/render/frame_context.h"
#include "core/render/raster_grid.h"
#include "core/render/render_stats.h"
#include "core/render/seam.h"
#include "core/util/once_flag.h"

namespace reyes {

class Piece {
 public:
  enum class Action { Cull, Split, Dice };

  // The camera-space bounds of a piece: over its whole motion (already
  // clipped to its parent's), and at its first and last motion key (a still
  // surface's one bound all three).
  struct Bounds {
    Bound3 all, first, last;
  };
  static Bounds boundsOf(const Surface& surface, const UvRect& uv);
  // Returns nullptr when the piece touches no bucket.
  static std::unique_ptr<Piece> make(const Surface& surface, const UvRect& uv, const Bounds& bounds, int eyeSplits,
                                     const FrameContext& frame);
  // A whole surface; its outer seams are made when it is first decided on.
  static std::unique_ptr<Piece> makeRoot(const Surface& surface, const FrameContext& frame);
  // Buckets may be abandoned (abandon()): the piece and every piece split
  // from it count only the buckets not abandoned when they are made. Set on
  // a root before any bucket visits it.
  void allowAbandoning(AbandonedBuckets* abandoned) { abandoned_ = abandoned; }

  const Surface& surface() const { return *surface_; }
  const Bound3& bound() const { return bound_; }
  float zMin() const { return bound_.min.z; }
  // Raster bound (x, y in pixels) and the inclusive bucket range it touches.
  float rasterMinX, rasterMinY, rasterMaxX, rasterMaxY;
  // The raster bound's longer side before the circle of confusion grows it:
  // the piece's own size on screen, which sets how finely it is diced.
  float rasterAcross;
  // A piece moving from one key at shutter open to one at close, with no
  // lens: its raster bounds at open and at close (x0, y0, x1, y1). The
  // hider moves raster points linearly between them, so at a fraction t of
  // the shutter the piece lies in the box between, a fraction t of the way.
  bool sweeps = false;
  glm::vec4 openRaster{0}, closeRaster{0};
  int bucketI0, bucketJ0, bucketI1, bucketJ1;
  bool touchesBucket(int i, int j) const { return i >= bucketI0 && i <= bucketI1 && j >= bucketJ0 && j <= bucketJ1; }

  // Decides (once, thread-safely) what to do with the piece.
  Action action(const FrameContext& frame, RenderStats& stats);
  // After action() == Split: the children (made once).
  const std::vector<std::unique_ptr<Piece>>& children() const { return children_; }
  // After action() == Dice: the shaded, projected grid (made once); may be null.
  std::shared_ptr<const RasterGrid> grid(const FrameContext& frame, RenderStats& stats);
  // A bucket that visited this piece is done with it.
  void release();
  // This piece and those split from it that still hold a grid or children.
  // Not while buckets are being rendered.
  size_t holding() const;
  // Bucket (i, j), which this piece touches, will not be rendered here: the
  // piece and the children it has made so far are done with it. Under the
  // AbandonedBuckets' mutex, with the bucket marked there.
  void abandon(int i, int j);

 private:
  Piece(const Surface& surface, const UvRect& uv, const Bound3& bound, int eyeSplits)
      : surface_(&surface), uv_(uv), bound_(bound), eyeSplits_(eyeSplits) {}
  void decide(const FrameContext& frame, RenderStats& stats);
  // A procedural's surfaces become its children (as roots of their own).
  void adoptExpansion(const std::vector<std::unique_ptr<Surface>>& surfaces, const FrameContext& frame);
  // Splits at the parameter `fraction` of the way along u (or v).
  void splitInto(bool alongU, float fraction, bool eyeSplit, const FrameContext& frame);
  // Makes `made` (sorted) the children, each waiting for the buckets it
  // touches that are not abandoned.
  void adoptChildren(std::vector<std::unique_ptr<Piece>> made);
  // How much coarser a blurred piece is shaded (1: not at all), from its
  // lattice P (camera space), R (raster) and which of them project.
  float blurShadingFactor(const glm::vec3* P, const glm::vec3* R, const bool* projectable,
                          const FrameContext& frame) const;

  const Surface* surface_;
  UvRect uv_;
  Bound3 bound_;
  int eyeSplits_;
  // Every split above was at a midpoint: the piece's extent along each of its
  // seams is one of the seam's bisection intervals, so a grid diced at
  // Seam::segmentsNeeded() already has a vertex at every bisection point.
  bool dyadic_ = true;
  float edge_ = 1;  // micropolygon edge in pixels (set at the root, inherited)
  // The surface is small on screen: its split seams keep its area
  // (core/render/area_loss.h; set at the root, inherited).
  bool small_ = false;
  // The seams the piece's edges lie on: v = v0, v = v1, u = u0, u = u1.
  std::shared_ptr<const Seam> seams_[4];
  bool needsOuterSeams_ = false;  // a root: decide() makes the surface's outer seams
  OnceFlag decided_;
  Action action_ = Action::Cull;
  int nu_ = 0, nv_ = 0;
  std::vector<std::unique_ptr<Piece>> children_;
  OnceFlag gridMade_;
  std::shared_ptr<const RasterGrid> grid_;
  std::atomic<int> pendingBuckets_{0};
  AbandonedBuckets* abandoned_ = nullptr;  // null: no bucket is abandoned
};

}  // namespace reyes
