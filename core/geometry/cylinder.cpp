// RiCylinder: theta = u thetamax, P = (radius cos theta, radius sin theta, zmin + v (zmax - zmin)).
#include <cmath>

#include "core/geometry/quadric.h"

namespace reyes {

namespace {

class Cylinder final : public Quadric {
 public:
  Cylinder(const PrimitiveSetup& setup, const CameraTransform& xf, double radius, double zmin, double zmax,
           double thetamax)
      : Quadric(setup, xf, thetamax),
        r_(radius),
        zmin_(zmin),
        zmax_(zmax),
        sign_(signOf(thetaMax()) * signOf(radius) * signOf(zmax - zmin)) {}
  bool empty() const { return r_ == 0 || thetaMax() == 0 || zmin_ == zmax_; }

  void evaluateObject(const float* u, const float* v, size_t n, ObjectSample* out) const override {
    const double tm = thetaMax(), dz = zmax_ - zmin_;
    for (size_t k = 0; k < n; ++k) {
      double ct, st;
      angle(u[k], ct, st);
      out[k].P = glm::dvec3(r_ * ct, r_ * st, zmin_ + double(v[k]) * dz);
      out[k].dPdu = glm::dvec3(-st, ct, 0.0) * (tm * r_);
      out[k].dPdv = glm::dvec3(0.0, 0.0, dz);
      out[k].N = sign_ * glm::dvec3(ct, st, 0.0);  // cross = tm r dz (cos, sin, 0)
    }
  }
  void positionsObject(const float* u, const float* v, size_t n, glm::dvec3* P) const override {
    const double dz = zmax_ - zmin_;
    for (size_t k = 0; k < n; ++k) {
      double ct, st;
      angle(u[k], ct, st);
      P[k] = glm::dvec3(r_ * ct, r_ * st, zmin_ + double(v[k]) * dz);
    }
  }

 protected:
  Profile profile(double v0, double v1) const override {
    const double dz = zmax_ - zmin_;
    return {{r_, r_}, {0, 0}, Interval::of(zmin_ + v0 * dz, zmin_ + v1 * dz)};
  }
  // G a + A2 z is linear in v.
  Interval sweepRange(double A0, double A1, double A2, double ta, double tb, double v0, double v1) const override {
    const double dz = zmax_ - zmin_;
    return sweepOfProfile(A0, A1, ta, tb, [&](double G) {
      return Interval::of(G * r_ + A2 * (zmin_ + v0 * dz), G * r_ + A2 * (zmin_ + v1 * dz));
    });
  }

 private:
  double r_, zmin_, zmax_, sign_;
};

}  // namespace

void makeCylinder(const PrimitiveSetup& setup, double radius, double zmin, double zmax, double thetamax,
                  const ParamList& params, SurfaceList& out) {
  checkFiniteArguments(setup, {radius, zmin, zmax, thetamax});
  buildQuadric<Cylinder>(setup, params, out, radius, zmin, zmax, thetamax);
}

}  // namespace reyes
