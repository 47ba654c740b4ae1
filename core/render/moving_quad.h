#pragma once
// A micropolygon moving linearly over the shutter (corner c at shutter
// fraction f: open[c] + f * travel[c]) tested at four (or eight) samples'
// times at once, one sample per SIMD lane (SimdLanes).
// Each lane does the float operations of the hider's test of one sample at
// its time, in the same order: the corners at the time, the bound at that
// time, the winding and back-face culling, the convexity test and a convex
// micropolygon's four edge functions (EdgeFunction::make, widen, inside), so
// it gives the same answers. A lane where the micropolygon is not convex at
// its time is handed back for the one-sample test, which splits it into two
// triangles. The branches of the one-sample test, each poorly predicted,
// become one mask per four (or eight) samples.
#include <glm/glm.hpp>

#include "core/render/micropolygon.h"
#include "core/render/simd_lanes.h"

// test<8>() takes 8 lanes: see simd_lanes.h on why GCC's ABI note is silenced.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wpsabi"

namespace reyes {

struct MovingQuadLanes {
  using Lanes = EdgeQuad::Lanes;  // four lanes
  using Mask = EdgeQuad::Mask;

  // Corners a, b, c, d (a to b along u, a to d along v) at shutter open and
  // how far each moves by shutter close.
  float openX[4], openY[4], travelX[4], travelY[4];
  // Per edge (a-b, b-c, c-d, d-a): how far it is widened (a seam's slack), 0: not.
  float widen[4];
  // Culled where winding * cull < 0; 0 culls nothing.
  float cullFront, cullOutside;

  struct Result {
    int inside;   // bit k: lane k's sample is inside the convex micropolygon
    int concave;  // bit k: it passed the bound and culling, but the micropolygon is not convex there
    int positive; // bit k: the winding is positive (the micropolygon's sign is +1)
  };

  // Samples at (x, y) at shutter fractions f, in the lanes of `lanes` (bits),
  // N of them. Always inlined, as SimdLanes requires.
  template <int N = 4>
  __attribute__((always_inline)) Result test(const typename SimdLanes<N>::Float& x, const typename SimdLanes<N>::Float& y,
              const typename SimdLanes<N>::Float& f,
              int lanes) const {
    using L = SimdLanes<N>;
    using F = typename L::Float;
    using M = typename L::Int;
    F cx[4], cy[4];
    for (int c = 0; c < 4; ++c) {
      cx[c] = openX[c] + f * travelX[c];
      cy[c] = openY[c] + f * travelY[c];
    }
    // The bound at the sample's time.
    const F minX = L::min(L::min(cx[0], cx[1]), L::min(cx[2], cx[3]));
    const F maxX = L::max(L::max(cx[0], cx[1]), L::max(cx[2], cx[3]));
    const F minY = L::min(L::min(cy[0], cy[1]), L::min(cy[2], cy[3]));
    const F maxY = L::max(L::max(cy[0], cy[1]), L::max(cy[2], cy[3]));
    const M outside = (x < minX) | (x > maxX) | (y < minY) | (y > maxY);
    // Twice the signed area, as Micropolygon::orient computes it.
    const F bax = cx[1] - cx[0], bay = cy[1] - cy[0], cax = cx[2] - cx[0], cay = cy[2] - cy[0];
    const F dax = cx[3] - cx[0], day = cy[3] - cy[0];
    const F winding = (bax * cay - bay * cax) + (cax * day - cay * dax);
    const M culled = (winding == 0) | (winding * cullFront < 0) | (winding * cullOutside < 0);
    const M positive = winding > 0;
    const F one = F{} + 1.0f;
    const F sign = positive ? one : -one;
    // The turn at each corner: cross(incoming edge, outgoing edge) * sign.
    M convex = M{} - 1;
    for (int c = 0; c < 4; ++c) {
      const int in = (c + 3) % 4, out = (c + 1) % 4;
      const F ix = cx[c] - cx[in], iy = cy[c] - cy[in], ox = cx[out] - cx[c], oy = cy[out] - cy[c];
      convex &= (ix * oy - iy * ox) * sign >= 0;
    }
    // The edges, from corner e to corner e + 1, as EdgeFunction evaluates
    // them: from its canonical first endpoint s along d. With d = q - p from
    // p, the other order's value is exactly the negation of the one from q
    // (IEEE rounding is symmetric; only the sign of a zero can differ, which
    // no comparison below sees), so one product serves both orders.
    M in = M{} - 1;
    const M signBit = M{} + int(0x80000000u);
    for (int e = 0; e < 4; ++e) {
      const int n = (e + 1) % 4;
      const F px = cx[e], py = cy[e], qx = cx[n], qy = cy[n];
      const M sameX = px == qx;
      const M collapsed = sameX & (py == qy);
      const M forward = (px < qx) | (sameX & (py < qy));
      const F dx = qx - px, dy = qy - py;
      const F sx = forward ? px : qx, sy = forward ? py : qy;
      const F w = dx * (y - sy) - dy * (x - sx);
      F v;  // the canonical value: w from p, -w from q
      M bits;
      __builtin_memcpy(&bits, &w, sizeof bits);
      bits ^= ~forward & signBit;
      __builtin_memcpy(&v, &bits, sizeof v);
      const F slack = widen[e] != 0 ? widen[e] * (abs<F, M>(dx) + abs<F, M>(dy)) : F{};
      // The interior is on the positive side when the winding and the canonical direction agree.
      const M interiorPositive = ~(forward ^ positive);
      in &= collapsed | (interiorPositive ? (v >= -slack) : (v < slack));
    }
    const M reached = ~outside & ~culled;
    Result r;
    r.inside = L::bits(reached & convex & in) & lanes;
    r.concave = L::bits(reached & ~convex) & lanes;
    r.positive = L::bits(positive);
    return r;
  }

 private:
  template <class F, class M>
  __attribute__((always_inline)) static F abs(const F& value) {
    F v = value;
    M bits;
    __builtin_memcpy(&bits, &v, sizeof bits);
    bits &= M{} + 0x7fffffff;
    __builtin_memcpy(&v, &bits, sizeof v);
    return v;
  }
};

}  // namespace reyes

#pragma GCC diagnostic pop
