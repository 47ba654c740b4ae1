// Polygon, GeneralPolygon, PointsPolygons, PointsGeneralPolygons: orientation
// per the spec, points inside the polygon's plane and outline, normals defined
// at collapsed corners, primitive variables (varying, facevarying, uniform),
// default s/t, far-from-origin precision, degenerate faces and errors.
#include <climits>

#include "core/geometry/bilinear_patch.h"
#include "core/geometry/geometry_test_util.h"

namespace reyes {
namespace {

using namespace reyes::test;

std::vector<double> flat(const std::vector<glm::dvec3>& p) {
  std::vector<double> x;
  for (const glm::dvec3& q : p) x.insert(x.end(), {q.x, q.y, q.z});
  return x;
}

SurfaceList polygon(const std::vector<glm::dvec3>& p, const glm::dmat4& M = glm::dmat4(1.0),
                    std::shared_ptr<const Attributes> attrs = nullptr, std::vector<Param> extra = {}) {
  extra.push_back(param("P", flat(p)));
  SurfaceList out;
  makePolygon(makeSetup("Polygon", M, attrs), params(extra), out);
  return out;
}

double areaOf(const SurfaceList& out) {
  double a = 0;
  for (const auto& s : out) {
    const auto& c = static_cast<const BilinearPatch&>(*s).corners();
    const glm::dvec3 p00(c[0]), p10(c[1]), p01(c[2]), p11(c[3]);
    a += 0.5 * glm::length(glm::cross(p10 - p00, p01 - p00)) + 0.5 * glm::length(glm::cross(p10 - p11, p01 - p11));
  }
  return a;
}

bool insidePolygon2D(const std::vector<glm::dvec2>& l, glm::dvec2 p, double eps) {
  bool in = false;
  for (size_t i = 0, j = l.size() - 1; i < l.size(); j = i++) {
    if ((l[i].y > p.y) != (l[j].y > p.y) && p.x < (l[j].x - l[i].x) * (p.y - l[i].y) / (l[j].y - l[i].y) + l[i].x)
      in = !in;
    // near an edge counts as inside
    const glm::dvec2 e = l[i] - l[j];
    const double t = std::clamp(glm::dot(p - l[j], e) / std::max(glm::dot(e, e), 1e-300), 0.0, 1.0);
    if (glm::length(p - (l[j] + t * e)) < eps) return true;
  }
  return in;
}

TEST(Polygon, ClockwiseOnScreenFacesTheCamera) {
  // Camera space: x right, y up, looking along +z. On screen (x right, y up)
  // (0,0) -> (0,1) -> (1,0) is clockwise.
  const std::vector<glm::dvec3> cw{{0, 0, 5}, {0, 1, 5}, {1, 0, 5}};
  SurfaceList out = polygon(cw);
  ASSERT_EQ(out.size(), 1u);
  ShadingGrid g = dice(*out[0], UvRect{}, 4, 4);
  for (size_t k = 0; k < g.size(); ++k) {
    EXPECT_GT(glm::dot(g.Ng[k], -g.P[k]), 0.0f);  // towards the eye
    EXPECT_NEAR(g.Ng[k].z, -1.0f, 1e-6f);
    EXPECT_EQ(g.N[k], g.Ng[k]);
  }
  // Counter-clockwise faces away; Orientation "rh" ("inside" in camera space) flips that.
  out = polygon({cw[0], cw[2], cw[1]});
  g = dice(*out[0], UvRect{}, 4, 4);
  EXPECT_NEAR(g.Ng[5].z, 1.0f, 1e-6f);
  auto rh = defaultAttributes();
  rh->orientationInside = true;
  out = polygon({cw[0], cw[2], cw[1]}, glm::dmat4(1.0), rh);
  g = dice(*out[0], UvRect{}, 4, 4);
  EXPECT_NEAR(g.Ng[5].z, -1.0f, 1e-6f);
  // The same rule for a quad and a concave polygon.
  out = polygon({{0, 0, 5}, {0, 1, 5}, {1, 1, 5}, {1, 0, 5}});
  ASSERT_EQ(out.size(), 1u);
  EXPECT_NEAR(dice(*out[0], UvRect{}, 3, 3).Ng[4].z, -1.0f, 1e-6f);
  out = polygon({{0, 0, 5}, {0, 2, 5}, {1, 1, 5}, {2, 2, 5}, {2, 0, 5}});
  for (const auto& s : out) EXPECT_NEAR(dice(*s, UvRect{}, 3, 3).Ng[4].z, -1.0f, 1e-6f);
}

TEST(Polygon, SurfacesPerShape) {
  EXPECT_EQ(polygon({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}).size(), 1u);                 // triangle
  EXPECT_EQ(polygon({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}}).size(), 1u);      // convex planar quad
  EXPECT_EQ(polygon({{0, 0, 0}, {1, 0, 0}, {1, 1, 0.5}, {0, 1, 0}}).size(), 2u);    // not planar
  EXPECT_EQ(polygon({{0, 0, 0}, {2, 0, 0}, {0.5, 0.5, 0}, {0, 2, 0}}).size(), 2u);  // concave quad
  EXPECT_EQ(polygon({{0, 0, 0}, {1, 0, 0}, {1.5, 1, 0}, {0.5, 2, 0}, {-0.5, 1, 0}}).size(), 3u);
}

TEST(Polygon, DicedPointsLieInThePolygon) {
  std::mt19937 rng(41);
  std::uniform_real_distribution<double> R(0.3, 1.0);
  for (int trial = 0; trial < 30; ++trial) {
    const int n = 3 + trial % 9;
    std::vector<glm::dvec2> outline;
    for (int k = 0; k < n; ++k) {
      const double a = -2 * 3.14159265358979 * k / n, r = R(rng);  // clockwise
      outline.push_back({r * std::cos(a), r * std::sin(a)});
    }
    std::vector<glm::dvec3> p;
    for (const glm::dvec2& q : outline) p.push_back({q.x, q.y, 0});
    const glm::dmat4 M = randomTransform(rng);
    const glm::dmat4 inv = glm::inverse(M);
    const SurfaceList out = polygon(p, M);
    ASSERT_FALSE(out.empty());
    double area = 0;
    for (size_t i = 0; i < outline.size(); ++i)
      area += 0.5 * (outline[i].x * outline[(i + 1) % n].y - outline[(i + 1) % n].x * outline[i].y);
    const double scale = std::cbrt(std::abs(glm::determinant(glm::dmat3(M))));
    EXPECT_NEAR(areaOf(out), std::abs(area) * scale * scale, 1e-9);
    const glm::dvec3 planeNormal = glm::normalize(glm::transpose(glm::inverse(glm::dmat3(M))) * glm::dvec3(0, 0, 1));
    for (const auto& s : out) {
      const ShadingGrid g = dice(*s, UvRect{}, 5, 5);
      expectNormalsWellDefined(g, 0.1);
      for (size_t k = 0; k < g.size(); ++k) {
        const glm::dvec3 obj(inv * glm::dvec4(glm::dvec3(g.P[k]), 1));
        EXPECT_NEAR(obj.z, 0.0, 1e-5);
        EXPECT_TRUE(insidePolygon2D(outline, glm::dvec2(obj), 1e-5));
        // clockwise in object x, y with the identity: the normal is -z there
        EXPECT_GT(glm::dot(glm::dvec3(g.Ng[k]), -planeNormal), 0.9999);
        // default s, t: the object-space x, y
        EXPECT_NEAR(g.s[k], obj.x, 1e-5);
        EXPECT_NEAR(g.t[k], obj.y, 1e-5);
      }
      expectBoundsContainDicedPoints(*s, rng, 8);
      expectSharedEdgesBitIdentical(*s, rng);
    }
  }
}

TEST(Polygon, CollapsedCornerHasTheFaceNormal) {
  const SurfaceList out = polygon({{0, 0, 3}, {2, 0.5, 3.5}, {0.5, 2, 4}});
  ASSERT_EQ(out.size(), 1u);
  for (const UvRect& r : {UvRect{}, UvRect{0.4f, 0.6f, 0.9f, 1.0f}, UvRect{0, 0, 1, 1}}) {
    const ShadingGrid g = dice(*out[0], r, 6, 6);
    expectNormalsWellDefined(g, 0.1);
    for (int i = 0; i < 6; ++i) EXPECT_EQ(g.P[g.index(i, 5)], glm::vec3(0.5f, 2, 4));  // v = 1: the third vertex
  }
}

TEST(Polygon, VaryingColorIsLinearOverEachTriangle) {
  // A concave pentagon: colours at vertices; at every diced point, Cs is the
  // barycentric blend of its triangle's vertex colours by position, i.e. an
  // affine function of position within each triangle; at vertices it is exact.
  const std::vector<glm::dvec3> p{{0, 0, 0}, {0, 2, 0}, {1, 1, 0}, {2, 2, 0}, {2, 0, 0}};
  std::vector<double> cs;
  for (int k = 0; k < 5; ++k) cs.insert(cs.end(), {double(k), double(k * k), 1.0});
  SurfaceList out = polygon(p, glm::dmat4(1.0), nullptr, {param("Cs", cs)});
  ASSERT_EQ(out.size(), 3u);
  for (const auto& s : out) {
    const ShadingGrid g = dice(*s, UvRect{}, 5, 5);
    const auto& c = static_cast<const BilinearPatch&>(*s).corners();
    const glm::dvec2 A(c[0]), B(c[1]), C(c[2]);
    auto colorAt = [&](const glm::dvec2& q) {
      for (int k = 0; k < 5; ++k)
        if (glm::length(glm::dvec2(p[size_t(k)]) - q) < 1e-12) return glm::dvec3(k, k * k, 1);
      return glm::dvec3(-1);
    };
    const glm::dvec3 cA = colorAt(A), cB = colorAt(B), cC = colorAt(C);
    for (size_t k = 0; k < g.size(); ++k) {
      const glm::dvec2 q(g.P[k]);
      const double d = (B.x - A.x) * (C.y - A.y) - (C.x - A.x) * (B.y - A.y);
      const double wb = ((q.x - A.x) * (C.y - A.y) - (C.x - A.x) * (q.y - A.y)) / d;
      const double wc = ((B.x - A.x) * (q.y - A.y) - (q.x - A.x) * (B.y - A.y)) / d;
      const glm::dvec3 expected = (1 - wb - wc) * cA + wb * cB + wc * cC;
      EXPECT_LT(glm::length(glm::dvec3(g.Cs[k]) - expected), 1e-5);
    }
  }
  // A convex quad's varying values land on its corners.
  out = polygon({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}}, glm::dmat4(1.0), nullptr,
                {param("varying float foo", {1, 2, 3, 4})});
  ASSERT_EQ(out.size(), 1u);
  const ShadingGrid g = dice(*out[0], UvRect{}, 2, 2);
  const auto& foo = g.user.at("foo").values;
  const glm::vec3 corner[4] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  for (size_t k = 0; k < 4; ++k)
    for (int c = 0; c < 4; ++c)
      if (g.P[k] == corner[c]) {
        EXPECT_EQ(foo[k], float(c + 1));
      }
}

