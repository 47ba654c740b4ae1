#include "core/render/detail_level.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace reyes {

DetailLevel detailLevel(double detail, const std::array<float, 4>& r) {
  const double minVisible = r[0], lower = r[1], upper = r[2], maxVisible = r[3];
  if (!(detail >= minVisible) || detail > maxVisible) return {0, false};
  if (detail < lower) return {float((detail - minVisible) / (lower - minVisible)), true};
  if (detail > upper) return {float((maxVisible - detail) / (maxVisible - upper)), false};
  return {1, false};
}

double rasterArea(const Camera& camera, const std::array<glm::vec3, 8>& corners) {
  double x0 = std::numeric_limits<double>::infinity(), y0 = x0, x1 = -x0, y1 = -x0;
  for (const glm::vec3& p : corners) {
    // A bound reaching the eye plane fills the view, as near as it gets.
    if (camera.perspective() && !(p.z > 1e-6f)) return std::numeric_limits<double>::infinity();
    const glm::vec3 q = camera.rasterFromCamera(p);
    x0 = std::min(x0, double(q.x)), x1 = std::max(x1, double(q.x));
    y0 = std::min(y0, double(q.y)), y1 = std::max(y1, double(q.y));
  }
  return (x1 - x0) * (y1 - y0);
}

DetailLevel detailLevel(const Attributes& a, const Camera& camera, float relativeDetail) {
  if (!a.hasDetailRange || !a.hasDetail) return {};
  return detailLevel(rasterArea(camera, a.detailCorners) * double(relativeDetail), a.detailRange);
}

}  // namespace reyes
