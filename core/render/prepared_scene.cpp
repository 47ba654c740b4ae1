#include "core/render/prepared_scene.h"

#include <algorithm>

#include "core/render/hider.h"

namespace reyes {

PreparedScene::PreparedScene(const Scene& scene, const FrameContext& frame, RenderStats& stats, Pieces pieces)
    : frame_(frame),
      keepPieces_(pieces == Pieces::Kept),
      abandoned_(pieces == Pieces::FreedWhenRenderedOrAbandoned
                     ? std::make_unique<AbandonedBuckets>(frame.layout.columns(), frame.layout.rows())
                     : nullptr),
      lists_(size_t(frame.layout.count())),
      claimed_(new std::atomic<bool>[size_t(frame.layout.count())]()) {
  stats.primitives += scene.surfaces.size();
  roots_.reserve(scene.surfaces.size());
  for (const auto& surface : scene.surfaces) {
    auto piece = Piece::makeRoot(*surface, frame);
    if (!piece) {
      stats.culled++;
      continue;
    }
    piece->allowAbandoning(abandoned_.get());
    roots_.push_back(std::move(piece));
  }
  // Nearest first; ties keep scene order so every process sorts alike. One
  // sort of all the pieces leaves every bucket's list sorted as it is filled.
  std::vector<Piece*> sorted;
  sorted.reserve(roots_.size());
  for (const auto& piece : roots_) sorted.push_back(piece.get());
  std::stable_sort(sorted.begin(), sorted.end(), [](const Piece* a, const Piece* b) { return a->zMin() < b->zMin(); });
  auto forEachBucket = [&](const Piece& piece, auto&& f) {
    for (int j = piece.bucketJ0; j <= piece.bucketJ1; ++j)
      for (int i = piece.bucketI0; i <= piece.bucketI1; ++i) f(size_t(j * frame.layout.columns() + i));
  };
  std::vector<size_t> counts(lists_.size());
  for (const Piece* piece : sorted) forEachBucket(*piece, [&](size_t b) { ++counts[b]; });
  for (size_t b = 0; b < lists_.size(); ++b) lists_[b].reserve(counts[b]);
  for (Piece* piece : sorted) forEachBucket(*piece, [&](size_t b) { lists_[b].push_back(piece); });
  findBucketsWithNothingNear();
}

bool PreparedScene::abandon(int bucket) const {
  if (!abandoned_ || bucket < 0 || bucket >= frame_.layout.count() || !claim(bucket)) return false;
  const int i = bucket % frame_.layout.columns(), j = bucket / frame_.layout.columns();
  std::lock_guard lock(abandoned_->mutex());
  abandoned_->mark(bucket);
  for (Piece* piece : lists_[size_t(bucket)]) piece->abandon(i, j);
  return true;
}

bool PreparedScene::abandoned(int bucket) const {
  if (!abandoned_ || bucket < 0 || bucket >= frame_.layout.count()) return false;
  std::lock_guard lock(abandoned_->mutex());
  return abandoned_->marked(bucket);
}

size_t PreparedScene::piecesHolding() const {
  size_t n = 0;
  for (const auto& root : roots_) n += root->holding();
  return n;
}

void PreparedScene::findBucketsWithNothingNear() {
  // Two tiles overlap when their buckets are less than a bucket and both
  // margins apart: within reachI columns and reachJ rows of each other.
  const BucketLayout& layout = frame_.layout;
  const int columns = layout.columns(), rows = layout.rows();
  const int reachI = 2 * layout.marginX() / layout.bucketWidth() + 1;
  const int reachJ = 2 * layout.marginY() / layout.bucketHeight() + 1;
  // Summed-area table of the buckets that list a piece.
  std::vector<int> sum(size_t(columns + 1) * size_t(rows + 1), 0);
  auto at = [&](int i, int j) -> int& { return sum[size_t(j) * size_t(columns + 1) + size_t(i)]; };
  for (int j = 0; j < rows; ++j)
    for (int i = 0; i < columns; ++i)
      at(i + 1, j + 1) = at(i, j + 1) + at(i + 1, j) - at(i, j) + (lists_[size_t(j * columns + i)].empty() ? 0 : 1);
  nothingNear_.assign(lists_.size(), 0);
  for (int j = 0; j < rows; ++j)
    for (int i = 0; i < columns; ++i) {
      const int i0 = std::max(0, i - reachI), i1 = std::min(columns, i + reachI + 1);
      const int j0 = std::max(0, j - reachJ), j1 = std::min(rows, j + reachJ + 1);
      nothingNear_[size_t(j * columns + i)] = at(i1, j1) - at(i0, j1) - at(i1, j0) + at(i0, j0) == 0;
    }
}

namespace {

void visit(Piece& piece, int i, int j, BucketHider& hider, const FrameContext& frame, bool release,
           RenderStats& stats) {
  if (hider.occluded(piece.rasterMinX, piece.rasterMinY, piece.rasterMaxX, piece.rasterMaxY, piece.zMin()) ||
      (piece.sweeps && hider.occludedThroughShutter(piece.openRaster, piece.closeRaster, piece.zMin()))) {
    stats.occlusionCulled++;
  } else {
    switch (piece.action(frame, stats)) {
      case Piece::Action::Cull:
        break;
      case Piece::Action::Split:
        for (const auto& child : piece.children())
          if (child->touchesBucket(i, j)) visit(*child, i, j, hider, frame, release, stats);
        break;
      case Piece::Action::Dice:
        if (auto grid = piece.grid(frame, stats)) hider.rasterize(*grid, stats);
        break;
    }
  }
  if (release) piece.release();
}

}  // namespace

Tile renderBucket(const PreparedScene& scene, int bucket, RenderStats& stats) {
  if (!scene.bucketPieces(bucket).empty()) return renderBucketThroughTheHider(scene, bucket, stats);
  stats.buckets++;
  return scene.nothingNear(bucket) ? BucketHider::blankTile(scene.frame(), bucket, stats)
                                   : BucketHider::emptyTile(scene.frame(), bucket, stats);
}

Tile renderBucketThroughTheHider(const PreparedScene& scene, int bucket, RenderStats& stats) {
  const FrameContext& frame = scene.frame();
  const int i = bucket % frame.layout.columns(), j = bucket / frame.layout.columns();
  BucketHider hider(frame, bucket);
  for (Piece* piece : scene.bucketPieces(bucket)) visit(*piece, i, j, hider, frame, !scene.keepsPieces(), stats);
  stats.buckets++;
  return hider.finish(stats);
}

}  // namespace reyes
