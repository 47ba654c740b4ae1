// RiPoints: each point is a round disc facing the camera (parallel to the
// image plane, so it projects to a circle under perspective too), of
// diameter "width" (varying, one per point) or "constantwidth", default 1, in
// object space. A disc is a Surface like any other: bound, split, diced to
// the shading rate. u sweeps the angle, v runs from the rim (0) to the centre
// (1), as on a Disk. Primitive variables are constant over each disc: the
// uniform value, or the point's own varying / vertex value.
#include <cmath>
#include <numbers>

#include "core/geometry/primvar_reader.h"
#include "core/util/diagnostics.h"

namespace reyes {

namespace {

class PointDisc final : public Surface {
 public:
  PointDisc(const PrimitiveSetup& setup, const glm::dvec3& centre, double radius)
      : Surface(setup.attributes, setup.loc, setup.request), centre_(centre), radius_(radius) {
    setCameraFromObject(setup.cameraFromObject);
    // The outside faces the eye (-z) whatever the orientation: along
    // +cross(dPdu, dPdv) unless rightHanded(), when along -cross.
    turn_ = rightHanded() ? 2 * std::numbers::pi : -2 * std::numbers::pi;
  }

  void evaluate(const float* u, const float* v, size_t n, SurfaceSamples& out) const override {
    // cross(dPdu, dPdv) = turn r^2 (1-v) (0, 0, 1): N is its direction.
    const glm::vec3 normal(0, 0, turn_ > 0 ? 1.0f : -1.0f);
    for (size_t k = 0; k < n; ++k) {
      double c, s;
      angle(u[k], c, s);
      const double rho = radius_ * (1.0 - double(v[k]));
      out.P[k] = glm::vec3(centre_ + glm::dvec3(rho * c, rho * s, 0));
      out.dPdu[k] = glm::vec3(glm::dvec3(-s, c, 0) * (turn_ * rho));
      out.dPdv[k] = glm::vec3(glm::dvec3(-c, -s, 0) * radius_);
      if (!out.N.empty()) out.N[k] = normal;
    }
  }
  void evaluatePositions(const float* u, const float* v, size_t n, glm::vec3* P) const override {
    for (size_t k = 0; k < n; ++k) {
      double c, s;
      angle(u[k], c, s);
      const double rho = radius_ * (1.0 - double(v[k]));
      P[k] = glm::vec3(centre_ + glm::dvec3(rho * c, rho * s, 0));
    }
  }
  bool hasAnalyticNormal() const override { return true; }

  // Exact: the piece lies in the disc's square (a piece's own box would be
  // tighter, but the square costs no trigonometry and pieces of a small disc
  // are rare).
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
  // theta = turn u: u == 0 and u == 1 give cos 1, sin 0 exactly, closing the rim.
  void angle(float u, double& c, double& s) const {
    if (u == 0.0f || u == 1.0f) {
      c = 1, s = 0;
      return;
    }
    c = std::cos(turn_ * double(u));
    s = std::sin(turn_ * double(u));
  }

  glm::dvec3 centre_;
  double radius_;
  double turn_ = 0;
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
