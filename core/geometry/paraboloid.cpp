// RiParaboloid: theta = u thetamax, z = zmin + v (zmax - zmin), r = rmax sqrt(z / zmax),
// P = (r cos theta, r sin theta, z).
#include <cmath>

#include "core/geometry/quadric.h"

namespace reyes {

namespace {

// Below this sqrt(z / zmax) the radial derivative (infinite at the apex) is clamped.
constexpr double kMinRoot = 1e-4;

class Paraboloid final : public Quadric {
 public:
  Paraboloid(const PrimitiveSetup& setup, const CameraTransform& xf, double rmax, double zmin, double zmax,
             double thetamax)
      : Quadric(setup, xf, thetamax),
        rmax_(rmax),
        zmin_(zmin),
        zmax_(zmax),
        sign_(signOf(thetaMax()) * signOf(zmax - zmin) * signOf(rmax)) {}
  bool empty() const { return rmax_ == 0 || zmax_ == 0 || thetaMax() == 0 || zmin_ == zmax_; }

  double root(double z) const { return std::sqrt(std::max(z / zmax_, 0.0)); }

  void evaluateObject(const float* u, const float* v, size_t n, ObjectSample* out) const override {
    const double tm = thetaMax(), dz = zmax_ - zmin_;
    for (size_t k = 0; k < n; ++k) {
      double ct, st;
      angle(u[k], ct, st);
      const double z = zmin_ + double(v[k]) * dz;
      const double sq = root(z), rho = rmax_ * sq;
      const double drho = rmax_ / (2.0 * zmax_ * std::max(sq, kMinRoot));
      out[k].P = glm::dvec3(rho * ct, rho * st, z);
      out[k].dPdu = glm::dvec3(-st, ct, 0.0) * (tm * rho);
      out[k].dPdv = glm::dvec3(drho * ct, drho * st, 1.0) * dz;
      // cross = tm dz rmax (sq cos, sq sin, -rmax / (2 zmax)): finite at the apex.
      out[k].N = sign_ * glm::normalize(glm::dvec3(sq * ct, sq * st, -rmax_ / (2.0 * zmax_)));
    }
  }
  void positionsObject(const float* u, const float* v, size_t n, glm::dvec3* P) const override {
    const double dz = zmax_ - zmin_;
    for (size_t k = 0; k < n; ++k) {
      double ct, st;
      angle(u[k], ct, st);
      const double z = zmin_ + double(v[k]) * dz;
      const double rho = rmax_ * root(z);
      P[k] = glm::dvec3(rho * ct, rho * st, z);
    }
  }

 protected:
  Profile profile(double v0, double v1) const override {
    const double dz = zmax_ - zmin_;
    const double za = zmin_ + v0 * dz, zb = zmin_ + v1 * dz;
    Interval a = Interval::of(rmax_ * root(za), rmax_ * root(zb));
    if ((za / zmax_ < 0) != (zb / zmax_ < 0)) a = Interval::of(std::min(a.lo, 0.0), std::max(a.hi, 0.0));
    return {a, {0, 0}, Interval::of(za, zb)};
  }
  // f(z) = G rmax sqrt(z / zmax) + A2 z: with w = sqrt(z / zmax) a quadratic
  // G rmax w + A2 zmax w^2 where z / zmax >= 0, linear (A2 z) where the root
  // is clamped to 0. Its extremes are at the ends, at z = 0 and at the
  // quadratic's vertex.
  Interval sweepRange(double A0, double A1, double A2, double ta, double tb, double v0, double v1) const override {
    const double dz = zmax_ - zmin_;
    const double za = zmin_ + v0 * dz, zb = zmin_ + v1 * dz;
    const double zlo = std::min(za, zb), zhi = std::max(za, zb);
    return sweepOfProfile(A0, A1, ta, tb, [&](double G) {
      auto f = [&](double z) { return G * (rmax_ * root(z)) + A2 * z; };
      Interval r = Interval::of(f(za), f(zb));
      auto take = [&](double z) {
        if (!(z > zlo && z < zhi)) return;
        const double x = f(z);
        r.lo = std::min(r.lo, x);
        r.hi = std::max(r.hi, x);
      };
      take(0.0);
      if (A2 * zmax_ != 0) {
        const double w = -G * rmax_ / (2.0 * A2 * zmax_);
        if (w > 0) take(zmax_ * w * w);
      }
      return r;
    });
  }

 private:
  double rmax_, zmin_, zmax_, sign_;
};

}  // namespace

void makeParaboloid(const PrimitiveSetup& setup, double rmax, double zmin, double zmax, double thetamax,
                    const ParamList& params, SurfaceList& out) {
  checkFiniteArguments(setup, {rmax, zmin, zmax, thetamax});
  buildQuadric<Paraboloid>(setup, params, out, rmax, zmin, zmax, thetamax);
}

}  // namespace reyes
