#pragma once
// Level of detail: how much of a primitive a frame draws. Its detail is the
// raster area of its Detail bound times RelativeDetail; its DetailRange turns
// that into an importance. A primitive of importance 0 is culled before it is
// diced; one in a transition is dissolved by the hider sample by sample
// (RasterGrid::keeps), so two levels whose transitions meet cover each
// sample exactly once.
#include <array>

#include <glm/glm.hpp>

#include "core/scene/attributes.h"
#include "core/scene/camera.h"

namespace reyes {

struct DetailLevel {
  float importance = 1;   // the share of each pixel's samples it keeps
  bool fadingIn = false;  // in its lower transition: the finer of two levels
};

// 0 outside [minVisible, maxVisible], 1 between the transitions, linear in
// each transition.
DetailLevel detailLevel(double detail, const std::array<float, 4>& range);

// The area in pixels of the raster rectangle holding the camera-space points;
// infinite when one of them is not in front of a perspective camera.
double rasterArea(const Camera& camera, const std::array<glm::vec3, 8>& corners);

// The primitive's level in this frame: importance 1 without a DetailRange.
DetailLevel detailLevel(const Attributes& attributes, const Camera& camera, float relativeDetail);

}  // namespace reyes
