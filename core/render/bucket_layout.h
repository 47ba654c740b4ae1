#pragma once
// How the crop rectangle is cut into buckets, numbered in scan order.
#include <algorithm>
#include <cmath>

#include "core/scene/camera.h"

namespace reyes {

class BucketLayout {
 public:
  BucketLayout(const PixelRect& crop, int bucketWidth, int bucketHeight, int marginX, int marginY)
      : crop_(crop),
        bw_(std::max(1, bucketWidth)),
        bh_(std::max(1, bucketHeight)),
        mx_(marginX),
        my_(marginY),
        nx_(crop.empty() ? 0 : (crop.width() + bw_ - 1) / bw_),
        ny_(crop.empty() ? 0 : (crop.height() + bh_ - 1) / bh_) {}

  int count() const { return nx_ * ny_; }
  int columns() const { return nx_; }
  int rows() const { return ny_; }
  int bucketWidth() const { return bw_; }
  int bucketHeight() const { return bh_; }
  const PixelRect& crop() const { return crop_; }
  int marginX() const { return mx_; }  // the filter's reach beyond a bucket
  int marginY() const { return my_; }

  PixelRect bucketRect(int index) const {
    const int i = index % nx_, j = index / nx_;
    PixelRect r{crop_.x0 + i * bw_, crop_.y0 + j * bh_, 0, 0};
    r.x1 = std::min(r.x0 + bw_, crop_.x1);
    r.y1 = std::min(r.y0 + bh_, crop_.y1);
    return r;
  }
  // The bucket's pixels grown by the filter margin, clipped to the crop.
  PixelRect tileRect(int index) const {
    PixelRect r = bucketRect(index);
    return PixelRect{r.x0 - mx_, r.y0 - my_, r.x1 + mx_, r.y1 + my_}.intersect(crop_);
  }

  // Buckets (inclusive column and row ranges) whose sample area [x0, x1) x
  // [y0, y1) meets the raster rectangle [minX, maxX] x [minY, maxY]. Returns
  // false when none does. The one definition both of bucket membership and of
  // the count of buckets that will visit a primitive.
  bool range(float minX, float minY, float maxX, float maxY, int* i0, int* j0, int* i1, int* j1) const {
    if (count() == 0 || !(maxX >= float(crop_.x0)) || !(minX < float(crop_.x1)) || !(maxY >= float(crop_.y0)) ||
        !(minY < float(crop_.y1)))
      return false;
    *i0 = std::clamp(int(std::floor((std::max(minX, float(crop_.x0)) - float(crop_.x0)) / float(bw_))), 0, nx_ - 1);
    *i1 = std::clamp(int(std::floor((std::min(maxX, float(crop_.x1)) - float(crop_.x0)) / float(bw_))), 0, nx_ - 1);
    *j0 = std::clamp(int(std::floor((std::max(minY, float(crop_.y0)) - float(crop_.y0)) / float(bh_))), 0, ny_ - 1);
    *j1 = std::clamp(int(std::floor((std::min(maxY, float(crop_.y1)) - float(crop_.y0)) / float(bh_))), 0, ny_ - 1);
    return true;
  }

 private:
  PixelRect crop_;
  int bw_, bh_, mx_, my_, nx_, ny_;
};

}  // namespace reyes
