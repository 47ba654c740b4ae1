#include "core/film/film.h"

#include "core/film/imager.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace reyes {

Film::Film(int xResolution, int yResolution, const PixelRect& crop, int bucketCount, bool wantDepth)
    : xres_(xResolution),
      yres_(yResolution),
      crop_(crop),
      bucketCount_(bucketCount),
      wantDepth_(wantDepth),
      arrived_(size_t(std::max(0, bucketCount)), false),
      firstRow_(crop.y0) {}

Film::Film(int xResolution, int yResolution, const BucketLayout& layout, bool wantDepth, float gain, float gamma,
           FilmRows& out)
    : Film(xResolution, yResolution, layout.crop(), layout.count(), wantDepth) {
  out_ = &out;
  gain_ = gain;
  gamma_ = gamma;
  lastBucketOfRow_.assign(size_t(std::max(0, crop_.height())), -1);
  for (int b = 0; b < layout.count(); ++b) {
    const PixelRect t = layout.tileRect(b);
    for (int y = std::max(t.y0, crop_.y0); y < std::min(t.y1, crop_.y1); ++y)
      lastBucketOfRow_[size_t(y - crop_.y0)] = std::max(lastBucketOfRow_[size_t(y - crop_.y0)], b);
  }
}

bool Film::add(Tile tile) {
  std::lock_guard lock(mutex_);
  if (tile.bucket < 0 || tile.bucket >= bucketCount_ || arrived_[size_t(tile.bucket)]) return false;
  const PixelRect& r = tile.rect;
  const size_t pixels = size_t(std::max(0, r.width())) * size_t(std::max(0, r.height()));
  if (r.x0 < crop_.x0 || r.y0 < crop_.y0 || r.x1 > crop_.x1 || r.y1 > crop_.y1 || tile.weight.size() != pixels ||
      tile.weightedColor.size() != pixels * 4)
    return false;
  if (wantDepth_) {
    const PixelRect& b = tile.bucketRect;
    if (b.x0 < crop_.x0 || b.y0 < crop_.y0 || b.x1 > crop_.x1 || b.y1 > crop_.y1 ||
        tile.depth.size() != size_t(std::max(0, b.width())) * size_t(std::max(0, b.height())))
      return false;
  }
  // A streaming Film has sent the rows above firstRow_: a tile reaching them
  // would be a tile of a finished bucket, refused above; this keeps it so.
  if (out_ && (r.y0 < firstRow_ || (wantDepth_ && tile.bucketRect.y0 < firstRow_))) return false;
  arrived_[size_t(tile.bucket)] = true;
  if (tile.bucket != nextBucket_) {
    waiting_.emplace(tile.bucket, std::move(tile));
    return true;
  }
  accumulate(tile);
  ++nextBucket_;
  // Release every waiting tile that is now next in order.
  for (auto it = waiting_.find(nextBucket_); it != waiting_.end(); it = waiting_.find(nextBucket_)) {
    accumulate(it->second);
    waiting_.erase(it);
    ++nextBucket_;
  }
  if (out_) sendCompleteRows();
  return true;
}

Film::Row& Film::row(int y) {
  const size_t width = size_t(crop_.width());
  while (firstRow_ + int(rows_.size()) <= y) {
    Row r;
    r.sum.assign(width * 4, 0.0f);
    r.weight.assign(width, 0.0f);
    if (wantDepth_) r.depth.assign(width, std::numeric_limits<float>::infinity());
    rows_.push_back(std::move(r));
  }
  return rows_[size_t(y - firstRow_)];
}

void Film::accumulate(const Tile& tile) {
  const PixelRect& r = tile.rect;
  for (int y = r.y0; y < r.y1; ++y) {
    Row& dst = row(y);
    for (int x = r.x0; x < r.x1; ++x) {
      const size_t src = size_t(y - r.y0) * size_t(r.width()) + size_t(x - r.x0);
      const size_t p = size_t(x - crop_.x0);
      for (int c = 0; c < 4; ++c) dst.sum[p * 4 + size_t(c)] += tile.weightedColor[src * 4 + size_t(c)];
      dst.weight[p] += tile.weight[src];
    }
  }
  if (wantDepth_) {
    const PixelRect& b = tile.bucketRect;
    for (int y = b.y0; y < b.y1; ++y) {
      Row& dst = row(y);
      for (int x = b.x0; x < b.x1; ++x) {
        const size_t src = size_t(y - b.y0) * size_t(b.width()) + size_t(x - b.x0);
        const size_t p = size_t(x - crop_.x0);
        dst.depth[p] = std::min(dst.depth[p], tile.depth[src]);
      }
    }
  }
}

