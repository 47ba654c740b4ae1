#pragma once
// A transformation that moves during the shutter: one matrix per time sample
// of the motion block that made it, linear between them.
#include <vector>

#include <glm/glm.hpp>

namespace reyes {

struct MovingTransform {
  std::vector<double> times;  // increasing; empty: the transformation does not move
  std::vector<glm::dmat4> keys;

  bool moving() const { return !times.empty(); }
  // The matrix at time t: `still` when not moving, else linear between the
  // keys and held beyond the first and last.
  glm::dmat4 at(double t, const glm::dmat4& still) const {
    if (!moving()) return still;
    if (t <= times.front()) return keys.front();
    for (size_t k = 1; k < times.size(); ++k)
      if (t <= times[k]) {
        const double f = (t - times[k - 1]) / (times[k] - times[k - 1]);
        return keys[k - 1] * (1 - f) + keys[k] * f;
      }
    return keys.back();
  }
};

}  // namespace reyes