TEST(Polygon, UserNormalsAreTheShadingNormal) {
  const SurfaceList out = polygon({{0, 0, 2}, {0, 1, 2}, {1, 0, 2}}, glm::dmat4(1.0), nullptr,
                                  {param("N", {0, 0, -2, 1, 0, -1, 0, 1, -1})});
  const ShadingGrid g = dice(*out[0], UvRect{}, 3, 3);
  EXPECT_NEAR(g.N[0].z, -1.0f, 1e-6f);
  EXPECT_NEAR(glm::length(g.N[4]), 1.0f, 1e-6f);
  EXPECT_NEAR(g.Ng[4].z, -1.0f, 1e-6f);
  EXPECT_GT(glm::length(g.N[g.index(2, 0)] - g.Ng[g.index(2, 0)]), 0.1f);
}

TEST(Polygon, FarFromTheOrigin) {
  const glm::dvec3 far(-4e6, 2e6, 1e6);
  const std::vector<glm::dvec3> p{{0, 0, 0}, {0, 1, 0.2}, {1, 1.5, 0.1}, {1.2, 0.2, 0}, {0.6, 0.4, 0.05}};
  std::vector<glm::dvec3> pf;
  for (auto q : p) pf.push_back(q + far);
  const glm::dmat4 toCam = glm::translate(glm::dmat4(1.0), glm::dvec3(0.5, 0, 3));
  const SurfaceList a = polygon(p, toCam), b = polygon(pf, toCam * glm::translate(glm::dmat4(1.0), -far));
  ASSERT_EQ(a.size(), b.size());
  for (size_t s = 0; s < a.size(); ++s) {
    const ShadingGrid ga = dice(*a[s], UvRect{}, 5, 5), gb = dice(*b[s], UvRect{}, 5, 5);
    for (size_t k = 0; k < ga.size(); ++k) EXPECT_LT(glm::length(ga.P[k] - gb.P[k]), 1e-6f);
  }
}

