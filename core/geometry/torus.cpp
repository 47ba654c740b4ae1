// RiTorus: theta = u thetamax, phi = phimin + v (phimax - phimin),
// r = minor cos phi, z = minor sin phi, P = ((major + r) cos theta, (major + r) sin theta, z).
#include <cmath>
#include <numbers>

#include "core/geometry/quadric.h"

namespace reyes {

namespace {

class Torus final : public Quadric {
 public:
  Torus(const PrimitiveSetup& setup, const CameraTransform& xf, double major, double minor, double phimin,
        double phimax, double thetamax)
      : Quadric(setup, xf, thetamax),
        R_(major),
        r_(minor),
        phiMin_(std::clamp(phimin, -360.0, 360.0) * std::numbers::pi / 180.0),
        phiMax_(std::clamp(phimax, -360.0, 360.0) * std::numbers::pi / 180.0) {}
  bool empty() const { return r_ == 0 || thetaMax() == 0 || phiMin_ == phiMax_; }

  void evaluateObject(const float* u, const float* v, size_t n, ObjectSample* out) const override {
    const double tm = thetaMax(), dphi = phiMax_ - phiMin_;
    const double base = signOf(tm) * signOf(dphi) * signOf(r_);
    for (size_t k = 0; k < n; ++k) {
      double ct, st;
      angle(u[k], ct, st);
      const double vv = double(v[k]);
      const double phi = phiMin_ + vv * dphi;
      const double cp = std::cos(phi), sp = std::sin(phi);
      const double rho = R_ + r_ * cp;
      out[k].P = glm::dvec3(rho * ct, rho * st, r_ * sp);
      out[k].dPdu = glm::dvec3(-st, ct, 0.0) * (tm * rho);
      out[k].dPdv = glm::dvec3(-sp * ct, -sp * st, cp) * (dphi * r_);
      // cross = tm dphi r (R + r cos phi) (cos phi cos theta, cos phi sin theta, sin phi).
      double side = rho;
      if (side == 0.0) side = R_ + r_ * std::cos(phiMin_ + (vv < 0.5 ? vv + 1e-6 : vv - 1e-6) * dphi);
      out[k].N = (base * signOf(side)) * glm::dvec3(cp * ct, cp * st, sp);
    }
  }
  void positionsObject(const float* u, const float* v, size_t n, glm::dvec3* P) const override {
    const double dphi = phiMax_ - phiMin_;
    for (size_t k = 0; k < n; ++k) {
      double ct, st;
      angle(u[k], ct, st);
      const double phi = phiMin_ + double(v[k]) * dphi;
      const double rho = R_ + r_ * std::cos(phi);
      P[k] = glm::dvec3(rho * ct, rho * st, r_ * std::sin(phi));
    }
  }

 protected:
  Profile profile(double v0, double v1) const override {
    const double a = phiMin_ + v0 * (phiMax_ - phiMin_), b = phiMin_ + v1 * (phiMax_ - phiMin_);
    const double lo = std::min(a, b), hi = std::max(a, b);
    return {cosRange(lo, hi) * r_ + Interval{R_, R_}, {0, 0}, sinRange(lo, hi) * r_};
  }
  // G a + A2 z = G R + r (G cos phi + A2 sin phi).
  Interval sweepRange(double A0, double A1, double A2, double ta, double tb, double v0, double v1) const override {
    const double a = phiMin_ + v0 * (phiMax_ - phiMin_), b = phiMin_ + v1 * (phiMax_ - phiMin_);
    const double lo = std::min(a, b), hi = std::max(a, b);
    return sweepOfProfile(A0, A1, ta, tb, [&](double G) {
      const double c = G * R_;
      return harmonicRange(G, A2, lo, hi) * r_ + Interval{c, c};
    });
  }

 private:
  double R_, r_, phiMin_, phiMax_;
};

}  // namespace

void makeTorus(const PrimitiveSetup& setup, double majorRadius, double minorRadius, double phimin, double phimax,
               double thetamax, const ParamList& params, SurfaceList& out) {
  checkFiniteArguments(setup, {majorRadius, minorRadius, phimin, phimax, thetamax});
  buildQuadric<Torus>(setup, params, out, majorRadius, minorRadius, phimin, phimax, thetamax);
}

}  // namespace reyes
