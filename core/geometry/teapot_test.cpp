// Geometry "teapot": 32 Bezier patches that close up where they meet (the
// rim, body and bottom quadrants, the lid, the two halves of the handle and
// spout), the classic dimensions, and outward normals.
#include "core/geometry/geometry_test_util.h"
#include "core/geometry/teapot.h"

namespace reyes {
namespace {

using namespace reyes::test;

glm::vec3 at(const Surface& s, float u, float v) {
  glm::vec3 p;
  s.evaluatePositions(&u, &v, 1, &p);
  return p;
}

SurfaceList teapot() {
  SurfaceList out;
  makeTeapot(makeSetup("Geometry"), out);
  return out;
}

// Patches 0-23: six profiles (rim, upper body, lower body, lid knob, lid,
// bottom) of four quadrants; 24-31: handle upper, lower, spout lower, tip,
// each as its -y and +y halves.
TEST(Teapot, ThirtyTwoPatchesThatMeetWhereTheyShouldAndBoundTheClassicShape) {
  const SurfaceList t = teapot();
  ASSERT_EQ(t.size(), 32u);
  const float ts[] = {0.0f, 0.3f, 0.5f, 0.9f, 1.0f};
  auto sameEdge = [&](size_t a, bool aAlongU, float aFixed, size_t b, bool bAlongU, float bFixed, bool reversed) {
    for (float s : ts) {
      const float sb = reversed ? 1 - s : s;
      const glm::vec3 pa = aAlongU ? at(*t[a], s, aFixed) : at(*t[a], aFixed, s);
      const glm::vec3 pb = bAlongU ? at(*t[b], sb, bFixed) : at(*t[b], bFixed, sb);
      EXPECT_LT(glm::length(pa - pb), 1e-5f) << "patches " << a << " and " << b << " at " << s;
    }
  };
  for (size_t profile = 0; profile < 6; ++profile)
    for (size_t q = 0; q < 4; ++q) sameEdge(profile * 4 + q, false, 1, profile * 4 + (q + 1) % 4, false, 0, false);
  for (size_t q = 0; q < 4; ++q) {
    sameEdge(q, true, 1, 4 + q, true, 0, false);       // rim, upper body
    sameEdge(4 + q, true, 1, 8 + q, true, 0, false);   // upper, lower body
    sameEdge(8 + q, true, 1, 20 + q, true, 0, false);  // lower body, bottom
    sameEdge(12 + q, true, 1, 16 + q, true, 0, false); // knob, lid
  }
  for (size_t part = 0; part < 4; ++part) {  // the halves meet at y = 0
    sameEdge(24 + 2 * part, false, 0, 25 + 2 * part, false, 1, false);
    sameEdge(24 + 2 * part, false, 1, 25 + 2 * part, false, 0, false);
  }
  sameEdge(24, true, 1, 26, true, 0, false);  // handle upper, lower
  sameEdge(28, true, 1, 30, true, 0, false);  // spout, tip
  // Standing on z = 0 (the bottom's centre), the knob at 3.15, the body 2
  // wide at z = 0.9, the spout's tip near x = 3.4, the handle's back at -3.
  EXPECT_NEAR(at(*t[20], 0.5f, 1).z, 0, 1e-6);
  EXPECT_NEAR(at(*t[12], 0.5f, 0).z, 3.15, 1e-6);
  EXPECT_NEAR(glm::length(glm::vec2(at(*t[4], 0, 1))), 2.0, 1e-6);
  Bound3 all;
  for (const auto& s : t) {
    const ShadingGrid g = dice(*s, UvRect{}, 9, 9);
    for (size_t k = 0; k < g.size(); ++k) all.extend(g.P[k]);
  }
  EXPECT_NEAR(all.min.z, 0, 1e-6);
  EXPECT_NEAR(all.max.z, 3.15, 1e-6);
  EXPECT_NEAR(all.max.y, 2.0, 1e-3);
  EXPECT_NEAR(all.min.y, -2.0, 1e-3);
  EXPECT_GT(all.max.x, 3.3);
  EXPECT_LT(all.max.x, 3.5);
  EXPECT_LT(all.min.x, -2.7);
  EXPECT_GE(all.min.x, -3.0 - 1e-6);
}

// The body, bottom and lid face away from the axis (or up and down), by
// cross(dPdu, dPdv) under the default Orientation.
TEST(Teapot, NormalsPointOutOfThePot) {
  const SurfaceList t = teapot();
  for (size_t k = 4; k < 12; ++k) {  // the body
    const ShadingGrid g = dice(*t[k], UvRect{}, 5, 5);
    for (size_t i = 0; i < g.size(); ++i) EXPECT_GT(glm::dot(glm::vec2(g.Ng[i]), glm::vec2(g.P[i])), 0) << k;
  }
  for (size_t k = 20; k < 24; ++k) {  // the bottom faces down
    const ShadingGrid g = dice(*t[k], {0.1f, 0.9f, 0.5f, 0.9f}, 5, 5);
    for (size_t i = 0; i < g.size(); ++i) EXPECT_LT(g.Ng[i].z, 0) << k;
  }
  for (size_t k = 16; k < 20; ++k) {  // the lid faces up
    const ShadingGrid g = dice(*t[k], {0.1f, 0.9f, 0.5f, 0.9f}, 5, 5);
    for (size_t i = 0; i < g.size(); ++i) EXPECT_GT(g.Ng[i].z, 0) << k;
  }
  // The handle's and the spout's halves face away from y = 0 in the middle
  // (not the tip, whose lip curls into the spout).
  for (size_t k = 24; k < 30; ++k) {
    const ShadingGrid g = dice(*t[k], {0.4f, 0.6f, 0.3f, 0.7f}, 3, 3);
    for (size_t i = 0; i < g.size(); ++i) EXPECT_GT(g.Ng[i].y * g.P[i].y, 0) << k;
  }
}

}  // namespace
}  // namespace reyes
