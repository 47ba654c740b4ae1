#pragma once
// What assembling a frame's tiles needs, and rendering them too: the camera,
// the filter, the bucket layout (tiles overlap by the filter's reach), and
// whether depth is kept. The farm's dispatcher needs no more than this; a
// FrameContext adds what sampling needs.
#include "core/render/bucket_layout.h"
#include "core/render/filter.h"
#include "core/scene/camera.h"
#include "core/scene/options.h"

namespace reyes {

struct FrameLayout {
  explicit FrameLayout(const Options& options);

  Camera camera;
  PixelFilter filter;
  BucketLayout layout;
  bool wantDepth = false;  // a display asks for z
};

}  // namespace reyes
