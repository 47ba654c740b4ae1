#pragma once
// A micropolygon moving linearly over the shutter (corner c at shutter
// fraction f: open[c] + f * travel[c]) tested at four samples' times at once,
// one sample per SIMD lane (GCC and Clang vector extensions, as EdgeQuad).
// Each lane does the float operations of the hider's test of one sample at
// its time, in the same order: the corners at the time, the bound at that
// time, the winding and back-face culling, the convexity test and a convex
// micropolygon's four edge functions (EdgeFunction::make, widen, inside), so
// it gives the same answers. A lane where the micropolygon is not convex at
// its time is handed back for the one-sample test, which splits it into two
// triangles. The branches of the one-sample test, each poorly predicted,
// become one mask per four samples.
#include <glm/glm.hpp>

#include "core/render/micropolygon.h"

namespace reyes {

struct MovingQuadLanes {
  using Lanes = EdgeQuad::Lanes;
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

  // Samples at (x, y) at shutter fractions f, in the lanes of `lanes` (bits).
  Result test(Lanes x, Lanes y, Lanes f, int lanes) const {
    Lanes cx[4], cy[4];
    for (int c = 0; c < 4; ++c) {
      cx[c] = openX[c] + f * travelX[c];
      cy[c] = openY[c] + f * travelY[c];
    }
    // The bound at the sample's time.
    const Lanes minX = min(min(cx[0], cx[1]), min(cx[2], cx[3])), maxX = max(max(cx[0], cx[1]), max(cx[2], cx[3]));
    const Lanes minY = min(min(cy[0], cy[1]), min(cy[2], cy[3])), maxY = max(max(cy[0], cy[1]), max(cy[2], cy[3]));
    const Mask outside = (x < minX) | (x > maxX) | (y < minY) | (y > maxY);
    // Twice the signed area, as Micropolygon::orient computes it.
    const Lanes bax = cx[1] - cx[0], bay = cy[1] - cy[0], cax = cx[2] - cx[0], cay = cy[2] - cy[0];
    const Lanes dax = cx[3] - cx[0], day = cy[3] - cy[0];
    const Lanes winding = (bax * cay - bay * cax) + (cax * day - cay * dax);
    const Mask culled = (winding == 0) | (winding * cullFront < 0) | (winding * cullOutside < 0);
    const Mask positive = winding > 0;
    const Lanes one = Lanes{} + 1.0f;
    const Lanes sign = positive ? one : -one;
    // The turn at each corner: cross(incoming edge, outgoing edge) * sign.
    Mask convex = Mask{} - 1;
    for (int c = 0; c < 4; ++c) {
      const int in = (c + 3) % 4, out = (c + 1) % 4;
      const Lanes ix = cx[c] - cx[in], iy = cy[c] - cy[in], ox = cx[out] - cx[c], oy = cy[out] - cy[c];
      convex &= (ix * oy - iy * ox) * sign >= 0;
    }
    // The edges, from corner e to corner e + 1, as EdgeFunction evaluates
    // them: from its canonical first endpoint s along d. With d = q - p from
    // p, the other order's value is exactly the negation of the one from q
    // (IEEE rounding is symmetric; only the sign of a zero can differ, which
    // no comparison below sees), so one product serves both orders.
    Mask in = Mask{} - 1;
    const Mask signBit = Mask{} + int(0x80000000u);
    for (int e = 0; e < 4; ++e) {
      const int n = (e + 1) % 4;
      const Lanes px = cx[e], py = cy[e], qx = cx[n], qy = cy[n];
      const Mask sameX = px == qx;
      const Mask collapsed = sameX & (py == qy);
      const Mask forward = (px < qx) | (sameX & (py < qy));
      const Lanes dx = qx - px, dy = qy - py;
      const Lanes sx = forward ? px : qx, sy = forward ? py : qy;
      const Lanes w = dx * (y - sy) - dy * (x - sx);
      Lanes v;  // the canonical value: w from p, -w from q
      Mask bits;
      __builtin_memcpy(&bits, &w, sizeof bits);
      bits ^= ~forward & signBit;
      __builtin_memcpy(&v, &bits, sizeof v);
      const Lanes slack = widen[e] != 0 ? widen[e] * (abs(dx) + abs(dy)) : Lanes{};
      // The interior is on the positive side when the winding and the canonical direction agree.
      const Mask interiorPositive = ~(forward ^ positive);
      in &= collapsed | (interiorPositive ? (v >= -slack) : (v < slack));
    }
    const Mask reached = ~outside & ~culled;
    Result r;
    r.inside = laneBits(reached & convex & in) & lanes;
    r.concave = laneBits(reached & ~convex) & lanes;
    r.positive = laneBits(positive);
    return r;
  }

 private:
  // std::min and std::max lane by lane: (b < a ? b : a) and (a < b ? b : a).
  static Lanes min(Lanes a, Lanes b) { return b < a ? b : a; }
  static Lanes max(Lanes a, Lanes b) { return a < b ? b : a; }
  static Lanes abs(Lanes v) {
    Mask bits;
    __builtin_memcpy(&bits, &v, sizeof bits);
    bits &= Mask{} + 0x7fffffff;
    __builtin_memcpy(&v, &bits, sizeof v);
    return v;
  }
  static int laneBits(Mask m) {
#if defined(__SSE2__)
    return __builtin_ia32_movmskps(reinterpret_cast<Lanes>(m));
#else
    const Mask bits = m & Mask{1, 2, 4, 8};
    return bits[0] | bits[1] | bits[2] | bits[3];
#endif
  }
};

}  // namespace reyes
