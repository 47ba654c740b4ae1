#pragma once
// The geometry of environment maps.
//
// Latitude-longitude maps are z up, as OpenImageIO reads them with
// "latlong_up" "z": s = atan2(y, x) / 2pi + 1/2, t = 1/2 - asin(z) / pi
// (t = 0 is the top row, +z).
//
// Cube faces (MakeCubeFaceEnvironment px nx py ny pz nz) are what a
// RenderMan camera at the origin sees looking along each axis, with the
// field of view the request names (90 degrees tiles the sphere exactly):
//   face  looks along  up   right (left-handed: up x forward)
//   px    +x           +y   -z
//   nx    -x           +y   +z
//   py    +y           -z   +x
//   ny    -y           +z   +x
//   pz    +z           +y   +x
//   nz    -z           +y   -x
// A face's image has u to the right and v down, both in [0, 1].
#include <cmath>

#include <glm/glm.hpp>

namespace reyes {

inline glm::dvec3 latLongDirection(double s, double t) {
  const double phi = (s - 0.5) * 2.0 * M_PI, theta = (0.5 - t) * M_PI;
  return {std::cos(theta) * std::cos(phi), std::cos(theta) * std::sin(phi), std::sin(theta)};
}

struct CubeFaceAxes {
  glm::dvec3 forward, up, right;
};

inline CubeFaceAxes cubeFaceAxes(int face) {
  switch (face) {
    case 0: return {{1, 0, 0}, {0, 1, 0}, {0, 0, -1}};
    case 1: return {{-1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    case 2: return {{0, 1, 0}, {0, 0, -1}, {1, 0, 0}};
    case 3: return {{0, -1, 0}, {0, 0, 1}, {1, 0, 0}};
    case 4: return {{0, 0, 1}, {0, 1, 0}, {1, 0, 0}};
    default: return {{0, 0, -1}, {0, 1, 0}, {-1, 0, 0}};
  }
}

struct CubeFacePoint {
  int face;
  double u, v;
};

// The face a direction meets (the one it points most along) and where;
// `halfAngle` is tan(fov / 2).
inline CubeFacePoint cubeFaceOf(const glm::dvec3& d, double halfAngle) {
  const glm::dvec3 a = glm::abs(d);
  int face;
  if (a.x >= a.y && a.x >= a.z) face = d.x > 0 ? 0 : 1;
  else if (a.y >= a.z) face = d.y > 0 ? 2 : 3;
  else face = d.z > 0 ? 4 : 5;
  const CubeFaceAxes axes = cubeFaceAxes(face);
  const double z = glm::dot(d, axes.forward);
  const double x = glm::dot(d, axes.right) / (z * halfAngle), y = glm::dot(d, axes.up) / (z * halfAngle);
  return {face, 0.5 * (x + 1.0), 0.5 * (1.0 - y)};
}

}  // namespace reyes