TEST(GeneralPolygon, HolesStayEmpty) {
  // A 4 x 4 square with a 2 x 2 hole, then a second hole.
  std::vector<glm::dvec3> p{{0, 0, 1}, {4, 0, 1}, {4, 4, 1}, {0, 4, 1}, {1, 1, 1}, {1, 3, 1}, {3, 3, 1}, {3, 1, 1}};
  SurfaceList out;
  makeGeneralPolygon(makeSetup("GeneralPolygon"), {4, 4}, params({param("P", flat(p))}), out);
  EXPECT_NEAR(areaOf(out), 12.0, 1e-9);
  for (const auto& s : out) {
    const ShadingGrid g = dice(*s, UvRect{}, 7, 7);
    for (size_t k = 0; k < g.size(); ++k) {
      const glm::vec3 q = g.P[k];
      EXPECT_FALSE(q.x > 1.0001f && q.x < 2.9999f && q.y > 1.0001f && q.y < 2.9999f) << q.x << " " << q.y;
      EXPECT_NEAR(q.z, 1.0f, 1e-6f);
      EXPECT_GT(g.Ng[k].z, 0.999f);  // counter-clockwise outer loop: +z
    }
  }
}

TEST(PointsPolygons, SharedVerticesUniformAndFaceVarying) {
  // Two quads sharing the edge 1-4:  3 4 5 / 0 1 2.
  const std::vector<glm::dvec3> p{{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {0, 1, 0}, {1, 1, 0}, {2, 1, 0}};
  const std::vector<int> nverts{4, 4}, verts{0, 1, 4, 3, 1, 2, 5, 4};
  const ParamList pl = params({param("P", flat(p)), param("uniform float id", {5, 6}),
                               param("facevarying float fv", {0, 1, 2, 3, 10, 11, 12, 13}),
                               param("varying float vv", {0, 1, 2, 3, 4, 5})});
  SurfaceList out;
  makePointsPolygons(makeSetup("PointsPolygons"), nverts, verts, pl, out);
  ASSERT_EQ(out.size(), 2u);
  const ShadingGrid a = dice(*out[0], UvRect{}, 2, 2), b = dice(*out[1], UvRect{}, 2, 2);
  EXPECT_EQ(a.user.at("id").values, std::vector<float>{5});
  EXPECT_EQ(b.user.at("id").values, std::vector<float>{6});
  // The shared vertex 1 at (1, 0): face 0 corner 1 (fv 1), face 1 corner 0 (fv 10).
  auto valueAt = [](const ShadingGrid& g, const char* name, glm::vec3 q) {
    for (size_t k = 0; k < g.size(); ++k)
      if (g.P[k] == q) return g.user.at(name).values[k];
    return -1.0f;
  };
  EXPECT_EQ(valueAt(a, "fv", {1, 0, 0}), 1.0f);
  EXPECT_EQ(valueAt(b, "fv", {1, 0, 0}), 10.0f);
  EXPECT_EQ(valueAt(a, "fv", {1, 1, 0}), 2.0f);
  EXPECT_EQ(valueAt(b, "fv", {1, 1, 0}), 13.0f);
  // varying follows the shared vertex: the same on both sides.
  EXPECT_EQ(valueAt(a, "vv", {1, 1, 0}), 4.0f);
  EXPECT_EQ(valueAt(b, "vv", {1, 1, 0}), 4.0f);
  // The shared edge dices to the same points from both faces.
  EXPECT_EQ(valueAt(a, "vv", {1, 0, 0}), valueAt(b, "vv", {1, 0, 0}));
}

TEST(PointsPolygons, TriangleFacevaryingIsLinear) {
  const std::vector<glm::dvec3> p{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}};
  const std::vector<int> nverts{3, 3}, verts{0, 1, 2, 1, 3, 2};
  SurfaceList out;
  makePointsPolygons(
      makeSetup("PointsPolygons"), nverts, verts,
      params({param("P", flat(p)), param("facevarying float[2] st", {0, 0, 1, 0, 0, 1, 5, 5, 6, 5, 5, 6})}), out);
  ASSERT_EQ(out.size(), 2u);
  const ShadingGrid a = dice(*out[0], UvRect{}, 5, 5), b = dice(*out[1], UvRect{}, 5, 5);
  for (size_t k = 0; k < a.size(); ++k) {
    EXPECT_NEAR(a.s[k], a.P[k].x, 1e-6f);  // face 0: st = (x, y)
    EXPECT_NEAR(a.t[k], a.P[k].y, 1e-6f);
    // face 1: corners (1,0) -> (5,5), (1,1) -> (6,5), (0,1) -> (5,6): s = 4 + x + y, t = 6 - x
    EXPECT_NEAR(b.s[k], 4 + b.P[k].x + b.P[k].y, 1e-5f);
    EXPECT_NEAR(b.t[k], 6 - b.P[k].x, 1e-5f);
  }
}

