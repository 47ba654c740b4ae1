#pragma once
// The quadrics (Sphere, Cone, Cylinder, Disk, Paraboloid, Hyperboloid, Torus):
// surfaces of revolution about the object z axis with the RI spec's (u, v).
// Each evaluates in object space in double precision, with an analytic normal
// that is well defined at poles and apexes; the base class takes the results to
// camera space (double) and only then rounds to float.
#include <initializer_list>
#include <memory>

#include "core/geometry/camera_transform.h"
#include "core/geometry/interval.h"
#include "core/geometry/primitives.h"
#include "core/geometry/primvar_reader.h"
#include "core/geometry/surface.h"

namespace reyes {

class Quadric : public Surface {
 public:
  // thetamax in degrees (clamped to [-360, 360]).
  Quadric(const PrimitiveSetup& setup, const CameraTransform& xf, double thetamaxDegrees);

  // Every quadric is a sweep about z: P(u, v) = Rz(theta(u)) P(0, v), and
  // likewise dPdu, dPdv and N. Both the pointwise and the lattice functions
  // evaluate it that way -- the object-space sample at u = 0 (evaluateObject,
  // positionsObject), rotated by angle(u) folded into the camera transform --
  // with the same arithmetic, so the two agree bit for bit and a vertex is a
  // pure function of (surface, u, v) whichever is called. The lattice ones take
  // nu + nv sine/cosine pairs instead of 2 nu nv.
  void evaluate(const float* u, const float* v, size_t n, SurfaceSamples& out) const final;
  void evaluatePositions(const float* u, const float* v, size_t n, glm::vec3* P) const final;
  void evaluateLattice(const float* us, int nu, const float* vs, int nv, SurfaceSamples& out) const final;
  void evaluateLatticePositions(const float* us, int nu, const float* vs, int nv, glm::vec3* P) const final;
  bool hasAnalyticNormal() const final { return true; }
  // analyticBound(), or the sampled bound when the transform is projective.
  Bound3 bound(const UvRect& r) const override;
  // The exact camera-space bound of the piece (each axis is the range of a
  // sweep of the profile, found in closed form), widened for rounding; no
  // displacement pad. Empty when the transform is projective.
  Bound3 analyticBound(const UvRect& r) const;

  double thetaMax() const { return thetaMax_; }  // radians
  const CameraTransform& transform() const { return xf_; }

  struct ObjectSample {
    glm::dvec3 P, dPdu, dPdv;
    glm::dvec3 N;  // along cross(dPdu, dPdv), or its limit where that vanishes; never zero
  };
  // Object-space evaluation (public for tests). At u == 0 these are exactly
  // the profile (theta = 0: cos 1, sin 0), which is all evaluate() uses of them.
  virtual void evaluateObject(const float* u, const float* v, size_t n, ObjectSample* out) const = 0;
  virtual void positionsObject(const float* u, const float* v, size_t n, glm::dvec3* P) const = 0;

  // For the factories (addQuadric): records the size of the object for the
  // rounding margin of analyticBound().
  void finishSetup();

 protected:
  // cos and sin of theta = u * thetamax: exactly 1 and 0 for u == 0, and for
  // u == 1 of a full sweep (so the seam is closed bit for bit).
  void angle(float u, double& c, double& s) const;

  // The object-space profile over v in [v0, v1]: every point is
  // (a cos(theta) - b sin(theta), a sin(theta) + b cos(theta), z) with a, b, z in these intervals.
  struct Profile {
    Interval a, b, z;
  };
  virtual Profile profile(double v0, double v1) const = 0;

  // The range of the object-space A0 x + A1 y + A2 z over the piece theta in
  // [ta, tb], v in [v0, v1] (ta <= tb, v0 <= v1), up to rounding. Default:
  // interval arithmetic on profile() (conservative, loose); the quadrics
  // override it with the exact range.
  virtual Interval sweepRange(double A0, double A1, double A2, double ta, double tb, double v0, double v1) const;

  // For profiles with b == 0 (all but the hyperboloid): A0 x + A1 y + A2 z is
  // a(v) g(theta) + A2 z(v) with g = A0 cos + A1 sin, linear in g for each v,
  // so its range is that of a(v) G + A2 z(v) over v for G at either end of
  // g's range. profileRange(G) gives the latter.
  template <typename F>
  static Interval sweepOfProfile(double A0, double A1, double ta, double tb, F&& profileRange) {
    const Interval g = harmonicRange(A0, A1, ta, tb);
    const Interval lo = profileRange(g.lo), hi = profileRange(g.hi);
    return {std::min(lo.lo, hi.lo), std::max(lo.hi, hi.hi)};
  }

 private:
  // Camera-space samples from the profile sample p (at u = 0) and cos, sin of
  // theta; `col` is the column's composed transform (affine only; its normal
  // part only when normals are wanted).
  struct Column;
  void columnFor(double c, double s, bool withNormal, Column& col) const;
  void emit(const Column& col, double c, double s, const ObjectSample& p, bool wantN, SurfaceSamples& out,
            size_t k) const;
  glm::vec3 emitPosition(const Column& col, double c, double s, const glm::dvec3& p) const;

  double profileExtent() const;

  CameraTransform xf_;
  double thetaMax_;
  bool fullSweep_;
  double extent_ = -1;  // max |a| + max |b| + max |z| over the profile; < 0 until finishSetup()
};

}  // namespace reyes

namespace reyes {

// Shared by the quadric factories.
// Throws RibError unless every number is finite.
void checkFiniteArguments(const PrimitiveSetup& setup, std::initializer_list<double> values);
// Reads the primvars (uniform 1, varying/vertex/facevarying 4 at the corners)
// into q and appends it; with a null q (no area) only checks the primvars.
void addQuadric(const PrimitiveSetup& setup, const ParamList& params, std::unique_ptr<Quadric> q, SurfaceList& out);
// The rest of every quadric's factory: the surface Q built with the checked
// transform and `args` (none when it has no area), then addQuadric().
template <typename Q, typename... Args>
void buildQuadric(const PrimitiveSetup& setup, const ParamList& params, SurfaceList& out, const Args&... args) {
  const CameraTransform xf = checkedTransform(setup);
  auto q = std::make_unique<Q>(setup, xf, args...);
  if (q->empty()) q.reset();
  addQuadric(setup, params, std::move(q), out);
}
// +1 or -1 (+1 for zero).
inline double signOf(double x) { return x < 0 ? -1.0 : 1.0; }

}  // namespace reyes
