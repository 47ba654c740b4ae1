#pragma once
// Point-in-micropolygon tests. A convex micropolygon is tested with one edge
// function per edge; a shared edge is always evaluated in one canonical
// endpoint order and its sign flipped for the other side, so the two
// micropolygons that share it compute exactly opposite values, and a sample
// exactly on it is given to exactly one of them (the one on the canonical
// left). Collapsed edges (poles, triangles) are skipped.
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <glm/glm.hpp>

namespace reyes {

struct EdgeFunction {
  // Canonical: e(x, y) = dx (y - sy) - dy (x - sx), from endpoint s along d.
  // Written this way (not as a x + b y + c) e is exactly zero at both
  // endpoints, so every edge through a vertex passes exactly through it.
  // No default member initialisers: the hider declares these per
  // micropolygon and make() sets every field.
  float sx, sy, dx, dy;
  float sign;   // +1/-1 to make the inside positive; 0: degenerate, always passes
  float slack;  // > 0: also inside within this (scaled) distance outside the edge

  // Edge from p to q of a polygon whose interior lies on the side of `winding`
  // (the sign of its signed area).
  static EdgeFunction make(const glm::vec2& p, const glm::vec2& q, float winding) {
    EdgeFunction e;
    e.slack = 0;
    if (p == q) {
      e.sx = e.sy = e.dx = e.dy = e.sign = 0;
      return e;
    }
    // Canonical order: lexicographic on (x, y).
    const bool forward = p.x < q.x || (p.x == q.x && p.y < q.y);
    const glm::vec2& s = forward ? p : q;
    const glm::vec2& t = forward ? q : p;
    e.sx = s.x;
    e.sy = s.y;
    e.dx = t.x - s.x;
    e.dy = t.y - s.y;
    // For p -> q with positive winding the interior is on the left, where the
    // directed edge function is positive.
    const float directed = forward ? 1.0f : -1.0f;
    e.sign = winding > 0 ? directed : -directed;
    return e;
  }
  // Inside strictly on the interior side; on the line itself only for the
  // polygon whose interior is on the canonical positive side.
  bool inside(float x, float y) const {
    const float v = dx * (y - sy) - dy * (x - sx);
    return sign > 0 ? v >= -slack : (sign < 0 ? v < slack : true);
  }
  // A grid's outer edge lies on a seam, where the grid on the other side may
  // place its vertices on the same straight line only up to float rounding:
  // widen the edge by `distance` pixels so no sample falls between them.
  void widen(float distance) { slack = distance * (std::abs(dx) + std::abs(dy)); }
};

// The four edge functions of a convex part tested at once, one per SIMD lane
// (GCC and Clang vector extensions, so no instruction set is named): the same
// products and comparisons as EdgeFunction::inside, so the same answers, for
// any finite sample position.
struct EdgeQuad {
  typedef float Lanes __attribute__((vector_size(16)));
  Lanes sx, sy, dx, dy;
  // An edge passes when v >= atLeast (interior on the positive side: -slack)
  // or v < below (negative side: slack). NaN stands for "never": every
  // comparison with it is false.
  Lanes atLeast, below;

  static EdgeQuad make(const EdgeFunction (&e)[4]) {
    constexpr float kNever = std::numeric_limits<float>::quiet_NaN();
    constexpr float kAlways = -std::numeric_limits<float>::infinity();  // v >= -inf: degenerate edges pass
    EdgeQuad q;
    q.sx = Lanes{e[0].sx, e[1].sx, e[2].sx, e[3].sx};
    q.sy = Lanes{e[0].sy, e[1].sy, e[2].sy, e[3].sy};
    q.dx = Lanes{e[0].dx, e[1].dx, e[2].dx, e[3].dx};
    q.dy = Lanes{e[0].dy, e[1].dy, e[2].dy, e[3].dy};
    const Lanes sign{e[0].sign, e[1].sign, e[2].sign, e[3].sign};
    const Lanes slack{e[0].slack, e[1].slack, e[2].slack, e[3].slack};
    const Lanes never = Lanes{} + kNever, always = Lanes{} + kAlways;
    q.atLeast = sign > 0 ? -slack : (sign < 0 ? never : always);
    q.below = sign < 0 ? slack : never;
    return q;
  }
  // Four samples at once, one per lane: all ones where a sample is inside.
  // Each lane computes exactly what inside() computes for its sample.
  typedef int Mask __attribute__((vector_size(16)));
  Mask insideLanes(Lanes x, Lanes y) const {
    Mask in = Mask{} - 1;
    for (int e = 0; e < 4; ++e) {
      const Lanes v = dx[e] * (y - sy[e]) - dy[e] * (x - sx[e]);
      in &= (v >= atLeast[e]) | (v < below[e]);
    }
    return in;
  }
  bool inside(float x, float y) const {
    const Lanes v = dx * (y - sy) - dy * (x - sx);
    const auto pass = (v >= atLeast) | (v < below);  // lanes of all ones or zeros
    // All four lanes pass: the two halves ANDed are all ones.
    uint64_t low, high;
    std::memcpy(&low, &pass, sizeof low);
    std::memcpy(&high, reinterpret_cast<const char*>(&pass) + sizeof low, sizeof high);
    return (low & high) == ~uint64_t(0);
  }
};

}  // namespace reyes
