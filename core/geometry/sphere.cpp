// RiSphere: phi = phimin + v (phimax - phimin), theta = u thetamax,
// P = radius (cos theta cos phi, sin theta cos phi, sin phi).
#include <cmath>
#include <numbers>

#include "core/geometry/quadric.h"

namespace reyes {

namespace {

class Sphere final : public Quadric {
 public:
  Sphere(const PrimitiveSetup& setup, const CameraTransform& xf, double radius, double zmin, double zmax,
         double thetamax)
      : Quadric(setup, xf, thetamax), r_(radius) {
    // The spec: phimin = asin(zmin / r) if zmin > -r, else -90 degrees; likewise phimax.
    auto clampedAsin = [](double x) { return std::asin(std::clamp(x, -1.0, 1.0)); };
    phiMin_ = zmin > -radius ? clampedAsin(zmin / radius) : -std::numbers::pi / 2;
    phiMax_ = zmax < radius ? clampedAsin(zmax / radius) : std::numbers::pi / 2;
    sign_ = signOf(thetaMax()) * signOf(phiMax_ - phiMin_);
  }
  bool empty() const { return r_ == 0 || thetaMax() == 0 || phiMin_ == phiMax_; }

  // A whole sphere: both poles and a full sweep.
  bool closedConvex(float* outsideWinding) const override {
    const bool whole = std::abs(std::abs(thetaMax()) - 2 * std::numbers::pi) < 1e-9 &&
                       phiMin_ == -std::numbers::pi / 2 && phiMax_ == std::numbers::pi / 2;
    if (!whole || transform().projective()) return false;
    // cross(dPdu, dPdv) is sign_ * outward in object space; a mirroring
    // transform reverses it in camera space. Outward and facing the eye winds
    // positively in raster space (y down).
    *outsideWinding = float(sign_ * (transform().determinant() < 0 ? -1.0 : 1.0));
    return true;
  }
  bool eyeOutside(const glm::dvec3& eye) const override {
    const glm::dvec4 object = glm::inverse(transform().matrix()) * glm::dvec4(eye, 1.0);
    return glm::length(glm::dvec3(object) / object.w) > r_ * (1 + 1e-6);
  }

  void evaluateObject(const float* u, const float* v, size_t n, ObjectSample* out) const override {
    const double dphi = phiMax_ - phiMin_, tm = thetaMax();
    for (size_t k = 0; k < n; ++k) {
      double ct, st;
      angle(u[k], ct, st);
      const double phi = phiMin_ + double(v[k]) * dphi;
      const double cp = std::cos(phi), sp = std::sin(phi);
      const glm::dvec3 dir(ct * cp, st * cp, sp);
      out[k].P = r_ * dir;
      out[k].dPdu = glm::dvec3(-st, ct, 0.0) * (tm * r_ * cp);
      out[k].dPdv = glm::dvec3(-ct * sp, -st * sp, cp) * (dphi * r_);
      // cross(dPdu, dPdv) = tm dphi r^2 cos(phi) dir; cos(phi) >= 0.
      out[k].N = sign_ * dir;
    }
  }
  void positionsObject(const float* u, const float* v, size_t n, glm::dvec3* P) const override {
    const double dphi = phiMax_ - phiMin_;
    for (size_t k = 0; k < n; ++k) {
      double ct, st;
      angle(u[k], ct, st);
      const double phi = phiMin_ + double(v[k]) * dphi;
      const double cp = std::cos(phi);
      P[k] = r_ * glm::dvec3(ct * cp, st * cp, std::sin(phi));
    }
  }

 protected:
  Profile profile(double v0, double v1) const override {
    const double a = phiMin_ + v0 * (phiMax_ - phiMin_), b = phiMin_ + v1 * (phiMax_ - phiMin_);
    const double lo = std::min(a, b), hi = std::max(a, b);
    return {cosRange(lo, hi) * r_, {0, 0}, sinRange(lo, hi) * r_};
  }
  // G a + A2 z = r (G cos phi + A2 sin phi): a harmonic in phi.
  Interval sweepRange(double A0, double A1, double A2, double ta, double tb, double v0, double v1) const override {
    const double a = phiMin_ + v0 * (phiMax_ - phiMin_), b = phiMin_ + v1 * (phiMax_ - phiMin_);
    const double lo = std::min(a, b), hi = std::max(a, b);
    // The whole sphere (every longitude, pole to pole), as a scene's spheres
    // are before they split: A . p over a ball of radius r ranges over
    // +- r |A|, exactly, for a tenth of the work of sweeping the profile.
    if (tb - ta >= 2 * std::numbers::pi && lo <= -std::numbers::pi / 2 && hi >= std::numbers::pi / 2) {
      const double reach = std::abs(r_) * std::sqrt(A0 * A0 + A1 * A1 + A2 * A2);
      return {-reach, reach};
    }
    return sweepOfProfile(A0, A1, ta, tb, [&](double G) { return harmonicRange(G, A2, lo, hi) * r_; });
  }

 private:
  double r_, phiMin_, phiMax_, sign_;
};

}  // namespace

void makeSphere(const PrimitiveSetup& setup, double radius, double zmin, double zmax, double thetamax,
                const ParamList& params, SurfaceList& out) {
  checkFiniteArguments(setup, {radius, zmin, zmax, thetamax});
  buildQuadric<Sphere>(setup, params, out, radius, zmin, zmax, thetamax);
}

}  // namespace reyes
