// RiHyperboloid: the segment point1-point2 swept about z. theta = u thetamax,
// (xr, yr, zr) = (1-v) point1 + v point2,
// P = (xr cos theta - yr sin theta, xr sin theta + yr cos theta, zr).
#include <cmath>

#include "core/geometry/quadric.h"

namespace reyes {

namespace {

class Hyperboloid final : public Quadric {
 public:
  Hyperboloid(const PrimitiveSetup& setup, const CameraTransform& xf, const glm::dvec3& p1, const glm::dvec3& p2,
              double thetamax)
      : Quadric(setup, xf, thetamax), p1_(p1), d_(p2 - p1) {}
  // No area: no sweep, a point, or a segment on the axis.
  bool empty() const {
    const bool onAxis = p1_.x == 0 && p1_.y == 0 && d_.x == 0 && d_.y == 0;
    return thetaMax() == 0 || d_ == glm::dvec3(0.0) || onAxis;
  }

  // cross(dPdu, dPdv) = tm (Px dz, Py dz, -(Px dPdv.x + Py dPdv.y)).
  glm::dvec3 crossAt(double ct, double st, double v) const {
    const glm::dvec3 L = p1_ + v * d_;
    const double px = L.x * ct - L.y * st, py = L.x * st + L.y * ct;
    const double dx = d_.x * ct - d_.y * st, dy = d_.x * st + d_.y * ct;
    return thetaMax() * glm::dvec3(px * d_.z, py * d_.z, -(px * dx + py * dy));
  }

  void evaluateObject(const float* u, const float* v, size_t n, ObjectSample* out) const override {
    const double tm = thetaMax();
    for (size_t k = 0; k < n; ++k) {
      double ct, st;
      angle(u[k], ct, st);
      const double vv = double(v[k]);
      const glm::dvec3 L = p1_ + vv * d_;
      const glm::dvec3 P(L.x * ct - L.y * st, L.x * st + L.y * ct, L.z);
      out[k].P = P;
      out[k].dPdu = glm::dvec3(-P.y, P.x, 0.0) * tm;
      out[k].dPdv = glm::dvec3(d_.x * ct - d_.y * st, d_.x * st + d_.y * ct, d_.z);
      glm::dvec3 c = crossAt(ct, st, vv);
      // On the axis the cross product vanishes: take its limit from inside.
      for (double step = 1e-7; glm::dot(c, c) == 0.0 && step < 1; step *= 100)
        c = crossAt(ct, st, vv < 0.5 ? vv + step : vv - step);
      const double l = glm::length(c);
      out[k].N = l > 0 ? c / l : glm::dvec3(0.0, 0.0, 1.0);
    }
  }
  void positionsObject(const float* u, const float* v, size_t n, glm::dvec3* P) const override {
    for (size_t k = 0; k < n; ++k) {
      double ct, st;
      angle(u[k], ct, st);
      const glm::dvec3 L = p1_ + double(v[k]) * d_;
      P[k] = glm::dvec3(L.x * ct - L.y * st, L.x * st + L.y * ct, L.z);
    }
  }

 protected:
  Profile profile(double v0, double v1) const override {
    const glm::dvec3 a = p1_ + v0 * d_, b = p1_ + v1 * d_;
    return {Interval::of(a.x, b.x), Interval::of(a.y, b.y), Interval::of(a.z, b.z)};
  }
  // For a fixed theta A0 x + A1 y + A2 z is linear in v: the extremes are on
  // the piece's v0 and v1 circles, each a harmonic in theta.
  Interval sweepRange(double A0, double A1, double A2, double ta, double tb, double v0, double v1) const override {
    auto circle = [&](double v) {
      const glm::dvec3 L = p1_ + v * d_;
      const double z = A2 * L.z;
      return harmonicRange(A0 * L.x + A1 * L.y, A1 * L.x - A0 * L.y, ta, tb) + Interval{z, z};
    };
    const Interval a = circle(v0), b = circle(v1);
    return {std::min(a.lo, b.lo), std::max(a.hi, b.hi)};
  }

 private:
  glm::dvec3 p1_, d_;
};

}  // namespace

void makeHyperboloid(const PrimitiveSetup& setup, const glm::dvec3& point1, const glm::dvec3& point2, double thetamax,
                     const ParamList& params, SurfaceList& out) {
  checkFiniteArguments(setup, {point1.x, point1.y, point1.z, point2.x, point2.y, point2.z, thetamax});
  buildQuadric<Hyperboloid>(setup, params, out, point1, point2, thetamax);
}

}  // namespace reyes
