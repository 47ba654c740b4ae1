#pragma once
// The sorted scene: every surface bound, culled and listed in each bucket it
// touches, nearest first. A render server holds one of these per frame and
// renders any bucket of it on request.
#include <atomic>
#include <cstdint>
#include <memory>
#include <vector>

#include "core/render/abandoned_buckets.h"
#include "core/render/frame_context.h"
#include "core/render/piece.h"
#include "core/render/render_stats.h"
#include "core/render/tile.h"
#include "core/scene/scene.h"

namespace reyes {

class PreparedScene {
 public:
  // Keeps a reference to scene.surfaces: the scene must outlive this object.
  // What becomes of each piece (its grid, its children):
  //  - FreedWhenRendered: freed once every bucket it touches has been
  //    rendered, so each bucket may be rendered once;
  //  - FreedWhenRenderedOrAbandoned: the same, and buckets rendered
  //    elsewhere may be abandoned (abandon());
  //  - Kept: nothing is freed and any bucket may be rendered again.
  enum class Pieces { FreedWhenRendered, FreedWhenRenderedOrAbandoned, Kept };
  PreparedScene(const Scene& scene, const FrameContext& frame, RenderStats& stats,
                Pieces pieces = Pieces::FreedWhenRendered);

  const FrameContext& frame() const { return frame_; }
  const std::vector<Piece*>& bucketPieces(int bucket) const { return lists_[size_t(bucket)]; }
  bool keepsPieces() const { return keepPieces_; }
  // No piece is listed in this bucket nor in any bucket whose tile overlaps
  // its tile: every pixel its tile covers resolves to zero.
  bool nothingNear(int bucket) const { return nothingNear_[size_t(bucket)]; }
  // True the first time it is asked for `bucket`: whether this scene may
  // still render it (a render server asked twice for a bucket renders the
  // second time from a scene that keeps its pieces).
  bool claim(int bucket) const { return !claimed_[size_t(bucket)].exchange(true); }
  // Bucket `bucket` will not be rendered here (another process rendered
  // it): the pieces it touches stop waiting for it, and those it was the
  // last for are freed. False, and nothing done, when the bucket is not in
  // the frame, was claimed already, or the scene was not made
  // FreedWhenRenderedOrAbandoned.
  bool abandon(int bucket) const;
  // Whether abandon(bucket) has been done.
  bool abandoned(int bucket) const;
  // Pieces still holding a grid or children: none once every bucket has
  // been rendered or abandoned. Not while buckets are being rendered.
  size_t piecesHolding() const;

 private:
  void findBucketsWithNothingNear();

  const FrameContext& frame_;
  bool keepPieces_;
  std::unique_ptr<AbandonedBuckets> abandoned_;  // null unless FreedWhenRenderedOrAbandoned
  std::vector<std::unique_ptr<Piece>> roots_;
  std::vector<std::vector<Piece*>> lists_;
  std::vector<uint8_t> nothingNear_;
  std::unique_ptr<std::atomic<bool>[]> claimed_;
};

// Renders one bucket of a prepared scene into its Tile: a pure function of the
// scene, the frame and the bucket index. A bucket no piece reaches gets the
// filter's weights alone (BucketHider::emptyTile), and not even those when
// nothingNear(): its pixels resolve to zero with or without them, and no
// neighbour's pixel needs them. The image is the one
// renderBucketThroughTheHider() gives, bit for bit.
Tile renderBucket(const PreparedScene& scene, int bucket, RenderStats& stats);
// Every bucket through the hider, empty or not (what renderBucket is tested against).
Tile renderBucketThroughTheHider(const PreparedScene& scene, int bucket, RenderStats& stats);

}  // namespace reyes
