// Ken Perlin's improved noise (2002): a hashed gradient on the integer
// lattice, blended with the quintic fade curve.
#include "core/sl/noise.h"

#include <cmath>
#include <cstdint>

namespace reyes::sl {

namespace {

uint32_t hash3(int x, int y, int z) {
  uint32_t h = uint32_t(x) * 0x8da6b343u ^ uint32_t(y) * 0xd8163841u ^ uint32_t(z) * 0xcb1ab31fu;
  h ^= h >> 13;
  h *= 0x5bd1e995u;
  h ^= h >> 15;
  return h;
}

float grad(uint32_t h, float x, float y, float z) {
  switch (h & 15u) {
    case 0: return x + y;
    case 1: return -x + y;
    case 2: return x - y;
    case 3: return -x - y;
    case 4: return x + z;
    case 5: return -x + z;
    case 6: return x - z;
    case 7: return -x - z;
    case 8: return y + z;
    case 9: return -y + z;
    case 10: return y - z;
    case 11: return -y - z;
    case 12: return x + y;
    case 13: return -x + y;
    case 14: return -y + z;
    default: return -y - z;
  }
}

float fade(float t) { return t * t * t * (t * (t * 6.0f - 15.0f) + 10.0f); }
float lerp(float t, float a, float b) { return a + t * (b - a); }
int wrap(int i, int period) {
  if (period <= 0) return i;
  int r = i % period;
  return r < 0 ? r + period : r;
}

}  // namespace

float perlinNoise(float x, float y, float z, int px, int py, int pz) {
  if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z)) return 0.5f;
  const float fx = std::floor(x), fy = std::floor(y), fz = std::floor(z);
  const int ix = int(fx), iy = int(fy), iz = int(fz);
  x -= fx;
  y -= fy;
  z -= fz;
  const float u = fade(x), v = fade(y), w = fade(z);
  auto g = [&](int dx, int dy, int dz) {
    return grad(hash3(wrap(ix + dx, px), wrap(iy + dy, py), wrap(iz + dz, pz)), x - float(dx), y - float(dy),
                z - float(dz));
  };
  const float n = lerp(w, lerp(v, lerp(u, g(0, 0, 0), g(1, 0, 0)), lerp(u, g(0, 1, 0), g(1, 1, 0))),
                       lerp(v, lerp(u, g(0, 0, 1), g(1, 0, 1)), lerp(u, g(0, 1, 1), g(1, 1, 1))));
  // n lies within about [-1, 1].
  const float r = 0.5f + 0.5f * n;
  return r < 0.0f ? 0.0f : r > 1.0f ? 1.0f : r;
}

float cellNoise(float x, float y, float z) {
  if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z)) return 0.0f;
  const uint32_t h = hash3(int(std::floor(x)), int(std::floor(y)), int(std::floor(z)));
  return float(h >> 8) * (1.0f / 16777216.0f);
}

}  // namespace reyes::sl
