#pragma once
// A moving primitive: the same surface at several time samples (MotionBegin
// around its transformation or around the primitive itself), linear between
// them. Every key has the first key's parametrisation, so a piece (u, v) of
// the first is the same piece of every key. The first key is the Surface that
// holds this; the renderer dices and shades only it and moves its vertices by
// the others.
#include <memory>
#include <vector>

#include "core/geometry/bound.h"
#include "core/geometry/surface.h"

namespace reyes {

struct SurfaceMotion {
  std::vector<float> times;                    // increasing RIB times, one per key
  std::vector<std::unique_ptr<Surface>> later;  // the surface at times[1], times[2], ...
};

// The camera-space bound of piece r over the whole motion: linear motion
// between keys stays inside the union of the keys' bounds.
inline Bound3 motionBound(const Surface& surface, const UvRect& r) {
  Bound3 b = surface.bound(r);
  if (const SurfaceMotion* m = surface.motion())
    for (const auto& key : m->later) b.extend(key->bound(r));
  return b;
}

}  // namespace reyes
