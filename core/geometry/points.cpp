// RiPoints: each point is a round disc facing the camera (parallel to the
// image plane, so it projects to a circle under perspective too), of
// diameter "width" (varying, one per point) or "constantwidth", default 1, in
// object space. A disc is a Surface like any other: bound, split, diced to
// the shading rate, with (u, v) over the disc as a square mapped onto it.
// Primitive variables are constant over each disc: the uniform value, or
// the point's own varying / vertex value.
#include <cmath>

#include "core/geometry/primvar_reader.h"
#include "core/util/diagnostics.h"

namespace reyes {

namespace {

class PointDisc final : public Surface {
 public:
  PointDisc(const PrimitiveSetup& setup, const glm::dvec3& centre, double radius)
      : Surface(setup.attributes, setup.loc, setup.request), centre_(centre), radius_(radius) {
    setCameraFromObject(setup.cameraFromObject);
    // The outside faces the eye (-z) whatever the orientation: it lies along
    // +cross(dPdu, dPdv) unless rightHanded(), when along -cross; mirroring x
    // turns the cross product over.
    side_ = rightHanded() ? 1.0 : -1.0;
  }

  void evaluate(const float* u, const float* v, size_t n, SurfaceSamples& out) const override {
    // cross(dPdu, dPdv) points along (0, 0, side) (it vanishes only at the
    // four corners): N is that direction.
    const glm::vec3 normal(0, 0, float(side_));
    for (size_t k = 0; k < n; ++k) {
      glm::dvec2 p, du, dv;
      squareToDisc(u[k], v[k], p, du, dv);
      out.P[k] = glm::vec3(centre_ + radius_ * glm::dvec3(side_ * p.x, p.y, 0));
      out.dPdu[k] = glm::vec3(radius_ * glm::dvec3(side_ * du.x, du.y, 0));
      out.dPdv[k] = glm::vec3(radius_ * glm::dvec3(side_ * dv.x, dv.y, 0));
      if (!out.N.empty()) out.N[k] = normal;
    }
  }
  void evaluatePositions(const float* u, const float* v, size_t n, glm::vec3* P) const override {
    for (size_t k = 0; k < n; ++k) {
      glm::dvec2 p, du, dv;
      squareToDisc(u[k], v[k], p, du, dv);
      P[k] = glm::vec3(centre_ + radius_ * glm::dvec3(side_ * p.x, p.y, 0));
    }
  }
  bool hasAnalyticNormal() const override { return true; }

  // Exact: the piece lies in the disc's square (a piece's own box would be
  // tighter, but pieces of a small disc are rare).
  Bound3 bound(const UvRect& r) const override {
    if (r.u0 == 0 && r.u1 == 1 && r.v0 == 0 && r.v1 == 1) {
      // Widened for the rounding of positions to float.
      const double round = 1e-6 * (std::abs(centre_.x) + std::abs(centre_.y) + std::abs(centre_.z) + radius_);
      const glm::dvec3 e(radius_ + round, radius_ + round, round);
      Bound3 b;
      b.min = glm::vec3(centre_ - e);
      b.max = glm::vec3(centre_ + e);
      if (displacementPad() > 0) b.pad(displacementPad());
      return b;
    }
    return Surface::bound(r);
  }

 private:
  // The unit square onto the unit disc (the elliptical grid mapping): with
  // a = 2u - 1, b = 2v - 1, p = (a sqrt(1 - b^2/2), b sqrt(1 - a^2/2)). Its
  // edges are the circle's four quarters and its corners lie on the circle,
  // so even a disc diced to one micropolygon covers its inscribed square (a
  // polar (angle, radius) parameterisation would collapse to a sliver).
  static void squareToDisc(float u, float v, glm::dvec2& p, glm::dvec2& dPdu, glm::dvec2& dPdv) {
    const double a = 2.0 * u - 1.0, b = 2.0 * v - 1.0;
    const double sa = std::sqrt(1.0 - 0.5 * b * b), sb = std::sqrt(1.0 - 0.5 * a * a);  // both >= 1/sqrt(2)
    p = glm::dvec2(a * sa, b * sb);
    dPdu = 2.0 * glm::dvec2(sa, -0.5 * a * b / sb);
    dPdv = 2.0 * glm::dvec2(-0.5 * a * b / sa, sb);
  }

  glm::dvec3 centre_;
  double radius_;
  double side_ = 1;
};

// The primitive variables of point k: constant over its disc.
void selectPointPrimvars(const PrimitiveData& data, size_t k, Primvars& out) {
  for (const PrimvarArray& a : data.vars) {
    if (a.name == "width" || a.name == "constantwidth") continue;
    Primvar pv;
    pv.name = a.name;
    pv.decl = a.decl;
    pv.components = a.components;
    pv.interp = Primvar::Interp::Constant;
    const size_t c = size_t(a.components);
    const bool perPoint = a.decl.storage != StorageClass::Constant && a.decl.storage != StorageClass::Uniform;
    const size_t first = perPoint ? k * c : 0;
    pv.values.assign(a.values.begin() + ptrdiff_t(first), a.values.begin() + ptrdiff_t(first + c));
    out.vars.push_back(std::move(pv));
  }
}

}  // namespace

size_t positionCount(const PrimitiveSetup& setup, const ParamList& params) {
  for (const char* name : {"P", "Pw"}) {
    if (const Param* p = params.find(name)) return p->elements();
  }
  throw RibError(setup.loc, setup.request, "no \"P\" given");
}

void makePoints(const PrimitiveSetup& setup, const ParamList& params, SurfaceList& out) {
  const size_t n = positionCount(setup, params);
  PrimvarCounts counts;
  counts.uniform = 1;
  counts.varying = counts.vertex = counts.faceVarying = n;
  const PrimitiveData data = readPrimitiveData(setup, params, counts, Positions::Required);
  const PrimvarArray* width = nullptr;
  double constantWidth = 1;
  for (const PrimvarArray& a : data.vars) {
    if (a.name == "width") width = &a;
    if (a.name == "constantwidth") constantWidth = a.values.at(0);
  }
  // Object-space widths to camera space: by the transform's mean stretch (exact for a uniform scale).
  const double scale = std::cbrt(std::abs(data.transform.determinant()));
  out.reserve(out.size() + n);
  for (size_t k = 0; k < n; ++k) {
    const double w = width ? width->values[k] : constantWidth;
    if (!(w > 0) || !std::isfinite(w)) {
      if (w != 0)
        throw RibError(setup.loc, setup.request,
                       "point " + std::to_string(k) + " has width " + std::to_string(w) + " (widths are positive)");
      continue;  // a point of no width has no area
    }
    const glm::dvec4 p = data.P[k];
    if (!(p.w > 0)) continue;  // behind a projective transform's horizon
    auto disc = std::make_unique<PointDisc>(setup, glm::dvec3(p) / p.w, 0.5 * w * scale);
    selectPointPrimvars(data, k, disc->primvars());
    out.push_back(std::move(disc));
  }
}

}  // namespace reyes