TEST(PointsGeneralPolygons, FacesWithHoles) {
  std::vector<glm::dvec3> p{{0, 0, 0}, {4, 0, 0}, {4, 4, 0}, {0, 4, 0}, {1, 1, 0}, {1, 3, 0},
                            {3, 3, 0}, {3, 1, 0}, {5, 0, 0}, {6, 0, 0}, {6, 1, 0}};
  const std::vector<int> nloops{2, 1}, nverts{4, 4, 3}, verts{0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10};
  SurfaceList out;
  makePointsGeneralPolygons(makeSetup("PointsGeneralPolygons"), nloops, nverts, verts,
                            params({param("P", flat(p)), param("uniform float id", {1, 2})}), out);
  EXPECT_NEAR(areaOf(out), 12.0 + 0.5, 1e-9);
  EXPECT_EQ(dice(*out.back(), UvRect{}, 2, 2).user.at("id").values, std::vector<float>{2});
  EXPECT_EQ(dice(*out.front(), UvRect{}, 2, 2).user.at("id").values, std::vector<float>{1});
}

TEST(Polygon, DegenerateFacesAreSkippedAndCounted) {
  int skipped = 0;
  PrimitiveSetup setup = makeSetup("PointsPolygons");
  setup.degenerateFaces = &skipped;
  const std::vector<glm::dvec3> p{{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {0, 1, 0}};
  SurfaceList out;
  // collinear, repeated, too few vertices, then one good triangle
  makePointsPolygons(setup, {3, 3, 2, 3}, {0, 1, 2, 1, 1, 1, 0, 3, 0, 1, 3}, params({param("P", flat(p))}), out);
  EXPECT_EQ(out.size(), 1u);
  EXPECT_EQ(skipped, 3);
  // A square with repeated and collinear vertices is still one square.
  out = polygon({{0, 0, 0}, {0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {2, 2, 0}, {2, 2, 0}, {0, 2, 0}});
  EXPECT_NEAR(areaOf(out), 4.0, 1e-12);
  for (const auto& s : out) expectNormalsWellDefined(dice(*s, UvRect{}, 4, 4), 0.1);
}

TEST(Polygon, Errors) {
  SurfaceList out;
  const PrimitiveSetup setup = makeSetup("PointsPolygons");
  const ParamList tri = params({param("P", {0, 0, 0, 1, 0, 0, 0, 1, 0})});
  expectRibError(
      [&] {
        makePointsPolygons(setup, {3}, {0, 1, INT_MAX}, tri, out);
      },
      {"\"P\"", "2147483648 x 3", "got 9"}, "PointsPolygons");
  expectRibError([&] { makePointsPolygons(setup, {3}, {0, -1, 2}, tri, out); }, {"vertices[1] is negative"});
  expectRibError(
      [&] {
        makePointsPolygons(setup, {4}, {0, 1, 2}, tri, out);
      },
      {"nvertices adds up to 4", "vertices has 3"});
  expectRibError([&] { makePointsPolygons(setup, {-1, 4}, {0, 1, 2}, tri, out); }, {"nvertices[0] is negative"});
  expectRibError([&] { makePointsPolygons(setup, {INT_MAX, INT_MAX, INT_MAX}, {0, 1, 2}, tri, out); }, {"adds up to"});
  expectRibError(
      [&] {
        makePointsPolygons(setup, {3}, {0, 1, 2}, params({param("Cs", {1, 1, 1})}), out);
      },
      {"missing \"P\""});
  expectRibError(
      [&] {
        makePointsPolygons(setup, {3}, {0, 1, 2}, params({param("P", {0, 0, 0, 1, 0, NAN, 0, 1, 0})}), out);
      },
      {"finite"});
  expectRibError(
      [&] {
        makePointsPolygons(setup, {3}, {0, 1, 2},
                           params({param("P", {0, 0, 0, 1, 0, 0, 0, 1, 0}), param("facevarying float fv", {1, 2})}),
                           out);
      },
      {"\"fv\"", "facevarying float", "expected 3"});
  expectRibError(
      [&] {
        makePolygon(makeSetup("Polygon"), params({param("P", {0, 0, 0, 1, 0, 0})}), out);
      },
      {"at least 3 vertices, got 2"}, "Polygon");
  expectRibError(
      [&] {
        makeGeneralPolygon(makeSetup("GeneralPolygon"), {3, 3}, tri, out);
      },
      {"add up to 6", "has 3"}, "GeneralPolygon");
  expectRibError(
      [&] {
        makePointsGeneralPolygons(makeSetup("PointsGeneralPolygons"), {2}, {3}, {0, 1, 2}, tri, out);
      },
      {"nloops adds up to 2", "nvertices has 1"});
  glm::dmat4 bad(1.0);
  bad[0][0] = INFINITY;
  expectRibError([&] { makePolygon(makeSetup("Polygon", bad), tri, out); }, {"transformation"});
  EXPECT_TRUE(out.empty());
}

}  // namespace
}  // namespace reyes
