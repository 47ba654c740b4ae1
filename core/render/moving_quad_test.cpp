#include "core/render/moving_quad.h"

#include <gtest/gtest.h>

#include <random>
#include <vector>

// Eight-lane values pass through this test's own functions: see
// simd_lanes.h on GCC's ABI note.
#pragma GCC diagnostic ignored "-Wpsabi"

namespace reyes {
namespace {

float cross(glm::vec2 u, glm::vec2 v) { return u.x * v.y - u.y * v.x; }

enum class Answer { Outside, Inside, Concave };

// The hider's test of one sample at its time, written out with the scalar
// EdgeFunction: corners at the time, bound, winding and culling, convexity,
// edges (the order of Micropolygon::setUpForPoint).
Answer oneSample(const MovingQuadLanes& q, float x, float y, float f, bool& positive) {
  glm::vec2 r[4];
  for (int c = 0; c < 4; ++c) r[c] = glm::vec2(q.openX[c], q.openY[c]) + f * glm::vec2(q.travelX[c], q.travelY[c]);
  if (x < std::min(std::min(r[0].x, r[1].x), std::min(r[2].x, r[3].x)) ||
      x > std::max(std::max(r[0].x, r[1].x), std::max(r[2].x, r[3].x)) ||
      y < std::min(std::min(r[0].y, r[1].y), std::min(r[2].y, r[3].y)) ||
      y > std::max(std::max(r[0].y, r[1].y), std::max(r[2].y, r[3].y)))
    return Answer::Outside;
  const glm::vec2 a = r[0], b = r[1], c = r[2], d = r[3];
  const float winding = cross(b - a, c - a) + cross(c - a, d - a);
  positive = winding > 0;
  if (winding == 0) return Answer::Outside;
  if (q.cullFront != 0 && winding * q.cullFront < 0) return Answer::Outside;
  if (q.cullOutside != 0 && winding * q.cullOutside < 0) return Answer::Outside;
  const float sign = winding > 0 ? 1.0f : -1.0f;
  const bool convex = cross(a - d, b - a) * sign >= 0 && cross(b - a, c - b) * sign >= 0 &&
                      cross(c - b, d - c) * sign >= 0 && cross(d - c, a - d) * sign >= 0;
  if (!convex) return Answer::Concave;
  for (int e = 0; e < 4; ++e) {
    EdgeFunction edge = EdgeFunction::make(r[e], r[(e + 1) % 4], winding);
    if (q.widen[e] != 0) edge.widen(q.widen[e]);
    if (!edge.inside(x, y)) return Answer::Outside;
  }
  return Answer::Inside;
}

// Four lanes (and eight) give, lane by lane, the one-sample test's answer: random
// moving quads at raster scale (some collapsed to triangles, some turning
// over or concave during the shutter), culled either way or not, seams
// widened, and samples anywhere near them, exactly on their corners and on
// their edges' midpoints at the sample's time.
TEST(MovingQuadLanes, AgreesWithTheOneSampleTest) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> u(-1, 1), unit(0, 1);
  int disagreements = 0, wideDisagreements = 0, counts[3] = {0, 0, 0}, culledOnly = 0;
  for (int quad = 0; quad < 3000; ++quad) {
    MovingQuadLanes q;
    const glm::vec2 origin(700.0f + 50 * u(rng), 400.0f + 50 * u(rng));
    const float speed = quad % 4 == 0 ? 0.0f : 20.0f;
    for (int c = 0; c < 4; ++c) {
      const glm::vec2 corner = origin + glm::vec2((c == 1 || c == 2) ? 1.0f : 0.0f, c >= 2 ? 1.0f : 0.0f) +
                               0.3f * glm::vec2(u(rng), u(rng));
      q.openX[c] = corner.x, q.openY[c] = corner.y;
      q.travelX[c] = speed * (1 + 0.05f * u(rng)), q.travelY[c] = speed * 0.1f * u(rng);
    }
    if (quad % 7 == 0) {  // a corner that turns the quad over (concave on the way)
      q.travelX[2] = -3.0f, q.travelY[2] = -2.5f;
    }
    if (quad % 5 == 0) {  // collapsed to a triangle: d is c throughout
      q.openX[3] = q.openX[2], q.openY[3] = q.openY[2], q.travelX[3] = q.travelX[2], q.travelY[3] = q.travelY[2];
    }
    for (int e = 0; e < 4; ++e) q.widen[e] = (quad + e) % 3 == 0 ? 2e-4f : 0.0f;
    q.cullFront = quad % 3 == 0 ? 1.0f : (quad % 3 == 1 ? -1.0f : 0.0f);
    q.cullOutside = quad % 11 == 0 ? -q.cullFront : 0.0f;

    std::vector<glm::vec3> points;  // x, y, f
    for (int k = 0; k < 24; ++k) {
      const float f = unit(rng);
      const glm::vec2 at = origin + glm::vec2(f * speed, 0);
      points.push_back({at.x + 0.8f * u(rng) + 0.5f, at.y + 0.8f * u(rng) + 0.5f, f});
      const int c = k % 4, n = (c + 1) % 4;
      const glm::vec2 rc = glm::vec2(q.openX[c], q.openY[c]) + f * glm::vec2(q.travelX[c], q.travelY[c]);
      const glm::vec2 rn = glm::vec2(q.openX[n], q.openY[n]) + f * glm::vec2(q.travelX[n], q.travelY[n]);
      points.push_back({rc.x, rc.y, f});  // on a corner
      const glm::vec2 mid = 0.5f * (rc + rn);
      points.push_back({mid.x, mid.y, f});  // on an edge, up to rounding
    }
    // Eight lanes give the answers of two fours.
    for (size_t first = 0; first + 8 <= points.size(); first += 8) {
      SimdLanes<8>::Float x, y, f;
      for (int k = 0; k < 8; ++k) x[k] = points[first + k].x, y[k] = points[first + k].y, f[k] = points[first + k].z;
      const int lanes = quad % 2 ? 255 : 0b10111011;
      const MovingQuadLanes::Result wide = q.test<8>(x, y, f, lanes);
      for (int half = 0; half < 2; ++half) {
        MovingQuadLanes::Lanes x4, y4, f4;
        for (int k = 0; k < 4; ++k) x4[k] = x[4 * half + k], y4[k] = y[4 * half + k], f4[k] = f[4 * half + k];
        const MovingQuadLanes::Result r = q.test(x4, y4, f4, (lanes >> (4 * half)) & 15);
        wideDisagreements += ((wide.inside >> (4 * half)) & 15) != r.inside;
        wideDisagreements += ((wide.concave >> (4 * half)) & 15) != r.concave;
        wideDisagreements += ((wide.positive >> (4 * half)) & 15) != r.positive;
      }
    }
    for (size_t first = 0; first + 4 <= points.size(); first += 4) {
      MovingQuadLanes::Lanes x, y, f;
      for (int k = 0; k < 4; ++k) x[k] = points[first + k].x, y[k] = points[first + k].y, f[k] = points[first + k].z;
      const int lanes = quad % 2 ? 15 : 0b1011;
      const MovingQuadLanes::Result r = q.test(x, y, f, lanes);
      for (int k = 0; k < 4; ++k) {
        bool positive = false;
        const Answer expected = (lanes >> k) & 1 ? oneSample(q, x[k], y[k], f[k], positive) : Answer::Outside;
        const Answer got =
            (r.inside >> k) & 1 ? Answer::Inside : ((r.concave >> k) & 1 ? Answer::Concave : Answer::Outside);
        disagreements += got != expected;
        if (got == Answer::Inside) disagreements += bool((r.positive >> k) & 1) != positive;
        counts[int(expected)]++;
        // Outside only for being culled: the culling was what decided.
        if (expected == Answer::Outside && (lanes >> k) & 1) {
          MovingQuadLanes open = q;
          open.cullFront = open.cullOutside = 0;
          bool unused;
          culledOnly += oneSample(open, x[k], y[k], f[k], unused) != Answer::Outside;
        }
      }
    }
  }
  EXPECT_EQ(disagreements, 0);
  EXPECT_EQ(wideDisagreements, 0);
  // The test saw every answer, and culling deciding some.
  EXPECT_GT(counts[int(Answer::Inside)], 5000);
  EXPECT_GT(counts[int(Answer::Outside)], 5000);
  EXPECT_GT(counts[int(Answer::Concave)], 100);
  EXPECT_GT(culledOnly, 1000);
}

}  // namespace
}  // namespace reyes