void Film::resolveRow(const Row& r, int y, float gain, float gamma, float* rgba, float* depth) const {
  const bool identity = gain == 1 && gamma == 1;
  const float invGamma = gamma > 0 ? 1.0f / gamma : 1.0f;
  for (size_t p = 0; p < r.weight.size(); ++p) {
    const float w = r.weight[p];
    const float inv = w != 0 ? 1.0f / w : 0.0f;
    for (int c = 0; c < 4; ++c)
      // + 0: a pixel nothing covers is +0, whatever the sign of its weights
      // (a negative lobe alone makes -0 of it), so buckets nothing reaches
      // may leave their weights out (renderBucket) without changing a bit.
      rgba[p * 4 + size_t(c)] = r.sum[p * 4 + size_t(c)] * inv + 0.0f;
  }
  if (imager_) applyImager(*imager_, crop_.x0, y, int(r.weight.size()), rgba, imagerSink_);
  if (!identity)
    for (size_t p = 0; p < r.weight.size(); ++p)
      for (int c = 0; c < 3; ++c) {
        float& v = rgba[p * 4 + size_t(c)];
        v = v > 0 ? std::pow(gain * v, invGamma) : gain * v;
      }
  if (depth) std::copy(r.depth.begin(), r.depth.end(), depth);
}

void Film::sendCompleteRows() {
  const size_t width = size_t(crop_.width());
  const int first = firstRow_;
  int end = first;
  while (end < crop_.y1 && lastBucketOfRow_[size_t(end - crop_.y0)] < nextBucket_) ++end;
  // Every crop row is reached by some tile, so the complete rows exist. A
  // farm's tiles can complete half the image at once: they go out a few
  // rows at a time through one buffer, which stays in memory (and in the
  // page tables) from one send to the next.
  constexpr int kRowsPerSend = 64;
  for (int y0 = first; y0 < end; y0 += kRowsPerSend) {
    const int y1 = std::min(end, y0 + kRowsPerSend);
    band_.resize(size_t(y1 - y0) * width * 4);
    bandDepth_.resize(wantDepth_ ? size_t(y1 - y0) * width : 0);
    for (int y = y0; y < y1; ++y) {
      const size_t k = size_t(y - y0);
      resolveRow(row(y), y, gain_, gamma_, &band_[k * width * 4], wantDepth_ ? &bandDepth_[k * width] : nullptr);
    }
    rows_.erase(rows_.begin(), rows_.begin() + (y1 - y0));
    firstRow_ = y1;
    out_->rows(y0, y1, band_.data(), wantDepth_ ? bandDepth_.data() : nullptr);
  }
}

bool Film::complete() const {
  std::lock_guard lock(mutex_);
  return nextBucket_ == bucketCount_;
}

int Film::tilesAdded() const {
  std::lock_guard lock(mutex_);
  return int(std::count(arrived_.begin(), arrived_.end(), true));
}

size_t Film::rowsHeld() const {
  std::lock_guard lock(mutex_);
  return rows_.size();
}

FilmImage Film::resolve(float gain, float gamma) const {
  std::lock_guard lock(mutex_);
  FilmImage image;
  image.xResolution = xres_;
  image.yResolution = yres_;
  image.crop = crop_;
  const size_t width = size_t(std::max(0, crop_.width())), height = size_t(std::max(0, crop_.height()));
  image.rgba.assign(width * height * 4, 0.0f);
  if (wantDepth_) image.depth.assign(width * height, std::numeric_limits<float>::infinity());
  for (size_t k = 0; k < rows_.size() && k < height; ++k) {
    const size_t y = size_t(firstRow_ - crop_.y0) + k;
    resolveRow(rows_[k], firstRow_ + int(k), gain, gamma, &image.rgba[y * width * 4], wantDepth_ ? &image.depth[y * width] : nullptr);
  }
  return image;
}

}  // namespace reyes
