#pragma once
// A bicubic patch with any pair of bases. The 16 object-space control points
// (homogeneous for "Pw") are combined with the bases into power-form
// coefficients, P(u,v) = sum_ab u^(3-a) v^(3-b) C_ab, and the coefficients are
// taken to camera space in double precision once, so evaluation is exactly
// "evaluate in object space, then transform" for every basis (Hermite's
// tangent rows included) and stays exact far from the origin.
#include <array>

#include "core/scene/basis.h"
#include "core/geometry/camera_transform.h"
#include "core/geometry/primitives.h"
#include "core/geometry/surface.h"

namespace reyes {

class BicubicPatch final : public Surface {
 public:
  // controlPoints[j * 4 + i]: i along u, j along v.
  BicubicPatch(const PrimitiveSetup& setup, const CameraTransform& xf,
               const std::array<glm::dvec4, 16>& objectControlPoints, const Basis& uBasis, const Basis& vBasis);

  void evaluate(const float* u, const float* v, size_t n, SurfaceSamples& out) const override;
  void evaluatePositions(const float* u, const float* v, size_t n, glm::vec3* P) const override;
  // The hull of the piece's Bezier control points (exact), or the sampled
  // bound when a rational weight is not positive.
  Bound3 bound(const UvRect& r) const override;

  // The piece's Bezier control points in camera space (homogeneous), index j * 4 + i.
  std::array<glm::dvec4, 16> bezierControlPoints(const UvRect& r) const;
  bool rational() const { return rational_; }

 private:
  std::array<glm::dvec4, 16> C_;  // camera-space power coefficients, index b * 4 + a
  bool rational_ = false;
};

}  // namespace reyes
