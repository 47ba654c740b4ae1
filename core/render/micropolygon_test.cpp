#include "core/render/micropolygon.h"

#include <gtest/gtest.h>

#include <random>
#include <vector>

namespace reyes {
namespace {

float cross(glm::vec2 u, glm::vec2 v) { return u.x * v.y - u.y * v.x; }

// Inside test for a convex quad as the hider does it.
bool insideQuad(const glm::vec2 q[4], glm::vec2 p) {
  const float winding = cross(q[0], q[1]) + cross(q[1], q[2]) + cross(q[2], q[3]) + cross(q[3], q[0]);
  if (winding == 0) return false;
  for (int e = 0; e < 4; ++e)
    if (!EdgeFunction::make(q[e], q[(e + 1) % 4], winding).inside(p.x, p.y)) return false;
  return true;
}

// Every sample inside a grid of convex micropolygons (vertices jittered,
// including samples placed exactly on shared edges and vertices) is claimed
// by exactly one micropolygon: no cracks, no double hits.
void checkWatertight(float jitterAmount) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> jitter(-jitterAmount, jitterAmount);
  constexpr int n = 12;
  std::vector<glm::vec2> v((n + 1) * (n + 1));
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      const bool border = i == 0 || j == 0 || i == n || j == n;
      v[j * (n + 1) + i] = glm::vec2(i, j) + (border ? glm::vec2(0) : glm::vec2(jitter(rng), jitter(rng)));
    }
  std::vector<glm::vec2> samples;
  std::uniform_real_distribution<float> inside(0.5f, float(n) - 0.5f);
  for (int k = 0; k < 20000; ++k) samples.push_back({inside(rng), inside(rng)});
  // Samples exactly on vertices and on edge midpoints of axis-aligned edges.
  for (int j = 1; j < n; ++j)
    for (int i = 1; i < n; ++i) samples.push_back(v[j * (n + 1) + i]);
  // Samples on the edges themselves (exactly on them when the grid is regular).
  for (int j = 1; j < n; ++j)
    for (int i = 1; i < n; ++i) {
      samples.push_back({float(i) + 0.5f, float(j)});
      samples.push_back({float(i), float(j) + 0.25f});
    }

  for (const glm::vec2& p : samples) {
    if (p.x <= 0 || p.y <= 0 || p.x >= n || p.y >= n) continue;
    int claims = 0;
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const glm::vec2 q[4] = {v[j * (n + 1) + i], v[j * (n + 1) + i + 1], v[(j + 1) * (n + 1) + i + 1],
                                v[(j + 1) * (n + 1) + i]};
        bool convex = true;
        for (int c = 0; c < 4; ++c)
          convex = convex && cross(q[(c + 1) % 4] - q[c], q[(c + 2) % 4] - q[(c + 1) % 4]) > 0;
        ASSERT_TRUE(convex);
        claims += insideQuad(q, p);
      }
    ASSERT_EQ(claims, 1) << "sample " << p.x << "," << p.y;
  }
}

TEST(Micropolygon, SharedEdgesClaimEachSampleOnceOnARegularGrid) { checkWatertight(0.0f); }
TEST(Micropolygon, SharedEdgesClaimEachSampleOnceOnAJitteredGrid) { checkWatertight(0.2f); }

TEST(Micropolygon, OppositeDirectionsGiveExactlyOppositeSides) {
  const glm::vec2 a(0.1f, 0.3f), b(3.7f, 1.9f);
  const EdgeFunction left = EdgeFunction::make(a, b, 1), right = EdgeFunction::make(b, a, 1);
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> u(-2, 5);
  for (int k = 0; k < 1000; ++k) {
    const float x = u(rng), y = u(rng);
    EXPECT_NE(left.inside(x, y), right.inside(x, y));
  }
  // On the line itself, exactly one side owns the point.
  EXPECT_NE(left.inside(a.x, a.y), right.inside(a.x, a.y));
}

TEST(Micropolygon, CollapsedEdgesAlwaysPass) {
  const EdgeFunction e = EdgeFunction::make({1, 1}, {1, 1}, 1);
  EXPECT_TRUE(e.inside(5, -3));
}

// The packed test gives the four scalar tests' answer for every point: on
// the edges, at the vertices, within the slack, either winding, with
// collapsed edges.
TEST(Micropolygon, PackedEdgesAgreeWithTheScalarTests) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> u(-1, 1);
  int disagreements = 0, insides = 0;
  for (int quad = 0; quad < 2000; ++quad) {
    const glm::vec2 origin(700.0f + 50 * u(rng), 400.0f + 50 * u(rng));  // raster scale, as in the hider
    glm::vec2 q[4];
    for (int k = 0; k < 4; ++k) q[k] = origin + glm::vec2(u(rng), u(rng));
    if (quad % 5 == 0) q[3] = q[2];  // a collapsed edge (a triangle)
    const float winding = quad % 2 ? 1.0f : -1.0f;
    EdgeFunction edges[4];
    for (int e = 0; e < 4; ++e) {
      edges[e] = EdgeFunction::make(q[e], q[(e + 1) % 4], winding);
      if ((quad + e) % 3 == 0) edges[e].widen(2e-4f);
    }
    const EdgeQuad packed = EdgeQuad::make(edges);
    std::vector<glm::vec2> points(q, q + 4);
    for (int e = 0; e < 4; ++e) points.push_back(0.5f * (q[e] + q[(e + 1) % 4]));
    for (int k = 0; k < 40; ++k) points.push_back(origin + glm::vec2(u(rng), u(rng)));
    for (const glm::vec2& p : points) {
      bool scalar = true;
      for (const EdgeFunction& e : edges) scalar = scalar && e.inside(p.x, p.y);
      disagreements += scalar != packed.inside(p.x, p.y);
      insides += scalar;
    }
  }
  EXPECT_EQ(disagreements, 0);
  EXPECT_GT(insides, 1000);  // the test saw both answers
}

}  // namespace
}  // namespace reyes
