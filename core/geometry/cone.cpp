// RiCone: theta = u thetamax, P = (radius (1-v) cos theta, radius (1-v) sin theta, v height).
#include <cmath>

#include "core/geometry/quadric.h"

namespace reyes {

namespace {

class Cone final : public Quadric {
 public:
  Cone(const PrimitiveSetup& setup, const CameraTransform& xf, double height, double radius, double thetamax)
      : Quadric(setup, xf, thetamax), h_(height), r_(radius), sign_(signOf(thetaMax()) * signOf(radius)) {}
  bool empty() const { return r_ == 0 || thetaMax() == 0; }

  void evaluateObject(const float* u, const float* v, size_t n, ObjectSample* out) const override {
    const double tm = thetaMax();
    for (size_t k = 0; k < n; ++k) {
      double ct, st;
      angle(u[k], ct, st);
      const double rho = r_ * (1.0 - double(v[k]));
      out[k].P = glm::dvec3(rho * ct, rho * st, double(v[k]) * h_);
      out[k].dPdu = glm::dvec3(-st, ct, 0.0) * (tm * rho);
      out[k].dPdv = glm::dvec3(-r_ * ct, -r_ * st, h_);
      // cross = tm r (1-v) (h cos, h sin, r): well defined at the apex (v = 1).
      out[k].N = sign_ * glm::normalize(glm::dvec3(h_ * ct, h_ * st, r_));
    }
  }
  void positionsObject(const float* u, const float* v, size_t n, glm::dvec3* P) const override {
    for (size_t k = 0; k < n; ++k) {
      double ct, st;
      angle(u[k], ct, st);
      const double rho = r_ * (1.0 - double(v[k]));
      P[k] = glm::dvec3(rho * ct, rho * st, double(v[k]) * h_);
    }
  }

 protected:
  Profile profile(double v0, double v1) const override {
    return {Interval::of(r_ * (1 - v0), r_ * (1 - v1)), {0, 0}, Interval::of(v0 * h_, v1 * h_)};
  }
  // G a + A2 z is linear in v.
  Interval sweepRange(double A0, double A1, double A2, double ta, double tb, double v0, double v1) const override {
    return sweepOfProfile(A0, A1, ta, tb, [&](double G) {
      return Interval::of(G * (r_ * (1 - v0)) + A2 * (v0 * h_), G * (r_ * (1 - v1)) + A2 * (v1 * h_));
    });
  }

 private:
  double h_, r_, sign_;
};

}  // namespace

void makeCone(const PrimitiveSetup& setup, double height, double radius, double thetamax, const ParamList& params,
              SurfaceList& out) {
  checkFiniteArguments(setup, {height, radius, thetamax});
  buildQuadric<Cone>(setup, params, out, height, radius, thetamax);
}

}  // namespace reyes
