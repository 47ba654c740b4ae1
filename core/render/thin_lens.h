#pragma once
// Depth of field (DepthOfField fstop focallength focaldistance) as a thin
// lens of radius focallength / (2 fstop) focused at focaldistance. Seen
// through lens position L (on the unit disk, times the radius), a camera-space
// point at depth z appears where the line from L through it crosses the focal
// plane, seen from the pinhole: its screen position moves by
//   radius * L * (1/focaldistance - 1/z),
// and its raster position by that times the camera's pixels per screen unit.
// Over the lens disk a point therefore spreads over a disk of radius
// |shift(z)| pixels: the thin lens's circle of confusion (the film-plane
// diameter A |z - d| / z * f / (d - f) of aperture A = f / N, divided by the
// image distance d f / (d - f), is A |1/d - 1/z| in screen units).
#include <cmath>

#include <glm/glm.hpp>

#include "core/scene/camera.h"
#include "core/scene/options.h"

namespace reyes {

struct ThinLens {
  bool active = false;  // false: a pinhole (no lens samples)
  float radius = 0;     // camera-space units
  float invFocalDistance = 0;
  glm::vec2 pixelsPerScreen{0};

  ThinLens() = default;
  ThinLens(const Options& o, const Camera& camera) {
    // Orthographic projections have no lens; an infinite f-stop is a pinhole.
    if (!camera.perspective() || !(o.fStop > 0) || !std::isfinite(o.fStop) || !(o.focalLength > 0) ||
        !(o.focalDistance > 0))
      return;
    active = true;
    radius = o.focalLength / (2 * o.fStop);
    invFocalDistance = 1 / o.focalDistance;
    pixelsPerScreen = {camera.xScale(), camera.yScale()};
  }
  // The raster offset of a point at depth z > 0 per unit of lens position.
  glm::vec2 shift(float z) const { return pixelsPerScreen * (radius * (invFocalDistance - 1 / z)); }
  // The circle of confusion's radius in pixels (x and y) over depths
  // [z0, z1], 0 < z0 <= z1: |shift| is largest at one end (monotonic in 1/z).
  glm::vec2 confusion(float z0, float z1) const { return glm::max(glm::abs(shift(z0)), glm::abs(shift(z1))); }
};

}  // namespace reyes
