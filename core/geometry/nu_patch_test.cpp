// NuPatch: spans against an independent evaluation (the recursive Cox-de
// Boor definition, any order, non-uniform knots, rational), the rational
// circle exactly round, a single-span cubic equal to Patch "bicubic",
// [umin, umax] clipping, storage classes, bounds and bad input.
#include "core/geometry/geometry_test_util.h"
#include "core/geometry/nu_patch.h"

namespace reyes {
namespace {

using namespace reyes::test;

// N_{i,p}(t) by its recursive definition, with 0/0 = 0 and the last span closed.
double basis(const std::vector<double>& U, int i, int p, double t) {
  if (p == 0) {
    const bool last = U[size_t(i + 1)] == U.back() && t == U.back() && U[size_t(i)] < U[size_t(i + 1)];
    return (U[size_t(i)] <= t && t < U[size_t(i + 1)]) || last ? 1.0 : 0.0;
  }
  double a = 0, b = 0;
  const double d0 = U[size_t(i + p)] - U[size_t(i)], d1 = U[size_t(i + p + 1)] - U[size_t(i + 1)];
  if (d0 != 0) a = (t - U[size_t(i)]) / d0 * basis(U, i, p - 1, t);
  if (d1 != 0) b = (U[size_t(i + p + 1)] - t) / d1 * basis(U, i + 1, p - 1, t);
  return a + b;
}

struct Net {
  NuPatchDirection u, v;
  std::vector<glm::dvec4> Pw;  // nu x nv, u fastest
};

glm::dvec3 reference(const Net& net, double s, double t) {
  glm::dvec4 H(0.0);
  for (int j = 0; j < net.v.n; ++j)
    for (int i = 0; i < net.u.n; ++i) {
      const glm::dvec4& c = net.Pw[size_t(j * net.u.n + i)];
      const double w = basis(net.u.knots, i, net.u.order - 1, s) * basis(net.v.knots, j, net.v.order - 1, t);
      H += w * glm::dvec4(glm::dvec3(c) * c.w, c.w);
    }
  return glm::dvec3(H) / H.w;
}

Param pw(const Net& net) {
  std::vector<double> x;
  for (const glm::dvec4& c : net.Pw) x.insert(x.end(), {c.x * c.w, c.y * c.w, c.z * c.w, c.w});
  return param("Pw", x);
}

SurfaceList build(const Net& net, std::vector<Param> extra = {}, const glm::dmat4& xf = glm::dmat4(1.0)) {
  extra.push_back(pw(net));
  SurfaceList out;
  makeNuPatch(makeSetup("NuPatch", xf), net.u, net.v, params(std::move(extra)), out);
  return out;
}

// A random net of the given orders with non-uniform knots (one repeated).
Net randomNet(std::mt19937& rng, int uOrder, int vOrder, int nu, int nv) {
  std::uniform_real_distribution<double> U(-1, 1), W(0.5, 2.0), step(0.2, 1.0);
  Net net;
  for (auto [d, order, n] : {std::tuple{&net.u, uOrder, nu}, std::tuple{&net.v, vOrder, nv}}) {
    d->order = order;
    d->n = n;
    double k = 0;
    for (int i = 0; i < n + order; ++i) {
      // Knot order + 1 repeats the one before (kept continuous: only above order 2).
      if (i >= order && i <= n && (i != order + 1 || order < 3)) k += step(rng);
      d->knots.push_back(k);
    }
    d->min = d->knots[size_t(order - 1)];
    d->max = d->knots[size_t(n)];
  }
  for (int j = 0; j < nv; ++j)
    for (int i = 0; i < nu; ++i) net.Pw.push_back({i + 0.3 * U(rng), j + 0.3 * U(rng), U(rng), W(rng)});
  return net;
}

// The span a Surface covers, from its parameter map.
void expectMatchesReference(const Net& net, const SurfaceList& spans) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> U(0, 1);
  for (const auto& s : spans) {
    const Surface::ParameterMap& m = s->parameterMap();
    for (int trial = 0; trial < 12; ++trial) {
      const float u = trial == 0 ? 0.0f : trial == 1 ? 1.0f : U(rng), v = trial == 0 ? 0.0f : trial == 1 ? 1.0f : U(rng);
      // The parameter map is in float: keep its rounding inside the knots' range.
      const double su = std::clamp(m.uOffset + double(m.uScale) * u, net.u.knots[size_t(net.u.order - 1)],
                                   net.u.knots[size_t(net.u.n)]);
      const double sv = std::clamp(m.vOffset + double(m.vScale) * v, net.v.knots[size_t(net.v.order - 1)],
                                   net.v.knots[size_t(net.v.n)]);
      glm::vec3 p;
      s->evaluatePositions(&u, &v, 1, &p);
      const glm::dvec3 truth = reference(net, su, sv);
      EXPECT_LT(glm::length(glm::dvec3(p) - truth), 2e-6) << "at " << su << ", " << sv;
      // Derivatives against central differences of the reference.
      SurfaceSamples d;
      d.resize(1, false);
      s->evaluate(&u, &v, 1, d);
      const double h = 1e-5;
      const glm::dvec3 du = (reference(net, su + h * m.uScale, sv) - reference(net, su - h * m.uScale, sv)) / (2 * h);
      const glm::dvec3 dv = (reference(net, su, sv + h * m.vScale) - reference(net, su, sv - h * m.vScale)) / (2 * h);
      if (u > 0.01f && u < 0.99f && v > 0.01f && v < 0.99f) {
        EXPECT_LT(glm::length(glm::dvec3(d.dPdu[0]) - du), 1e-4 * (1 + glm::length(du)));
        EXPECT_LT(glm::length(glm::dvec3(d.dPdv[0]) - dv), 1e-4 * (1 + glm::length(dv)));
      }
    }
  }
}

TEST(NuPatch, SpansOfAnyOrderMatchTheRecursiveDefinition) {
  std::mt19937 rng(5);
  for (auto [uo, vo, nu, nv] : {std::tuple{2, 2, 3, 4}, std::tuple{3, 4, 5, 6}, std::tuple{4, 4, 7, 5},
                                std::tuple{5, 3, 8, 4}, std::tuple{6, 2, 6, 3}}) {
    const Net net = randomNet(rng, uo, vo, nu, nv);
    const SurfaceList spans = build(net);
    // One Surface per non-empty span.
    auto spansOf = [](const NuPatchDirection& d) {
      size_t count = 0;
      for (int k = d.order - 1; k < d.n; ++k) count += d.knots[size_t(k)] < d.knots[size_t(k + 1)];
      return count;
    };
    EXPECT_EQ(spans.size(), spansOf(net.u) * spansOf(net.v)) << uo << " x " << vo;
    expectMatchesReference(net, spans);
  }
}

TEST(NuPatch, TheRationalCircleIsRound) {
  // The nine-point quadratic circle in u, linear in v from radius 1 to 2: an annulus.
  const double r = std::sqrt(0.5);
  const double circle[9][3] = {{1, 0, 1}, {1, 1, r}, {0, 1, 1}, {-1, 1, r}, {-1, 0, 1},
                               {-1, -1, r}, {0, -1, 1}, {1, -1, r}, {1, 0, 1}};
  Net net;
  net.u = {9, 3, {0, 0, 0, 0.25, 0.25, 0.5, 0.5, 0.75, 0.75, 1, 1, 1}, 0, 1};
  net.v = {2, 2, {0, 0, 1, 1}, 0, 1};
  for (double radius : {1.0, 2.0})
    for (const auto& c : circle) net.Pw.push_back({radius * c[0], radius * c[1], 0, c[2]});
  const SurfaceList spans = build(net);
  ASSERT_EQ(spans.size(), 4u);
  for (const auto& s : spans)
    for (float u = 0; u <= 1; u += 0.0625f)
      for (float v : {0.0f, 1.0f}) {
        glm::vec3 p;
        s->evaluatePositions(&u, &v, 1, &p);
        EXPECT_NEAR(glm::length(p), v == 0 ? 1.0 : 2.0, 1e-6);
      }
  expectMatchesReference(net, spans);
}

TEST(NuPatch, ASingleCubicSpanIsTheBezierPatch) {
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> U(-1, 1);
  Net net;
  net.u = {4, 4, {0, 0, 0, 0, 1, 1, 1, 1}, 0, 1};
  net.v = net.u;
  std::vector<double> P;
  for (int k = 0; k < 16; ++k) {
    net.Pw.push_back({k % 4 + 0.2 * U(rng), k / 4 + 0.2 * U(rng), U(rng), 1});
    P.insert(P.end(), {net.Pw.back().x, net.Pw.back().y, net.Pw.back().z});
  }
  const glm::dmat4 xf = randomTransform(rng);
  const SurfaceList nurbs = build(net, {}, xf);
  SurfaceList bezier;
  makePatch(makeSetup("Patch", xf), "bicubic", params({param("P", P)}), bezier);
  ASSERT_EQ(nurbs.size(), 1u);
  for (float u : {0.0f, 0.2f, 0.7f, 1.0f})
    for (float v : {0.0f, 0.4f, 1.0f}) {
      glm::vec3 a, b;
      nurbs[0]->evaluatePositions(&u, &v, 1, &a);
      bezier[0]->evaluatePositions(&u, &v, 1, &b);
      EXPECT_LT(glm::length(a - b), 2e-5f * (1 + glm::length(b)));
    }
}

TEST(NuPatch, MinAndMaxClipTheSpansAndUVAreKnotParameters) {
  std::mt19937 rng(2);
  Net net = randomNet(rng, 3, 3, 6, 5);
  const double lo = net.u.knots[2], hi = net.u.knots[6];
  net.u.min = lo + 0.3 * (hi - lo);
  net.u.max = lo + 0.8 * (hi - lo);
  const SurfaceList spans = build(net);
  ASSERT_FALSE(spans.empty());
  for (const auto& s : spans) {
    const ShadingGrid g = dice(*s, UvRect{}, 4, 4);
    for (size_t k = 0; k < g.size(); ++k) {
      EXPECT_GE(g.u[k], float(net.u.min) - 1e-6f);
      EXPECT_LE(g.u[k], float(net.u.max) + 1e-6f);
      EXPECT_EQ(g.s[k], g.u[k]);  // default s, t: u, v
    }
  }
  expectMatchesReference(net, spans);
}

TEST(NuPatch, StorageClassesPerSegment) {
  Net net;
  net.u = {4, 3, {0, 0, 0, 1, 2, 2, 2}, 0, 2};  // two segments
  net.v = {2, 2, {0, 0, 1, 1}, 0, 1};           // one
  for (int j = 0; j < 2; ++j)
    for (int i = 0; i < 4; ++i) net.Pw.push_back({double(i), double(j), 0, 1});
  const SurfaceList s = build(net, {param("uniform float fu", {10, 20}), param("varying float fv", {0, 1, 2, 3, 4, 5}),
                                    param("vertex float fx", {0, 1, 2, 3, 0, 1, 2, 3})});
  ASSERT_EQ(s.size(), 2u);
  auto value = [](const Surface& surface, const char* name, float u, float v) {
    float out;
    surface.primvars().find(name)->evaluate(&u, &v, 1, &out);
    return out;
  };
  EXPECT_EQ(value(*s[0], "fu", 0.5f, 0.5f), 10);
  EXPECT_EQ(value(*s[1], "fu", 0.5f, 0.5f), 20);
  EXPECT_NEAR(value(*s[1], "fv", 0, 0), 1, 1e-6);  // varying grid 3 x 2: corners of segment 1 are 1, 2, 4, 5
  EXPECT_NEAR(value(*s[1], "fv", 1, 1), 5, 1e-6);
  // A vertex value that is x follows the surface's x.
  for (const auto& surface : s)
    for (float u : {0.0f, 0.3f, 1.0f}) {
      glm::vec3 p;
      const float v = 0.5f;
      surface->evaluatePositions(&u, &v, 1, &p);
      EXPECT_NEAR(value(*surface, "fx", u, v), p.x, 1e-6);
    }
}

TEST(NuPatch, BoundsContainTheSurfaceAndSplitsShareEdges) {
  std::mt19937 rng(7);
  const Net net = randomNet(rng, 4, 3, 6, 5);
  for (const auto& s : build(net, {}, randomTransform(rng))) {
    expectBoundsContainDicedPoints(*s, rng, 9);
    expectSharedEdgesBitIdentical(*s, rng);
  }
}

TEST(NuPatch, BadInputIsRefusedWithAClearMessage) {
  std::mt19937 rng(1);
  const Net good = randomNet(rng, 3, 3, 4, 4);
  auto with = [&](auto change) {
    Net n = good;
    change(n);
    return [n] { build(n); };
  };
  expectRibError(with([](Net& n) { n.u.order = 1; }), {"test.rib:7:1", "uorder must be between 2 and 31"});
  expectRibError(with([](Net& n) { n.v.n = 2; }), {"nv (2) must be at least vorder (3)"});
  expectRibError(with([](Net& n) { n.u.knots.pop_back(); }), {"uknot: expected 7 knots"});
  expectRibError(with([](Net& n) { std::swap(n.v.knots[2], n.v.knots[3]); }), {"vknot: knots must not decrease"});
  expectRibError(with([](Net& n) { n.u.min = n.u.max; }), {"umin must be less than umax"});
  expectRibError(with([](Net& n) { n.Pw.pop_back(); }), {"\"Pw\"", "expected 64 numbers"});
}

}  // namespace
}  // namespace reyes
