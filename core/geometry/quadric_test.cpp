// Every quadric, with sweep limits: points on the spec's surface, u/v as the
// spec defines them, unit outward normals that stay defined at poles and
// apexes, conservative bounds, bit-identical shared edges, far-from-origin
// precision, orientation, primitive variables and errors.
#include "core/geometry/quadric.h"

#include <functional>
#include <numbers>

#include "core/geometry/geometry_test_util.h"

namespace reyes {
namespace {

using namespace reyes::test;
constexpr double kPi = std::numbers::pi;
double rad(double deg) { return deg * kPi / 180.0; }

struct QuadricCase {
  std::string name;
  std::function<void(const PrimitiveSetup&, const ParamList&, SurfaceList&)> make;
  // The RI spec's equations, written out independently of the implementation.
  std::function<glm::dvec3(double u, double v)> P;
  // An implicit equation of the surface (zero on it), object space.
  std::function<double(const glm::dvec3&)> residual;
  // A direction the normal must point along (dot > 0) at (u, v), or zero to skip.
  std::function<glm::dvec3(double u, double v)> outward;
  // The largest angle between neighbouring normals on a 33 x 33 grid.
  double neighbourDegrees = 12.5;
};

std::vector<QuadricCase> cases() {
  std::vector<QuadricCase> c;
  auto sphere = [&](double r, double zmin, double zmax, double tm, bool in) {
    const double pmin = zmin > -r ? std::asin(zmin / r) : -kPi / 2, pmax = zmax < r ? std::asin(zmax / r) : kPi / 2;
    const double sign = (tm < 0 ? -1 : 1) * (pmax < pmin ? -1 : 1);
    c.push_back({"Sphere " + std::to_string(r) + " " + std::to_string(zmin) + " " + std::to_string(zmax) + " " +
                     std::to_string(tm),
                 [=](auto& s, auto& p, auto& o) { makeSphere(s, r, zmin, zmax, tm, p, o); },
                 [=](double u, double v) {
                   const double th = u * rad(tm), ph = pmin + v * (pmax - pmin);
                   return r * glm::dvec3(std::cos(th) * std::cos(ph), std::sin(th) * std::cos(ph), std::sin(ph));
                 },
                 [=](const glm::dvec3& P) { return glm::length(P) - std::abs(r); },
                 [=](double u, double v) {
                   const double th = u * rad(tm), ph = pmin + v * (pmax - pmin);
                   return sign * glm::dvec3(std::cos(th) * std::cos(ph), std::sin(th) * std::cos(ph), std::sin(ph));
                 }});
    (void)in;
  };
  sphere(2, -2, 2, 360, false);
  sphere(1.5, -0.5, 1.0, 270, false);
  sphere(1, -1, 1, -360, true);
  sphere(1, 0.3, -0.6, 180, true);
  sphere(1, -5, 0.5, 90, false);

  auto cone = [&](double h, double r, double tm) {
    const double sign = (tm < 0 ? -1 : 1) * (r < 0 ? -1 : 1);
    c.push_back({"Cone " + std::to_string(h) + " " + std::to_string(r) + " " + std::to_string(tm),
                 [=](auto& s, auto& p, auto& o) { makeCone(s, h, r, tm, p, o); },
                 [=](double u, double v) {
                   const double th = u * rad(tm);
                   return glm::dvec3(r * (1 - v) * std::cos(th), r * (1 - v) * std::sin(th), v * h);
                 },
                 [=](const glm::dvec3& P) { return std::hypot(P.x, P.y) - std::abs(r) * (1 - P.z / h); },
                 [=](double u, double) {
                   const double th = u * rad(tm);
                   return sign * glm::dvec3(h * std::cos(th), h * std::sin(th), r);
                 }});
  };
  cone(2, 1, 360);
  cone(-1, 0.5, 200);
  cone(1.5, 1, -90);

  auto cylinder = [&](double r, double zmin, double zmax, double tm) {
    const double sign = (tm < 0 ? -1 : 1) * (zmax < zmin ? -1 : 1);
    c.push_back({"Cylinder " + std::to_string(r) + " " + std::to_string(zmin) + " " + std::to_string(zmax) + " " +
                     std::to_string(tm),
                 [=](auto& s, auto& p, auto& o) { makeCylinder(s, r, zmin, zmax, tm, p, o); },
                 [=](double u, double v) {
                   const double th = u * rad(tm);
                   return glm::dvec3(r * std::cos(th), r * std::sin(th), zmin + v * (zmax - zmin));
                 },
                 [=](const glm::dvec3& P) { return std::hypot(P.x, P.y) - r; },
                 [=](double u, double) {
                   const double th = u * rad(tm);
                   return sign * glm::dvec3(std::cos(th), std::sin(th), 0);
                 }});
  };
  cylinder(1, -1, 2, 360);
  cylinder(0.7, 0.5, -0.5, 120);
  cylinder(2, 0, 1, -300);

  auto disk = [&](double h, double r, double tm) {
    const double sign = tm < 0 ? -1 : 1;
    c.push_back({"Disk " + std::to_string(h) + " " + std::to_string(r) + " " + std::to_string(tm),
                 [=](auto& s, auto& p, auto& o) { makeDisk(s, h, r, tm, p, o); },
                 [=](double u, double v) {
                   const double th = u * rad(tm);
                   return glm::dvec3(r * (1 - v) * std::cos(th), r * (1 - v) * std::sin(th), h);
                 },
                 [=](const glm::dvec3& P) { return P.z - h; }, [=](double, double) { return glm::dvec3(0, 0, sign); }});
  };
  disk(0.5, 1, 360);
  disk(-1, 2, -270);

  auto paraboloid = [&](double rmax, double zmin, double zmax, double tm) {
    const double sign = (tm < 0 ? -1 : 1) * (zmax < zmin ? -1 : 1);
    c.push_back({"Paraboloid " + std::to_string(rmax) + " " + std::to_string(zmin) + " " + std::to_string(zmax) + " " +
                     std::to_string(tm),
                 [=](auto& s, auto& p, auto& o) { makeParaboloid(s, rmax, zmin, zmax, tm, p, o); },
                 [=](double u, double v) {
                   const double th = u * rad(tm), z = zmin + v * (zmax - zmin);
                   const double r = rmax * std::sqrt(z / zmax);
                   return glm::dvec3(r * std::cos(th), r * std::sin(th), z);
                 },
                 [=](const glm::dvec3& P) { return (P.x * P.x + P.y * P.y) / (rmax * rmax) - P.z / zmax; },
                 [=](double u, double v) {
                   // outward from the bowl: radially out and down
                   const double th = u * rad(tm), z = zmin + v * (zmax - zmin);
                   const double r = rmax * std::sqrt(z / zmax);
                   return sign * glm::dvec3(2 * z / rmax * std::cos(th) * r / std::max(r, 1e-300) * (r > 0 ? 1 : 0),
                                            2 * z / rmax * std::sin(th) * (r > 0 ? 1 : 0), -rmax / zmax);
                 }});
  };
  paraboloid(1, 0, 2, 360);
  c.back().neighbourDegrees = 40;  // r ~ sqrt(v): the first row is 35 degrees from the apex normal
  paraboloid(0.5, 0.5, 1.5, 90);

  auto hyperboloid = [&](glm::dvec3 p1, glm::dvec3 p2, double tm) {
    c.push_back(
        {"Hyperboloid " + std::to_string(tm), [=](auto& s, auto& p, auto& o) { makeHyperboloid(s, p1, p2, tm, p, o); },
         [=](double u, double v) {
           const double th = u * rad(tm);
           const glm::dvec3 L = (1 - v) * p1 + v * p2;
           return glm::dvec3(L.x * std::cos(th) - L.y * std::sin(th), L.x * std::sin(th) + L.y * std::cos(th), L.z);
         },
         [=](const glm::dvec3& P) {
           // the radius at height z is that of the segment's point at that height
           const double v = (P.z - p1.z) / (p2.z - p1.z);
           const glm::dvec3 L = (1 - v) * p1 + v * p2;
           return std::hypot(P.x, P.y) - std::hypot(L.x, L.y);
         },
         nullptr});
  };
  hyperboloid({1, 0, -1}, {0, 1, 1}, 360);
  hyperboloid({0, 0, 0}, {1, 0, 1}, 360);  // apex on the axis
  hyperboloid({1, 1, 0}, {0.5, 1, 0.5}, -180);

  auto torus = [&](double R, double r, double pmin, double pmax, double tm) {
    const double sign = (tm < 0 ? -1 : 1) * (pmax < pmin ? -1 : 1);
    c.push_back({"Torus " + std::to_string(R) + " " + std::to_string(r) + " " + std::to_string(pmin) + " " +
                     std::to_string(pmax) + " " + std::to_string(tm),
                 [=](auto& s, auto& p, auto& o) { makeTorus(s, R, r, pmin, pmax, tm, p, o); },
                 [=](double u, double v) {
                   const double th = u * rad(tm), ph = rad(pmin) + v * (rad(pmax) - rad(pmin));
                   const double rr = r * std::cos(ph);
                   return glm::dvec3((R + rr) * std::cos(th), (R + rr) * std::sin(th), r * std::sin(ph));
                 },
                 [=](const glm::dvec3& P) {
                   const double q = std::hypot(P.x, P.y) - R;
                   return std::hypot(q, P.z) - r;
                 },
                 [=](double u, double v) {
                   const double th = u * rad(tm), ph = rad(pmin) + v * (rad(pmax) - rad(pmin));
                   return sign * glm::dvec3(std::cos(ph) * std::cos(th), std::cos(ph) * std::sin(th), std::sin(ph));
                 }});
  };
  torus(2, 0.5, 0, 360, 360);
  torus(1, 0.3, -90, 90, 250);
  torus(1.5, 0.4, 300, 45, -120);
  return c;
}

std::unique_ptr<Surface> makeOne(const QuadricCase& qc, const PrimitiveSetup& setup, const ParamList& pl = {}) {
  SurfaceList out;
  qc.make(setup, pl, out);
  EXPECT_EQ(out.size(), 1u) << qc.name;
  return out.empty() ? nullptr : std::move(out[0]);
}

TEST(Quadric, DicedPointsFollowTheSpecEquations) {
  std::mt19937 rng(1);
  for (const QuadricCase& qc : cases()) {
    SCOPED_TRACE(qc.name);
    const glm::dmat4 M = randomTransform(rng);
    const glm::dmat4 inv = glm::inverse(M);
    auto s = makeOne(qc, makeSetup("Quadric", M));
    ASSERT_TRUE(s);
    const ShadingGrid g = dice(*s, UvRect{}, 13, 11);
    for (int j = 0; j < g.nv; ++j)
      for (int i = 0; i < g.nu; ++i) {
        const size_t k = g.index(i, j);
        const double u = g.u[k], v = g.v[k];
        EXPECT_FLOAT_EQ(g.u[k], float(i) / 12.0f);
        EXPECT_FLOAT_EQ(g.v[k], float(j) / 10.0f);
        const glm::dvec3 expected = glm::dvec3(M * glm::dvec4(qc.P(u, v), 1.0));
        const glm::dvec3 got(g.P[k]);
        ASSERT_LT(glm::length(got - expected), 1e-5 * (1 + glm::length(expected))) << i << "," << j;
        const glm::dvec3 obj = glm::dvec3(inv * glm::dvec4(got, 1.0));
        EXPECT_NEAR(qc.residual(obj), 0.0, 1e-4) << i << "," << j;
        // s, t default to u, v
        EXPECT_EQ(g.s[k], g.u[k]);
        EXPECT_EQ(g.t[k], g.v[k]);
      }
    EXPECT_FLOAT_EQ(g.du, 1.0f / 12.0f);
    EXPECT_FLOAT_EQ(g.dv, 1.0f / 10.0f);
  }
}

TEST(Quadric, NormalsAreUnitOutwardAndMatchTheCrossProduct) {
  std::mt19937 rng(2);
  for (const QuadricCase& qc : cases()) {
    SCOPED_TRACE(qc.name);
    const glm::dmat4 M = randomTransform(rng);
    const glm::dmat3 R = glm::dmat3(M);
    auto s = makeOne(qc, makeSetup("Quadric", M));
    ASSERT_TRUE(s);
    EXPECT_TRUE(s->hasAnalyticNormal());
    const ShadingGrid g = dice(*s, UvRect{}, 33, 33);
    expectNormalsWellDefined(g, qc.neighbourDegrees);
    for (size_t k = 0; k < g.size(); ++k) {
      // N (analytic) and Ng (cross product, or its limit) agree everywhere,
      // poles and apexes included.
      EXPECT_GT(glm::dot(g.N[k], g.Ng[k]), 0.9999f) << k;
      if (qc.outward) {
        const glm::dvec3 out = R * qc.outward(g.u[k], g.v[k]);
        if (glm::length(out) > 1e-9) {
          EXPECT_GT(glm::dot(glm::dvec3(g.Ng[k]), out), 0.0) << k;
        }
      }
      // Away from degenerate points, Ng is the normalised cross(dPdu, dPdv).
      const glm::vec3 c = glm::cross(g.dPdu[k], g.dPdv[k]);
      if (glm::length(c) > 1e-3f * glm::length(g.dPdu[k]) * glm::length(g.dPdv[k]) && glm::length(c) > 1e-6f) {
        EXPECT_GT(glm::dot(glm::normalize(c), g.Ng[k]), 0.99999f);
      }
    }
  }
}

TEST(Quadric, DerivativesMatchFiniteDifferences) {
  std::mt19937 rng(3);
  for (const QuadricCase& qc : cases()) {
    SCOPED_TRACE(qc.name);
    const glm::dmat4 M = randomTransform(rng);
    auto s = makeOne(qc, makeSetup("Quadric", M));
    const ShadingGrid g = dice(*s, {0.1f, 0.9f, 0.2f, 0.8f}, 5, 5);
    for (size_t k = 0; k < g.size(); ++k) {
      const double u = g.u[k], v = g.v[k], h = 1e-6;
      auto cam = [&](double a, double b) { return glm::dvec3(M * glm::dvec4(qc.P(a, b), 1.0)); };
      const glm::dvec3 du = (cam(u + h, v) - cam(u - h, v)) / (2 * h), dv = (cam(u, v + h) - cam(u, v - h)) / (2 * h);
      EXPECT_LT(glm::length(glm::dvec3(g.dPdu[k]) - du), 1e-3 * (1 + glm::length(du)));
      EXPECT_LT(glm::length(glm::dvec3(g.dPdv[k]) - dv), 1e-3 * (1 + glm::length(dv)));
    }
  }
}

TEST(Quadric, PolesAndApexesHaveTheLimitNormal) {
  SurfaceList out;
  const PrimitiveSetup setup = makeSetup("Sphere");
  makeSphere(setup, 1, -1, 1, 360, {}, out);
  makeCone(makeSetup("Cone"), 1, 1, 360, {}, out);
  makeDisk(makeSetup("Disk"), 0, 1, 360, {}, out);
  makeParaboloid(makeSetup("Paraboloid"), 1, 0, 1, 360, {}, out);
  ASSERT_EQ(out.size(), 4u);
  // Sphere: the v = 0 row is the south pole, v = 1 the north pole.
  ShadingGrid g = dice(*out[0], UvRect{}, 9, 9);
  for (int i = 0; i < 9; ++i) {
    EXPECT_NEAR(g.Ng[g.index(i, 0)].z, -1.0f, 1e-6f);
    EXPECT_NEAR(g.Ng[g.index(i, 8)].z, 1.0f, 1e-6f);
    EXPECT_NEAR(g.N[g.index(i, 8)].z, 1.0f, 1e-6f);
  }
  // Disk centre (v = 1): +z like the rest of the disk.
  g = dice(*out[2], UvRect{}, 9, 9);
  for (int i = 0; i < 9; ++i) EXPECT_NEAR(g.Ng[g.index(i, 8)].z, 1.0f, 1e-6f);
  // Paraboloid apex (v = 0): -z.
  g = dice(*out[3], UvRect{}, 9, 9);
  for (int i = 0; i < 9; ++i) EXPECT_NEAR(g.Ng[g.index(i, 0)].z, -1.0f, 1e-6f);
  // Cone apex (v = 1): the limit along each generator, (cos, sin, 1)/sqrt(2).
  g = dice(*out[1], UvRect{}, 9, 9);
  for (int i = 0; i < 9; ++i) {
    const glm::vec3 a = g.Ng[g.index(i, 8)], b = g.Ng[g.index(i, 7)];
    EXPECT_GT(glm::dot(a, b), 0.99999f);
  }
  // A piece touching the pole (the pole as a corner of a small piece).
  g = dice(*out[0], {0.25f, 0.26f, 0.99f, 1.0f}, 3, 3);
  expectNormalsWellDefined(g, 2.0);
}

TEST(Quadric, BoundsContainEveryDicedPoint) {
  std::mt19937 rng(4);
  for (const QuadricCase& qc : cases()) {
    SCOPED_TRACE(qc.name);
    auto s = makeOne(qc, makeSetup("Quadric", randomTransform(rng)));
    expectBoundsContainDicedPoints(*s, rng);
  }
}

TEST(Quadric, WholeSphereBoundIsTight) {
  SurfaceList out;
  makeSphere(makeSetup("Sphere", glm::translate(glm::dmat4(1.0), glm::dvec3(0, 0, 10))), 2, -2, 2, 360, {}, out);
  const Bound3 b = out[0]->bound(UvRect{});
  for (int k = 0; k < 3; ++k) {
    const float c = k == 2 ? 10.0f : 0.0f;
    EXPECT_NEAR(b.min[k], c - 2.0f, 1e-4f);
    EXPECT_NEAR(b.max[k], c + 2.0f, 1e-4f);
  }
}

TEST(Quadric, DisplacementBoundPadsInCameraSpace) {
  auto attrs = defaultAttributes();
  attrs->displacementBound = 0.5f;
  SurfaceList out;
  // Object space scaled by 3: the pad is 1.5 in camera space.
  makeSphere(makeSetup("Sphere", glm::scale(glm::dmat4(1.0), glm::dvec3(3.0)), attrs), 1, -1, 1, 360, {}, out);
  const Bound3 b = out[0]->bound(UvRect{});
  EXPECT_NEAR(b.max.x, 3.0f + 1.5f, 1e-3f);
  EXPECT_NEAR(b.min.z, -3.0f - 1.5f, 1e-3f);
}

TEST(Quadric, PiecesSharingAnEdgeAgreeBitForBit) {
  std::mt19937 rng(5);
  for (const QuadricCase& qc : cases()) {
    SCOPED_TRACE(qc.name);
    auto s = makeOne(qc, makeSetup("Quadric", randomTransform(rng)));
    expectSharedEdgesBitIdentical(*s, rng);
  }
}

TEST(Quadric, FullSweepSeamIsClosed) {
  SurfaceList out;
  makeSphere(makeSetup("Sphere", randomTransform(*std::make_unique<std::mt19937>(6))), 1, -1, 1, 360, {}, out);
  const ShadingGrid g = dice(*out[0], UvRect{}, 9, 9);
  for (int j = 0; j < 9; ++j) {
    EXPECT_EQ(g.P[g.index(0, j)], g.P[g.index(8, j)]);
    EXPECT_EQ(g.Ng[g.index(0, j)], g.Ng[g.index(8, j)]);
  }
}

TEST(Quadric, FarFromTheOriginDicesTheSameCameraSpacePoints) {
  // World: the object at 1e6, the camera 1e6 away too, looking at it.
  const glm::dvec3 far(1e6, -2e6, 3e6);
  const glm::dmat4 rot = glm::rotate(glm::dmat4(1.0), 0.7, glm::normalize(glm::dvec3(1, 2, 3)));
  const glm::dmat4 worldFromObject = glm::translate(glm::dmat4(1.0), far) * rot;
  const glm::dmat4 cameraFromWorld = glm::translate(glm::dmat4(1.0), glm::dvec3(0.25, -0.5, 6)) * glm::inverse(rot) *
                                     glm::translate(glm::dmat4(1.0), -far);
  const glm::dmat4 nearM = glm::translate(glm::dmat4(1.0), glm::dvec3(0.25, -0.5, 6));
  for (const QuadricCase& qc : cases()) {
    SCOPED_TRACE(qc.name);
    auto a = makeOne(qc, makeSetup("Quadric", cameraFromWorld * worldFromObject));
    auto b = makeOne(qc, makeSetup("Quadric", nearM));
    const ShadingGrid ga = dice(*a, UvRect{}, 9, 9), gb = dice(*b, UvRect{}, 9, 9);
    for (size_t k = 0; k < ga.size(); ++k) {
      // within float rounding of camera-space values of magnitude ~10
      EXPECT_LT(glm::length(ga.P[k] - gb.P[k]), 4e-6f) << k;
      EXPECT_GT(glm::dot(ga.Ng[k], gb.Ng[k]), 0.99999f);
    }
  }
}

TEST(Quadric, InsideOrientationFlipsBothNormals) {
  auto rh = defaultAttributes();
  rh->orientationInside = true;
  for (const QuadricCase& qc : cases()) {
    SCOPED_TRACE(qc.name);
    auto a = makeOne(qc, makeSetup("Quadric"));
    auto b = makeOne(qc, makeSetup("Quadric", glm::dmat4(1.0), rh));
    const ShadingGrid ga = dice(*a, UvRect{}, 7, 7), gb = dice(*b, UvRect{}, 7, 7);
    for (size_t k = 0; k < ga.size(); ++k) {
      EXPECT_EQ(ga.Ng[k], -gb.Ng[k]);
      EXPECT_EQ(ga.N[k], -gb.N[k]);
      EXPECT_EQ(ga.P[k], gb.P[k]);
    }
  }
}

TEST(Quadric, MirroringTransformKeepsTheOutsideOutside) {
  // Scale 1 1 -1 mirrors: the camera-space cross(dPdu, dPdv) of a sphere points
  // inward, and the object's space is right-handed, where "outside" flips it
  // back. "inside" points the normals inward.
  const glm::dmat4 M = glm::scale(glm::translate(glm::dmat4(1.0), glm::dvec3(0, 0, 5)), glm::dvec3(1, 1, -1));
  auto insideOut = defaultAttributes();
  insideOut->orientationInside = true;
  for (bool inside : {false, true}) {
    SurfaceList out;
    makeSphere(makeSetup("Sphere", M, inside ? insideOut : nullptr), 1, -1, 1, 360,
               params({param("vertex normal nn", std::vector<double>(12, 0.0))}), out);
    const ShadingGrid g = dice(*out[0], UvRect{}, 9, 9);
    for (size_t k = 0; k < g.size(); ++k) {
      const glm::vec3 outward = g.P[k] - glm::vec3(0, 0, 5);
      EXPECT_EQ(glm::dot(g.Ng[k], outward) > 0, !inside) << k;
      EXPECT_GT(glm::dot(g.N[k], g.Ng[k]), 0.9999f) << k;
    }
  }
  // User normals are covectors: the inverse transpose keeps them geometric.
  SurfaceList out;
  makeDisk(makeSetup("Disk", M), 0, 1, 360, params({param("N", {0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1})}), out);
  const ShadingGrid g = dice(*out[0], UvRect{}, 3, 3);
  EXPECT_NEAR(g.N[4].z, -1.0f, 1e-6f);  // object +z is camera -z under the mirror
}

TEST(Quadric, DefaultSphereFacesACameraLookingAtIt) {
  // Camera space: x right, y up, z forward; a sphere 5 units ahead.
  SurfaceList out;
  makeSphere(makeSetup("Sphere", glm::translate(glm::dmat4(1.0), glm::dvec3(0, 0, 5))), 1, -1, 1, 360, {}, out);
  const ShadingGrid g = dice(*out[0], UvRect{}, 17, 17);
  int facing = 0;
  for (size_t k = 0; k < g.size(); ++k) {
    const glm::vec3 toEye = -g.P[k];
    const glm::vec3 outward = g.P[k] - glm::vec3(0, 0, 5);
    EXPECT_GT(glm::dot(g.Ng[k], outward), 0.0f);
    facing += glm::dot(g.Ng[k], toEye) > 0;
  }
  EXPECT_GT(facing, 0);
}

TEST(Quadric, SweepLimits) {
  SurfaceList out;
  makeSphere(makeSetup("Sphere"), 2, -1, 1.5, 120, {}, out);
  ShadingGrid g = dice(*out[0], UvRect{}, 9, 9);
  for (size_t k = 0; k < g.size(); ++k) {
    EXPECT_GE(g.P[k].z, -1.0f - 1e-6f);
    EXPECT_LE(g.P[k].z, 1.5f + 1e-6f);
    const double theta = std::atan2(g.P[k].y, g.P[k].x);
    EXPECT_NEAR(theta, g.u[k] * rad(120), 1e-5);
  }
  // thetamax beyond 360 is a full sweep; negative sweeps go clockwise.
  out.clear();
  makeCylinder(makeSetup("Cylinder"), 1, 0, 1, -90, {}, out);
  g = dice(*out[0], UvRect{}, 5, 2);
  EXPECT_NEAR(g.P[g.index(4, 0)].y, -1.0f, 1e-6f);
  EXPECT_NEAR(g.P[g.index(4, 0)].x, 0.0f, 1e-6f);
  out.clear();
  makeTorus(makeSetup("Torus"), 1, 0.25, 0, 180, 720, {}, out);
  g = dice(*out[0], UvRect{}, 5, 5);
  EXPECT_EQ(g.P[g.index(0, 2)], g.P[g.index(4, 2)]);  // clamped to 360: closed
  EXPECT_GE(g.P[g.index(2, 4)].z, -1e-6f);            // phi in [0, 180]: upper half
}

TEST(Quadric, ZeroAreaQuadricsProduceNothing) {
  SurfaceList out;
  makeSphere(makeSetup("Sphere"), 0, -1, 1, 360, {}, out);
  makeSphere(makeSetup("Sphere"), 1, 0.5, 0.5, 360, {}, out);
  makeCylinder(makeSetup("Cylinder"), 1, 0, 1, 0, {}, out);
  makeDisk(makeSetup("Disk"), 0, 0, 360, {}, out);
  makeHyperboloid(makeSetup("Hyperboloid"), {0, 0, 0}, {0, 0, 1}, 360, {}, out);
  makeTorus(makeSetup("Torus"), 1, 0, 0, 360, 360, {}, out);
  EXPECT_TRUE(out.empty());
}

TEST(Quadric, VaryingColorInterpolatesOverUV) {
  SurfaceList out;
  const ParamList pl = params({param("varying color Cs", {1, 0, 0, 0, 1, 0, 0, 0, 1, 1, 1, 1})});
  makeCylinder(makeSetup("Cylinder"), 1, 0, 1, 360, pl, out);
  const ShadingGrid g = dice(*out[0], UvRect{}, 5, 5);
  ASSERT_FALSE(g.Cs.isUniform());
  EXPECT_EQ(g.Cs[g.index(0, 0)], glm::vec3(1, 0, 0));
  EXPECT_EQ(g.Cs[g.index(4, 0)], glm::vec3(0, 1, 0));
  EXPECT_EQ(g.Cs[g.index(0, 4)], glm::vec3(0, 0, 1));
  EXPECT_EQ(g.Cs[g.index(4, 4)], glm::vec3(1, 1, 1));
  const glm::vec3 mid = g.Cs[g.index(2, 2)];
  EXPECT_NEAR(mid.x, 0.5f, 1e-6f);
  EXPECT_NEAR(mid.y, 0.5f, 1e-6f);
  EXPECT_NEAR(mid.z, 0.5f, 1e-6f);
  // No Cs: the attributes' colour, stored once.
  out.clear();
  auto attrs = defaultAttributes();
  attrs->color = glm::vec3(0.25f, 0.5f, 0.75f);
  makeCylinder(makeSetup("Cylinder", glm::dmat4(1.0), attrs), 1, 0, 1, 360, {}, out);
  const ShadingGrid h = dice(*out[0], UvRect{}, 5, 5);
  EXPECT_TRUE(h.Cs.isUniform());
  EXPECT_EQ(h.Cs[7], glm::vec3(0.25f, 0.5f, 0.75f));
  EXPECT_TRUE(h.Os.isUniform());
}

TEST(Quadric, UserPrimvarsReachTheGrid) {
  SurfaceList out;
  const ParamList pl = params({param("varying float foo", {0, 1, 2, 3}), param("constant color tint", {1, 2, 3}),
                               param("uniform float bar", {7})});
  makeSphere(makeSetup("Sphere"), 1, -1, 1, 360, pl, out);
  const ShadingGrid g = dice(*out[0], UvRect{}, 3, 3);
  ASSERT_EQ(g.user.count("foo"), 1u);
  const GridUserVar& foo = g.user.at("foo");
  EXPECT_EQ(foo.components, 1);
  ASSERT_EQ(foo.values.size(), 9u);
  EXPECT_FLOAT_EQ(foo.values[g.index(2, 0)], 1.0f);
  EXPECT_FLOAT_EQ(foo.values[g.index(1, 1)], 1.5f);
  ASSERT_EQ(g.user.at("tint").values.size(), 3u);  // uniform: stored once
  EXPECT_EQ(g.user.at("tint").components, 3);
  EXPECT_FLOAT_EQ(g.user.at("bar").values[0], 7.0f);
  for (const Param& p : pl.params()) EXPECT_TRUE(p.used) << p.name;
}

TEST(Quadric, ErrorsNameTheRequestAndTheProblem) {
  const PrimitiveSetup setup = makeSetup("Sphere");
  SurfaceList out;
  expectRibError([&] { makeSphere(setup, std::nan(""), -1, 1, 360, {}, out); }, {"test.rib:7:1", "not a finite"},
                 "Sphere");
  expectRibError([&] { makeTorus(makeSetup("Torus"), 1, 0.5, 0, INFINITY, 360, {}, out); }, {"finite"}, "Torus");
  glm::dmat4 bad(1.0);
  bad[3][0] = std::nan("");
  expectRibError([&] { makeCone(makeSetup("Cone", bad), 1, 1, 360, {}, out); }, {"transformation"}, "Cone");
  // Varying needs 4 values on a quadric.
  expectRibError(
      [&] {
        makeSphere(setup, 1, -1, 1, 360, params({param("varying color Cs", {1, 0, 0, 0, 1, 0, 0, 0, 1})}), out);
      },
      {"\"Cs\"", "expected 12", "got 9"}, "Sphere");
  expectRibError(
      [&] {
        makeDisk(makeSetup("Disk"), 0, 1, 360, params({param("uniform float foo", {1, 2})}), out);
      },
      {"\"foo\"", "expected 1", "got 2"});
  expectRibError(
      [&] {
        makeDisk(makeSetup("Disk"), 0, 1, 360, params({param("varying float foo", {1, 2, NAN, 4})}), out);
      },
      {"\"foo\"", "finite"});
  EXPECT_TRUE(out.empty());
}

}  // namespace
}  // namespace reyes
