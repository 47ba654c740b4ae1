#pragma once
// What rendering one bucket produces: weighted sums over the bucket's pixels
// grown by the filter radius (samples near a bucket's edge reach pixels of its
// neighbours), not finished pixels. The Film adds tiles in bucket order.
#include "core/scene/camera.h"
#include "core/util/default_init_allocator.h"

namespace reyes {

struct Tile {
  int bucket = -1;
  PixelRect rect;        // pixels covered: the bucket grown by the filter margin, clipped to the crop
  PixelRect bucketRect;  // the bucket's own pixels (where its samples lie)
  // Per pixel of rect, row-major: sum of w * (r, g, b, a) and sum of w.
  // (Grown without zeroing: each is written in full where it is made.)
  UninitializedVector<float> weightedColor;  // 4 floats per pixel
  UninitializedVector<float> weight;         // 1 float per pixel
  // Per pixel of bucketRect: the nearest depth seen by its samples (only when
  // a display asks for z; empty otherwise).
  UninitializedVector<float> depth;
};

}  // namespace reyes
