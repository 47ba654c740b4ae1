#pragma once
// A moving primitive: the same surface at several time samples (MotionBegin
// around its transformation or around the primitive itself), linear between
// them. Every key has the first key's parametrisation, so a piece (u, v) of
// the first is the same piece of every key. The first key is the Surface that
// holds this; the renderer dices and shades only it and moves its vertices by
// the others.
#include <memory>
#include <vector>

#include "core/geometry/surface.h"

namespace reyes {

struct SurfaceMotion {
  std::vector<float> times;                    // increasing RIB times, one per key
  std::vector<std::unique_ptr<Surface>> later;  // the surface at times[1], times[2], ...
};

}  // namespace reyes
