#include "core/sl/builtins.h"
#include "core/sl/message_builtins.h"
#include "core/sl/query_builtins.h"
#include "core/sl/texture_builtins.h"

#include <algorithm>
#include <deque>
#include <cmath>
#include <cstring>
#include <limits>
#include <map>
#include <mutex>
#include <string_view>
#include <unordered_map>

#include <glm/gtc/type_ptr.hpp>

#include "core/shading/derivatives.h"
#include "core/shading/illuminance.h"
#include "core/shading/shader.h"
#include "core/sl/noise.h"

namespace reyes::sl {

Base baseOfCode(char code) {
  switch (code) {
    case 'f': return Base::Float;
    case 'c': return Base::Color;
    case 'p': return Base::Point;
    case 'v': return Base::Vector;
    case 'n': return Base::Normal;
    case 'm': return Base::Matrix;
    case 's': return Base::String;
    case 'A': return Base::Float;  // a float array (textureinfo's "resolution", option's "Format")
    default: return Base::Void;
  }
}

namespace {

using A = float* const*;
constexpr float kPi = 3.14159265358979f;

// ---- grid helpers ----
std::vector<glm::vec3> triples(Machine& M, int32_t r) {
  const size_t n = M.size();
  const float *x = M.ptr(r, 0, 0), *y = M.ptr(r, 0, 1), *z = M.ptr(r, 0, 2);
  if (!M.vstep(r)) return std::vector<glm::vec3>(n, glm::vec3(x[0], y[0], z[0]));
  std::vector<glm::vec3> out(n);
  for (size_t i = 0; i < n; ++i) out[i] = glm::vec3(x[i], y[i], z[i]);
  return out;
}
std::vector<float> floats(Machine& M, int32_t r) {
  std::vector<float> out(M.size());
  const size_t vs = M.vstep(r);
  const float* x = M.ptr(r);
  for (size_t i = 0; i < M.size(); ++i) out[i] = x[i * vs];
  return out;
}
// v into register r where the run flag is set (a uniform r: the last such vertex's value).
void store(Machine& M, int32_t r, const std::vector<glm::vec3>& v, const Mask& m) {
  const size_t n = M.size();
  float *x = M.ptr(r, 0, 0), *y = M.ptr(r, 0, 1), *z = M.ptr(r, 0, 2);
  if (!M.vstep(r)) {
    for (size_t i = n; i-- > 0;)
      if (m[i]) {
        x[0] = v[i].x, y[0] = v[i].y, z[0] = v[i].z;
        break;
      }
    return;
  }
  for (size_t i = 0; i < n; ++i)
    if (m[i]) x[i] = v[i].x, y[i] = v[i].y, z[i] = v[i].z;
}
void store(Machine& M, int32_t r, const std::vector<float>& v, const Mask& m) {
  const size_t vs = M.vstep(r);
  float* d = M.ptr(r);
  for (size_t i = 0; i < M.size(); ++i)
    if (m[i]) d[i * vs] = v[i];
}

// Lights are computed once per grid with the shader's own run flags, before
// any function narrows them; then the function runs with the current flags.
struct LightScope {
  ShadingContext& ctx;
  std::vector<uint8_t> saved;
  LightScope(ShadingContext& c, const Mask& m) : ctx(c), saved(c.runFlags()) {
    for (size_t k = 0; k < ctx.lights().size(); ++k) ctx.light(k);
    ctx.runFlags() = m;
  }
  ~LightScope() { ctx.runFlags() = saved; }
};

// A varying triple result, summed in place over the lights where the run flag
// is set: the sums ambient(), diffuse() and specular() over the lights'
// L and Cl (the per-vertex arithmetic of core/shading/illuminance.h).
// A uniform result register gets the last run vertex's sum (as store()).
struct Sum3 {
  Machine& M;
  int32_t r;
  std::vector<float> scratch;  // for a uniform r
  float *x, *y, *z;
  Sum3(Machine& machine, int32_t reg, const Mask& m) : M(machine), r(reg) {
    if (M.vstep(r)) {
      x = M.ptr(r, 0, 0), y = M.ptr(r, 0, 1), z = M.ptr(r, 0, 2);
    } else {
      scratch.resize(3 * M.size());
      x = scratch.data(), y = x + M.size(), z = y + M.size();
    }
    if (M.allRunning()) {
      for (float* c : {x, y, z}) std::fill(c, c + M.size(), 0.0f);
      return;
    }
    for (size_t i = 0; i < m.size(); ++i)
      if (m[i]) x[i] = y[i] = z[i] = 0.0f;
  }
  void add(size_t i, const glm::vec3& v) { x[i] += v.x, y[i] += v.y, z[i] += v.z; }
  void finish(const Mask& m) {
    if (scratch.empty()) return;
    std::vector<glm::vec3> v(M.size());
    for (size_t i = 0; i < v.size(); ++i) v[i] = glm::vec3(x[i], y[i], z[i]);
    store(M, r, v, m);
  }
};
// safeNormalize of a triple register at every vertex, as three arrays (a
// loop the compiler vectorizes, with safeNormalize's operations).
struct UnitTriples {
  std::vector<float> x, y, z;
  UnitTriples(Machine& M, int32_t r) : x(M.size()), y(M.size()), z(M.size()) {
    const size_t n = M.size();
    const float *px = M.ptr(r, 0, 0), *py = M.ptr(r, 0, 1), *pz = M.ptr(r, 0, 2);
    if (!M.vstep(r)) {
      const glm::vec3 v = safeNormalize(glm::vec3(px[0], py[0], pz[0]));
      std::fill(x.begin(), x.end(), v.x), std::fill(y.begin(), y.end(), v.y), std::fill(z.begin(), z.end(), v.z);
      return;
    }
    for (size_t i = 0; i < n; ++i) {
      const float X = px[i], Y = py[i], Z = pz[i];
      const float len2 = X * X + Y * Y + Z * Z;
      const bool ok = len2 > 1e-30f && len2 <= std::numeric_limits<float>::max();
      const float s = 1.0f / std::sqrt(len2);
      x[i] = ok ? X * s : 0.0f, y[i] = ok ? Y * s : 0.0f, z[i] = ok ? Z * s : 0.0f;
    }
  }
  glm::vec3 operator[](size_t i) const { return glm::vec3(x[i], y[i], z[i]); }
};

void gAmbient(Machine& M, const Instruction& in, const Mask& m) {
  ShadingContext* ctx = M.env().shading;
  Sum3 out(M, in.dst, m);
  if (!ctx) return out.finish(m);
  LightScope scope(*ctx, m);
  for (size_t k = 0; k < ctx->lights().size(); ++k) {
    if (!ctx->lights()[k] || !ctx->lights()[k]->isAmbient()) continue;
    const auto& light = ctx->light(k);
    for (size_t i = 0; i < m.size(); ++i)
      if (m[i]) out.add(i, light.Cl[i]);
  }
  out.finish(m);
}
void gDiffuse(Machine& M, const Instruction& in, const Mask& m) {
  ShadingContext* ctx = M.env().shading;
  if (!ctx) return Sum3(M, in.dst, m).finish(m);
  const UnitTriples N(M, in.args[0]);
  LightScope scope(*ctx, m);
  Sum3 out(M, in.dst, m);
  for (size_t k = 0; k < ctx->lights().size(); ++k) {
    if (!ctx->lights()[k] || ctx->lights()[k]->isAmbient()) continue;
    const auto& light = ctx->light(k);
    for (size_t i = 0; i < m.size(); ++i) {
      if (!m[i]) continue;
      const float c = glm::dot(safeNormalize(light.L[i]), N[i]);
      if (c > 0.0f) out.add(i, light.Cl[i] * c);
    }
  }
  out.finish(m);
}
void gSpecular(Machine& M, const Instruction& in, const Mask& m) {
  ShadingContext* ctx = M.env().shading;
  if (!ctx) return Sum3(M, in.dst, m).finish(m);
  const UnitTriples N(M, in.args[0]);
  const UnitTriples V(M, in.args[1]);
  const float* rough = M.ptr(in.args[2]);
  const size_t rs = M.vstep(in.args[2]);
  const float uniformExponent = specularExponent(std::max(rough[0], 0.0f));
  LightScope scope(*ctx, m);
  Sum3 out(M, in.dst, m);
  for (size_t k = 0; k < ctx->lights().size(); ++k) {
    if (!ctx->lights()[k] || ctx->lights()[k]->isAmbient()) continue;
    const auto& light = ctx->light(k);
    for (size_t i = 0; i < m.size(); ++i) {
      if (!m[i]) continue;
      const glm::vec3 Ln = safeNormalize(light.L[i]);
      if (!(glm::dot(Ln, N[i]) > 0.0f)) continue;  // outside illuminance(P, N, PI/2)
      const float exponent = rs ? specularExponent(std::max(rough[i], 0.0f)) : uniformExponent;
      const float b = specularbrdf(Ln, N[i], V[i], exponent);
      if (b > 0.0f) out.add(i, light.Cl[i] * b);
    }
  }
  out.finish(m);
}
void gPhong(Machine& M, const Instruction& in, const Mask& m) {
  std::vector<glm::vec3> out(M.size(), glm::vec3(0.0f));
  if (ShadingContext* ctx = M.env().shading) {
    auto N = triples(M, in.args[0]);
    auto V = triples(M, in.args[1]);
    auto size = floats(M, in.args[2]);
    LightScope scope(*ctx, m);
    for (size_t k = 0; k < ctx->lights().size(); ++k) {
      if (!ctx->lights()[k] || ctx->lights()[k]->isAmbient()) continue;
      const auto& light = ctx->light(k);
      for (size_t i = 0; i < M.size(); ++i) {
        if (!m[i]) continue;
        const glm::vec3 n = safeNormalize(N[i]), Ln = safeNormalize(light.L[i]);
        if (!(glm::dot(Ln, n) > 0.0f)) continue;
        const glm::vec3 I = -safeNormalize(V[i]);
        const glm::vec3 R = I - 2.0f * glm::dot(I, n) * n;
        const float c = glm::dot(R, Ln);
        if (c > 0.0f) out[i] += light.Cl[i] * std::pow(c, size[i]);
      }
    }
  }
  store(M, in.dst, out, m);
}

// ---- derivatives ----
void gDuDv(Machine& M, const Instruction& in, const Mask& m, bool isU) {
  const ShadingGrid* g = M.env().grid;
  const bool triple = M.program().regs[size_t(in.args[0])].components() == 3;
  if (!g || g->size() != M.size() || M.vstep(in.args[0]) == 0) {
    if (triple) store(M, in.dst, std::vector<glm::vec3>(M.size(), glm::vec3(0.0f)), m);
    else store(M, in.dst, std::vector<float>(M.size(), 0.0f), m);
    return;
  }
  if (triple) {
    auto x = triples(M, in.args[0]);
    std::vector<glm::vec3> out(M.size());
    if (isU) Du(*g, x, out, m);
    else Dv(*g, x, out, m);
    store(M, in.dst, out, m);
  } else {
    auto x = floats(M, in.args[0]);
    std::vector<float> out(M.size());
    if (isU) Du(*g, x, out, m);
    else Dv(*g, x, out, m);
    store(M, in.dst, out, m);
  }
}
void gDu(Machine& M, const Instruction& in, const Mask& m) { gDuDv(M, in, m, true); }
// Deriv(num, den) = Du(num)/Du(den) + Dv(num)/Dv(den), a term left out where its denominator is 0.
void gDeriv(Machine& M, const Instruction& in, const Mask& m) {
  const ShadingGrid* g = M.env().grid;
  std::vector<float> out(M.size(), 0.0f);
  if (g && g->size() == M.size() && M.vstep(in.args[0]) != 0 && M.vstep(in.args[1]) != 0) {
    auto num = floats(M, in.args[0]), den = floats(M, in.args[1]);
    std::vector<float> nu(M.size()), nv(M.size()), du(M.size()), dv(M.size());
    Du(*g, num, nu);
    Dv(*g, num, nv);
    Du(*g, den, du);
    Dv(*g, den, dv);
    for (size_t i = 0; i < out.size(); ++i)
      out[i] = (du[i] != 0.0f ? nu[i] / du[i] : 0.0f) + (dv[i] != 0.0f ? nv[i] / dv[i] : 0.0f);
  }
  store(M, in.dst, out, m);
}
void gDv(Machine& M, const Instruction& in, const Mask& m) { gDuDv(M, in, m, false); }

// dP/du x dP/dv, oriented like Ng (the grid knows no handedness of its own).
std::vector<glm::vec3> normalOf(Machine& M, int32_t reg, const Mask& m, bool scaled) {
  const ShadingGrid* g = M.env().grid;
  std::vector<glm::vec3> out(M.size(), glm::vec3(0.0f));
  if (!g || g->size() != M.size()) return out;
  auto P = triples(M, reg);
  std::vector<glm::vec3> du(M.size()), dv(M.size());
  Du(*g, P, du);
  Dv(*g, P, dv);
  double agree = 0.0;
  for (size_t i = 0; i < M.size(); ++i) {
    out[i] = glm::cross(du[i], dv[i]);
    if (scaled) out[i] *= (g->du > 0 ? g->du : 1.0f) * (g->dv > 0 ? g->dv : 1.0f);
    if (g->Ng.present()) agree += double(glm::dot(out[i], g->Ng[i]));
  }
  if (agree < 0.0)
    for (auto& n : out) n = -n;
  return out;
}
void gCalculatenormal(Machine& M, const Instruction& in, const Mask& m) {
  store(M, in.dst, normalOf(M, in.args[0], m, false), m);
}
// depth(P): camera-space z from the near clipping plane (0) to the far one (1).
void gDepth(Machine& M, const Instruction& in, const Mask& m) {
  const size_t vs = M.vstep(in.args[0]);
  const float* z = M.ptr(in.args[0], 0, 2);
  const double near = M.env().nearClip, far = M.env().farClip;
  const double span = far > near ? far - near : 1.0;
  std::vector<float> out(M.size());
  for (size_t i = 0; i < out.size(); ++i) out[i] = float((double(z[i * vs]) - near) / span);
  store(M, in.dst, out, m);
}
void gArea(Machine& M, const Instruction& in, const Mask& m) {
  auto n = normalOf(M, in.args[0], m, true);
  std::vector<float> a(M.size());
  for (size_t i = 0; i < a.size(); ++i) a[i] = glm::length(n[i]);
  store(M, in.dst, a, m);
}

// ---- spaces ----
bool cameraFrom(Machine& M, const Instruction& in, const std::string& space, glm::dmat4& out) {
  if (space == "current" || space == "camera" || space.empty()) {
    out = glm::dmat4(1.0);
    return true;
  }
  if (space == "shader") {
    out = M.env().cameraFromShader;
    return true;
  }
  if (space == "world") {
    out = M.env().cameraFromWorld;
    return true;
  }
  if (space == "object") {
    // The shaded primitive's; a light (or a grid of no primitive) has none
    // but its own, where it was declared.
    const ShadingContext* ctx = M.env().shading;
    out = ctx && ctx->cameraFromObject() ? *ctx->cameraFromObject() : M.env().cameraFromShader;
    return true;
  }
  if (M.env().namedSpace && M.env().namedSpace(space, out)) return true;
  M.fail(in, "unknown coordinate system \"" + space + "\"; the identity is used");
  out = glm::dmat4(1.0);
  return false;
}

enum class Kind { Point, Vector, Normal };
void applyTransform(Machine& M, const Instruction& in, const Mask& m, const glm::dmat4& T, int32_t src, Kind kind) {
  const glm::dmat4 N = glm::transpose(glm::inverse(T));
  auto v = triples(M, src);
  for (size_t i = 0; i < v.size(); ++i) {
    const glm::dvec3 x(v[i]);
    glm::dvec3 r;
    if (kind == Kind::Point) {
      const glm::dvec4 h = T * glm::dvec4(x, 1.0);
      r = glm::dvec3(h) / (h.w != 0.0 ? h.w : 1.0);
    } else if (kind == Kind::Vector) {
      r = glm::dmat3(T) * x;
    } else {
      r = glm::dmat3(N) * x;
    }
    v[i] = glm::vec3(r);
  }
  store(M, in.dst, v, m);
}
template <Kind K>
void gTransformTo(Machine& M, const Instruction& in, const Mask& m) {
  glm::dmat4 c;
  cameraFrom(M, in, M.str(in.args[0]), c);
  applyTransform(M, in, m, glm::inverse(c), in.args[1], K);
}
template <Kind K>
void gTransformFromTo(Machine& M, const Instruction& in, const Mask& m) {
  glm::dmat4 from, to;
  cameraFrom(M, in, M.str(in.args[0]), from);
  cameraFrom(M, in, M.str(in.args[1]), to);
  applyTransform(M, in, m, glm::inverse(to) * from, in.args[2], K);
}
// A Shading Language matrix is row-major with row vectors, which is GLM's
// column-major storage with column vectors.
glm::dmat4 matrixAt(Machine& M, int32_t r) {
  glm::dmat4 out;
  double* p = glm::value_ptr(out);
  for (int k = 0; k < 16; ++k) p[k] = M.ptr(r, 0, k)[0];
  return out;
}
template <Kind K>
void gTransformMatrix(Machine& M, const Instruction& in, const Mask& m) {
  applyTransform(M, in, m, matrixAt(M, in.args[0]), in.args[1], K);
}
void gMatrixFrom(Machine& M, const Instruction& in, const Mask& m) {
  glm::dmat4 c;
  cameraFrom(M, in, M.str(in.args[0]), c);
  const glm::dmat4 r = c * matrixAt(M, in.args[1]);
  const double* p = glm::value_ptr(r);
  for (int k = 0; k < 16; ++k) M.ptr(in.dst, 0, k)[0] = float(p[k]);
}

// ---- colour spaces ----
glm::vec3 hsvToRgb(glm::vec3 c) {
  // A hue that is not finite (NaN, +-Inf) has no sector: the result is NaN,
  // caught like any other by the renderer's guard (and never cast to int).
  if (!std::isfinite(c.x)) return glm::vec3(std::numeric_limits<float>::quiet_NaN());
  float h = c.x - std::floor(c.x), s = c.y, v = c.z;
  if (s <= 0.0f) return glm::vec3(v);
  h *= 6.0f;
  const int i = int(h) % 6;
  const float f = h - float(int(h)), p = v * (1 - s), q = v * (1 - s * f), t = v * (1 - s * (1 - f));
  switch (i) {
    case 0: return {v, t, p};
    case 1: return {q, v, p};
    case 2: return {p, v, t};
    case 3: return {p, q, v};
    case 4: return {t, p, v};
    default: return {v, p, q};
  }
}
glm::vec3 rgbToHsv(glm::vec3 c) {
  const float mx = std::max({c.x, c.y, c.z}), mn = std::min({c.x, c.y, c.z}), d = mx - mn;
  float h = 0.0f;
  const float s = mx > 0.0f ? d / mx : 0.0f;
  if (d > 0.0f) {
    if (mx == c.x) h = (c.y - c.z) / d;
    else if (mx == c.y) h = 2.0f + (c.z - c.x) / d;
    else h = 4.0f + (c.x - c.y) / d;
    h /= 6.0f;
    if (h < 0.0f) h += 1.0f;
  }
  return {h, s, mx};
}
glm::vec3 hslToRgb(glm::vec3 c) {
  const float h = c.x, s = c.y, l = c.z;
  const float v = l <= 0.5f ? l * (1 + s) : l + s - l * s;
  if (v <= 0.0f) return glm::vec3(0.0f);
  const float sv = (v - l) / v;
  return hsvToRgb({h, sv, v});
}
glm::vec3 rgbToHsl(glm::vec3 c) {
  const float mx = std::max({c.x, c.y, c.z}), mn = std::min({c.x, c.y, c.z});
  const float l = 0.5f * (mx + mn);
  const glm::vec3 hsv = rgbToHsv(c);
  float s = 0.0f;
  if (mx > mn) s = l <= 0.5f ? (mx - mn) / (mx + mn) : (mx - mn) / (2.0f - mx - mn);
  return {hsv.x, s, l};
}
// Rec. 709 primaries, D65 white.
const glm::mat3 kXyzFromRgb = glm::transpose(glm::mat3(0.412453f, 0.357580f, 0.180423f, 0.212671f, 0.715160f,
                                                       0.072169f, 0.019334f, 0.119193f, 0.950227f));
const glm::mat3 kYiqFromRgb =
    glm::transpose(glm::mat3(0.299f, 0.587f, 0.114f, 0.596f, -0.275f, -0.321f, 0.212f, -0.523f, 0.311f));

bool toRgb(const std::string& space, glm::vec3 c, glm::vec3& out) {
  if (space == "rgb") out = c;
  else if (space == "hsv") out = hsvToRgb(c);
  else if (space == "hsl") out = hslToRgb(c);
  else if (space == "XYZ" || space == "xyz") out = glm::inverse(kXyzFromRgb) * c;
  else if (space == "YIQ") out = glm::inverse(kYiqFromRgb) * c;
  else if (space == "xyY") {
    const float Y = c.z, X = c.y > 0 ? c.x * Y / c.y : 0.0f, Z = c.y > 0 ? (1 - c.x - c.y) * Y / c.y : 0.0f;
    out = glm::inverse(kXyzFromRgb) * glm::vec3(X, Y, Z);
  } else return false;
  return true;
}
bool fromRgb(const std::string& space, glm::vec3 c, glm::vec3& out) {
  if (space == "rgb") out = c;
  else if (space == "hsv") out = rgbToHsv(c);
  else if (space == "hsl") out = rgbToHsl(c);
  else if (space == "XYZ" || space == "xyz") out = kXyzFromRgb * c;
  else if (space == "YIQ") out = kYiqFromRgb * c;
  else if (space == "xyY") {
    const glm::vec3 x = kXyzFromRgb * c;
    const float s = x.x + x.y + x.z;
    out = s > 0 ? glm::vec3(x.x / s, x.y / s, x.y) : glm::vec3(0.0f);
  } else return false;
  return true;
}
void colorConvert(Machine& M, const Instruction& in, const Mask& m, const std::string& from, const std::string& to,
                  int32_t src) {
  auto v = triples(M, src);
  bool ok = true;
  for (auto& c : v) {
    glm::vec3 rgb;
    ok = ok && toRgb(from, c, rgb) && fromRgb(to, rgb, c);
  }
  if (!ok) M.fail(in, "unknown colour space \"" + (toRgb(from, {}, v[0]) ? to : from) + "\"");
  store(M, in.dst, v, m);
}
void gColorFrom(Machine& M, const Instruction& in, const Mask& m) {
  colorConvert(M, in, m, M.str(in.args[0]), "rgb", in.args[1]);
}
void gCtransformTo(Machine& M, const Instruction& in, const Mask& m) {
  colorConvert(M, in, m, "rgb", M.str(in.args[0]), in.args[1]);
}
void gCtransformFromTo(Machine& M, const Instruction& in, const Mask& m) {
  colorConvert(M, in, m, M.str(in.args[0]), M.str(in.args[1]), in.args[2]);
}

// ---- strings ----
std::string formatString(Machine& M, const Instruction& in, size_t first, size_t vertex) {
  const std::string& f = M.str(in.args[0]);
  std::string out;
  size_t arg = first;
  for (size_t k = 0; k < f.size(); ++k) {
    if (f[k] != '%' || k + 1 >= f.size()) {
      out += f[k];
      continue;
    }
    const char c = f[++k];
    if (c == '%') {
      out += '%';
      continue;
    }
    if (arg >= in.args.size()) {
      out += '%';
      out += c;
      continue;
    }
    const int32_t r = in.args[arg++];
    const Register& R = M.program().regs[size_t(r)];
    char buf[64];
    if (R.type.base == Base::String) {
      out += M.str(r);
    } else {
      for (int comp = 0; comp < R.components(); ++comp) {
        std::snprintf(buf, sizeof buf, "%g", double(M.ptr(r, 0, comp)[vertex * M.vstep(r)]));
        out += (comp ? " " : "") + std::string(buf);
      }
    }
  }
  return out;
}
void gFormat(Machine& M, const Instruction& in, const Mask& m) { M.str(in.dst) = formatString(M, in, 1, 0); }
void gConcat(Machine& M, const Instruction& in, const Mask& m) {
  std::string out;
  for (int32_t a : in.args) out += M.str(a);
  M.str(in.dst) = out;
}
void gShadername(Machine& M, const Instruction& in, const Mask& m) { M.str(in.dst) = M.program().name; }
void gMatch(Machine& M, const Instruction& in, const Mask& m) {
  // A substring test: the regular-expression syntax of match() is not supported yet.
  M.ptr(in.dst)[0] = float(M.str(in.args[1]).find(M.str(in.args[0])) != std::string::npos);
}
void gPrintf(Machine& M, const Instruction& in, const Mask& m) {
  if (!M.env().print) return;
  for (size_t i = 0; i < M.size(); ++i) {
    if (!m[i]) continue;
    M.env().print(formatString(M, in, 1, i));
    bool varying = false;
    for (size_t k = 1; k < in.args.size(); ++k) varying |= M.vstep(in.args[k]) != 0;
    if (!varying) break;
  }
}

void gRandom(Machine& M, const Instruction& in, const Mask& m) {
  // Seeded by the vertex's position, so a grid shades the same wherever it is rendered.
  const ShadingGrid* g = M.env().grid;
  const Register& D = M.program().regs[size_t(in.dst)];
  for (int c = 0; c < D.components(); ++c) {
    float* d = M.ptr(in.dst, 0, c);
    for (size_t i = 0; i < M.size(); ++i) {
      if (!m[i]) continue;
      glm::vec3 p = g && g->P.present() && g->size() == M.size() ? g->P[i] : glm::vec3(float(i));
      d[i * M.vstep(in.dst)] = cellNoise(p.x * 7919.0f + float(c) * 13.0f, p.y * 7919.0f, p.z * 7919.0f);
    }
  }
}

// normalize() and faceforward(N, I) over the grid's registers as they are.
void gNormalize(Machine& M, const Instruction& in, const Mask& m) {
  const int32_t a = in.args[0], d = in.dst;
  const size_t avs = M.vstep(a), dvs = M.vstep(d), count = dvs ? M.size() : 1;
  const float *x = M.ptr(a, 0, 0), *y = M.ptr(a, 0, 1), *z = M.ptr(a, 0, 2);
  float *dx = M.ptr(d, 0, 0), *dy = M.ptr(d, 0, 1), *dz = M.ptr(d, 0, 2);
  if (avs && dvs && M.allRunning()) {
    // safeNormalize, in a form the compiler vectorizes.
    for (size_t i = 0; i < count; ++i) {
      const float X = x[i], Y = y[i], Z = z[i];
      const float len2 = X * X + Y * Y + Z * Z;
      const bool ok = len2 > 1e-30f && len2 <= std::numeric_limits<float>::max();
      const float s = 1.0f / std::sqrt(len2);
      dx[i] = ok ? X * s : 0.0f, dy[i] = ok ? Y * s : 0.0f, dz[i] = ok ? Z * s : 0.0f;
    }
    return;
  }
  for (size_t i = 0; i < count; ++i) {
    if (dvs && !m[i]) continue;
    const glm::vec3 v = safeNormalize(glm::vec3(x[i * avs], y[i * avs], z[i * avs]));
    dx[i] = v.x, dy[i] = v.y, dz[i] = v.z;
  }
}
// faceforward(N, I) uses Ng as the reference.
void gFaceforward(Machine& M, const Instruction& in, const Mask& m) {
  const int32_t n = in.args[0], e = in.args[1], d = in.dst;
  const size_t nvs = M.vstep(n), evs = M.vstep(e), dvs = M.vstep(d), count = dvs ? M.size() : 1;
  const float *nx = M.ptr(n, 0, 0), *ny = M.ptr(n, 0, 1), *nz = M.ptr(n, 0, 2);
  const float *ix = M.ptr(e, 0, 0), *iy = M.ptr(e, 0, 1), *iz = M.ptr(e, 0, 2);
  float *dx = M.ptr(d, 0, 0), *dy = M.ptr(d, 0, 1), *dz = M.ptr(d, 0, 2);
  const ShadingGrid* g = M.env().grid;
  const glm::vec3* ng = g && g->Ng.present() && g->size() == M.size() ? g->Ng.values.data() : nullptr;
  const size_t ngs = ng && g->Ng.values.size() > 1 ? 1 : 0;
  if (ng && ngs && nvs && evs && dvs && M.allRunning()) {
    for (size_t i = 0; i < count; ++i) {
      const float x = nx[i], y = ny[i], z = nz[i];
      const float s = ix[i] * ng[i].x + iy[i] * ng[i].y + iz[i] * ng[i].z;
      dx[i] = s > 0.0f ? -x : x, dy[i] = s > 0.0f ? -y : y, dz[i] = s > 0.0f ? -z : z;
    }
    return;
  }
  for (size_t i = 0; i < count; ++i) {
    if (dvs && !m[i]) continue;
    const float x = nx[i * nvs], y = ny[i * nvs], z = nz[i * nvs];
    const glm::vec3 r = ng ? ng[i * ngs] : glm::vec3(x, y, z);
    const float s = ix[i * evs] * r.x + iy[i * evs] * r.y + iz[i * evs] * r.z;
    dx[i] = s > 0.0f ? -x : x, dy[i] = s > 0.0f ? -y : y, dz[i] = s > 0.0f ? -z : z;
  }
}

// ---- scalar functions ----
float smoothstepf(float lo, float hi, float x) {
  if (x < lo) return 0.0f;
  if (x >= hi) return 1.0f;
  const float t = (x - lo) / (hi - lo);
  return t * t * (3.0f - 2.0f * t);
}
void norm3(A a, float* r) {
  const glm::vec3 v = safeNormalize(glm::vec3(a[0][0], a[0][1], a[0][2]));
  r[0] = v.x, r[1] = v.y, r[2] = v.z;
}
float len3(const float* v) { return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]); }
float dot3(const float* a, const float* b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

// The cubic bases of spline() (RISpec 3.2, RiBasis): the value on a segment
// is [u^3 u^2 u 1] * matrix * [k0 k1 k2 k3]^T, and the next segment starts
// step knots later. "linear" is the piecewise-linear interpolation of the
// knots written in the same form: like catmull-rom, the first and last knots
// only pad the ends (PRMan and Aqsis read it so).
struct SplineBasis {
  const char* name;
  int step;
  float m[4][4];  // rows: the coefficients of u^3, u^2, u, 1
};
constexpr SplineBasis kSplineBases[] = {
    {"catmull-rom", 1, {{-0.5f, 1.5f, -1.5f, 0.5f}, {1.0f, -2.5f, 2.0f, -0.5f}, {-0.5f, 0.0f, 0.5f, 0.0f}, {0.0f, 1.0f, 0.0f, 0.0f}}},
    {"bezier", 3, {{-1.0f, 3.0f, -3.0f, 1.0f}, {3.0f, -6.0f, 3.0f, 0.0f}, {-3.0f, 3.0f, 0.0f, 0.0f}, {1.0f, 0.0f, 0.0f, 0.0f}}},
    {"bspline", 1, {{-1.0f / 6, 0.5f, -0.5f, 1.0f / 6}, {0.5f, -1.0f, 0.5f, 0.0f}, {-0.5f, 0.0f, 0.5f, 0.0f}, {1.0f / 6, 2.0f / 3, 1.0f / 6, 0.0f}}},
    {"hermite", 2, {{2.0f, 1.0f, -2.0f, 1.0f}, {-3.0f, -2.0f, 3.0f, -1.0f}, {0.0f, 1.0f, 0.0f, 0.0f}, {1.0f, 0.0f, 0.0f, 0.0f}}},
    {"linear", 1, {{0.0f, 0.0f, 0.0f, 0.0f}, {0.0f, 0.0f, 0.0f, 0.0f}, {0.0f, -1.0f, 1.0f, 0.0f}, {0.0f, 1.0f, 0.0f, 0.0f}}},
};

const SplineBasis* findSplineBasis(const std::string& name) {
  if (name == "catmullrom") return &kSplineBases[0];
  for (const SplineBasis& b : kSplineBases)
    if (name == b.name) return &b;
  return nullptr;
}

// The spline through n knots at t in [0, 1] (clamped), for one component.
float evalSpline(const SplineBasis& b, float t, const float* const* knots, int n, int comp) {
  const int segs = (n - 4) / b.step + 1;
  if (n < 4) return knots[0][comp];
  t = std::clamp(t, 0.0f, 1.0f) * float(segs);
  const int s = std::min(int(t), segs - 1);
  const float u = t - float(s);
  const float* const* k = knots + s * b.step;
  float coef[4];
  for (int r = 0; r < 4; ++r)
    coef[r] = b.m[r][0] * k[0][comp] + b.m[r][1] * k[1][comp] + b.m[r][2] * k[2][comp] + b.m[r][3] * k[3][comp];
  return ((coef[0] * u + coef[1]) * u + coef[2]) * u + coef[3];
}

void vnoise(float x, float y, float z, float* r) {
  r[0] = perlinNoise(x, y, z);
  r[1] = perlinNoise(x + 31.416f, y + 47.853f, z + 12.679f);
  r[2] = perlinNoise(x + 93.989f, y + 67.345f, z + 54.321f);
}

#define S(...) [](A a, float* r) { __VA_ARGS__; }

std::vector<Builtin> makeTable() {
  std::vector<Builtin> t = {
      {"radians", 'f', "f", S(r[0] = a[0][0] * (kPi / 180.0f))},
      {"degrees", 'f', "f", S(r[0] = a[0][0] * (180.0f / kPi))},
      {"sin", 'f', "f", S(r[0] = std::sin(a[0][0]))},
      {"cos", 'f', "f", S(r[0] = std::cos(a[0][0]))},
      {"tan", 'f', "f", S(r[0] = std::tan(a[0][0]))},
      {"asin", 'f', "f", S(r[0] = std::asin(a[0][0]))},
      {"acos", 'f', "f", S(r[0] = std::acos(a[0][0]))},
      {"atan", 'f', "f", S(r[0] = std::atan(a[0][0]))},
      {"atan", 'f', "ff", S(r[0] = std::atan2(a[0][0], a[1][0]))},
      {"pow", 'f', "ff", S(r[0] = std::pow(a[0][0], a[1][0]))},
      {"exp", 'f', "f", S(r[0] = std::exp(a[0][0]))},
      {"sqrt", 'f', "f", S(r[0] = std::sqrt(a[0][0]))},
      {"inversesqrt", 'f', "f", S(r[0] = 1.0f / std::sqrt(a[0][0]))},
      {"log", 'f', "f", S(r[0] = std::log(a[0][0]))},
      {"log", 'f', "ff", S(r[0] = std::log(a[0][0]) / std::log(a[1][0]))},
      {"mod", 'f', "ff", S(r[0] = a[0][0] - a[1][0] * std::floor(a[0][0] / a[1][0]))},
      {"abs", 'f', "f", S(r[0] = std::fabs(a[0][0]))},
      {"sign", 'f', "f", S(r[0] = a[0][0] > 0 ? 1.0f : a[0][0] < 0 ? -1.0f : 0.0f)},
      {"floor", 'f', "f", S(r[0] = std::floor(a[0][0]))},
      {"ceil", 'f', "f", S(r[0] = std::ceil(a[0][0]))},
      {"round", 'f', "f", S(r[0] = std::round(a[0][0]))},
      {"min", 'f', "ff", S(r[0] = std::min(a[0][0], a[1][0]))},
      {"max", 'f', "ff", S(r[0] = std::max(a[0][0], a[1][0]))},
      {"min", 'f', "fff", S(r[0] = std::min({a[0][0], a[1][0], a[2][0]}))},
      {"max", 'f', "fff", S(r[0] = std::max({a[0][0], a[1][0], a[2][0]}))},
      {"clamp", 'f', "fff", S(r[0] = std::min(std::max(a[0][0], a[1][0]), a[2][0]))},
      {"step", 'f', "ff", S(r[0] = a[1][0] < a[0][0] ? 0.0f : 1.0f)},
      {"smoothstep", 'f', "fff", S(r[0] = smoothstepf(a[0][0], a[1][0], a[2][0]))},
      {"mix", 'f', "fff", S(r[0] = a[0][0] * (1 - a[2][0]) + a[1][0] * a[2][0])},
      // filterstep(edge, x[, x2]): a step antialiased over the width of x (here
      // the box filter of width |Du(x) du| + |Dv(x) dv| is not known per vertex:
      // the unfiltered step until the texture filters arrive).
      {"filterstep", 'f', "ff", S(r[0] = a[1][0] < a[0][0] ? 0.0f : 1.0f)},
      {"filterstep", 'f', "fff", S(r[0] = a[2][0] <= a[0][0] ? 0.0f : a[1][0] >= a[0][0] ? 1.0f
                                          : (a[2][0] - a[0][0]) / (a[2][0] - a[1][0]))},
      {"length", 'f', "v", S(r[0] = len3(a[0]))},
      {"distance", 'f', "pp", S(float d[3] = {a[0][0] - a[1][0], a[0][1] - a[1][1], a[0][2] - a[1][2]}; r[0] = len3(d))},
      {"normalize", 'v', "v", S(norm3(a, r)), gNormalize},
      {"normalize", 'n', "n", S(norm3(a, r)), gNormalize},
      {"faceforward", 'n', "nv", nullptr, gFaceforward},  // needs Ng
      {"faceforward", 'n', "nvn", S(const float s = dot3(a[1], a[2]) > 0.0f ? -1.0f : 1.0f;
                                    for (int c = 0; c < 3; ++c) r[c] = s * a[0][c])},
      {"reflect", 'v', "vn", S(const float d = 2.0f * dot3(a[0], a[1]);
                               for (int c = 0; c < 3; ++c) r[c] = a[0][c] - d * a[1][c])},
      {"refract", 'v', "vnf", S(const float IdotN = dot3(a[0], a[1]); const float eta = a[2][0];
                                const float k = 1 - eta * eta * (1 - IdotN * IdotN);
                                for (int c = 0; c < 3; ++c) r[c] = k < 0 ? 0.0f : eta * a[0][c] - (eta * IdotN + std::sqrt(k)) * a[1][c])},
      {"fresnel", 'x', "vnff!f!", S(
           // Schlick-free exact dielectric Fresnel (RISpec), unpolarised.
           const float eta = a[2][0]; const float c = std::fabs(dot3(a[0], a[1]));
           float g2 = 1.0f / (eta * eta) - 1.0f + c * c;
           if (g2 < 0) { a[3][0] = 1; a[4][0] = 0; return; }
           const float g = std::sqrt(g2); const float A = (g - c) / (g + c), B = (c * (g + c) - 1) / (c * (g - c) + 1);
           const float kr = 0.5f * A * A * (1 + B * B); a[3][0] = std::min(kr, 1.0f); a[4][0] = 1 - a[3][0];
           (void)r)},
      {"fresnel", 'x', "vnff!f!v!v!", S(
           const float eta = a[2][0]; const float c = std::fabs(dot3(a[0], a[1]));
           float g2 = 1.0f / (eta * eta) - 1.0f + c * c;
           if (g2 < 0) { a[3][0] = 1; a[4][0] = 0; }
           else {
             const float g = std::sqrt(g2); const float A = (g - c) / (g + c), B = (c * (g + c) - 1) / (c * (g - c) + 1);
             a[3][0] = std::min(0.5f * A * A * (1 + B * B), 1.0f); a[4][0] = 1 - a[3][0];
           }
           const float d = 2.0f * dot3(a[0], a[1]);
           for (int k = 0; k < 3; ++k) a[5][k] = a[0][k] - d * a[1][k];
           const float IdotN = dot3(a[0], a[1]); const float kk = 1 - eta * eta * (1 - IdotN * IdotN);
           for (int k = 0; k < 3; ++k) a[6][k] = kk < 0 ? 0.0f : eta * a[0][k] - (eta * IdotN + std::sqrt(kk)) * a[1][k];
           (void)r)},
      {"specularbrdf", 'c', "vnvf", S(
           const glm::vec3 Ln = safeNormalize(glm::vec3(a[0][0], a[0][1], a[0][2]));
           const glm::vec3 N = safeNormalize(glm::vec3(a[1][0], a[1][1], a[1][2]));
           const glm::vec3 V = safeNormalize(glm::vec3(a[2][0], a[2][1], a[2][2]));
           const float b = specularbrdf(Ln, N, V, specularExponent(std::max(a[3][0], 0.0f)));
           r[0] = r[1] = r[2] = b)},
      {"pow", 'c', "cf", S(for (int k = 0; k < 3; ++k) r[k] = std::pow(a[0][k], a[1][0]))},
      {"ptlined", 'f', "ppp", S(
           float d[3], e[3]; for (int c = 0; c < 3; ++c) { d[c] = a[1][c] - a[0][c]; e[c] = a[2][c] - a[0][c]; }
           const float dd = dot3(d, d); float tt = dd > 0 ? std::clamp(dot3(e, d) / dd, 0.0f, 1.0f) : 0.0f;
           for (int c = 0; c < 3; ++c) e[c] -= tt * d[c]; r[0] = len3(e))},
      {"xcomp", 'f', "p", S(r[0] = a[0][0])},
      {"ycomp", 'f', "p", S(r[0] = a[0][1])},
      {"zcomp", 'f', "p", S(r[0] = a[0][2])},
      {"comp", 'f', "cf", S(r[0] = a[0][std::clamp(int(a[1][0]), 0, 2)])},
      {"comp", 'f', "pf", S(r[0] = a[0][std::clamp(int(a[1][0]), 0, 2)])},
      {"comp", 'f', "mff", S(r[0] = a[0][std::clamp(int(a[1][0]), 0, 3) * 4 + std::clamp(int(a[2][0]), 0, 3)])},
      {"setcomp", 'x', "c!ff", S(a[0][std::clamp(int(a[1][0]), 0, 2)] = a[2][0]; (void)r)},
      {"setcomp", 'x', "p!ff", S(a[0][std::clamp(int(a[1][0]), 0, 2)] = a[2][0]; (void)r)},
      {"setxcomp", 'x', "p!f", S(a[0][0] = a[1][0]; (void)r)},
      {"setycomp", 'x', "p!f", S(a[0][1] = a[1][0]; (void)r)},
      {"setzcomp", 'x', "p!f", S(a[0][2] = a[1][0]; (void)r)},
      {"determinant", 'f', "m", S(glm::mat4 m; for (int k = 0; k < 16; ++k) (&m[0][0])[k] = a[0][k]; r[0] = glm::determinant(m))},
      {"noise", 'f', "f", S(r[0] = perlinNoise(a[0][0], 0.37f, 0.71f))},
      {"noise", 'f', "ff", S(r[0] = perlinNoise(a[0][0], a[1][0], 0.71f))},
      {"noise", 'f', "p", S(r[0] = perlinNoise(a[0][0], a[0][1], a[0][2]))},
      {"noise", 'f', "pf", S(r[0] = perlinNoise(a[0][0] + 0.59f * a[1][0], a[0][1] + 0.31f * a[1][0], a[0][2] + 0.43f * a[1][0]))},
      {"noise", 'c', "f", S(vnoise(a[0][0], 0.37f, 0.71f, r))},
      {"noise", 'c', "p", S(vnoise(a[0][0], a[0][1], a[0][2], r))},
      {"noise", 'p', "f", S(vnoise(a[0][0], 0.37f, 0.71f, r))},
      {"noise", 'p', "ff", S(vnoise(a[0][0], a[1][0], 0.71f, r))},
      {"noise", 'p', "p", S(vnoise(a[0][0], a[0][1], a[0][2], r))},
      {"noise", 'v', "p", S(vnoise(a[0][0], a[0][1], a[0][2], r))},
      {"noise", 'c', "ff", S(vnoise(a[0][0], a[1][0], 0.71f, r))},
      {"pnoise", 'f', "ff", S(r[0] = perlinNoise(a[0][0], 0.37f, 0.71f, std::max(1, int(std::round(a[1][0])))))},
      {"pnoise", 'f', "pp", S(r[0] = perlinNoise(a[0][0], a[0][1], a[0][2], int(std::round(a[1][0])),
                                                  int(std::round(a[1][1])), int(std::round(a[1][2]))))},
      {"cellnoise", 'f', "f", S(r[0] = cellNoise(a[0][0], 0.0f, 0.0f))},
      {"cellnoise", 'f', "ff", S(r[0] = cellNoise(a[0][0], a[1][0], 0.0f))},
      {"cellnoise", 'f', "p", S(r[0] = cellNoise(a[0][0], a[0][1], a[0][2]))},
      {"cellnoise", 'c', "p", S(r[0] = cellNoise(a[0][0], a[0][1], a[0][2]); r[1] = cellNoise(a[0][0] + 101, a[0][1], a[0][2]);
                                r[2] = cellNoise(a[0][0] + 211, a[0][1], a[0][2]))},
      {"cellnoise", 'p', "p", S(r[0] = cellNoise(a[0][0], a[0][1], a[0][2]); r[1] = cellNoise(a[0][0] + 101, a[0][1], a[0][2]);
                                r[2] = cellNoise(a[0][0] + 211, a[0][1], a[0][2]))},
  };
  // Triple versions of the component-wise functions.
  const char* tripleSigs[][3] = {{"c", "cc", "ccc"}, {"p", "pp", "ppp"}, {"v", "vv", "vvv"}, {"n", "nn", "nnn"}};
  const char tripleRet[] = {'c', 'p', 'v', 'n'};
  for (int k = 0; k < 4; ++k) {
    const char R = tripleRet[k];
    t.push_back({"mix", R, k == 0 ? "ccf" : k == 1 ? "ppf" : k == 2 ? "vvf" : "nnf",
                 S(for (int c = 0; c < 3; ++c) r[c] = a[0][c] * (1 - a[2][0]) + a[1][c] * a[2][0])});
    t.push_back({"mix", R, tripleSigs[k][2], S(for (int c = 0; c < 3; ++c) r[c] = a[0][c] * (1 - a[2][c]) + a[1][c] * a[2][c])});
    t.push_back({"min", R, tripleSigs[k][1], S(for (int c = 0; c < 3; ++c) r[c] = std::min(a[0][c], a[1][c]))});
    t.push_back({"max", R, tripleSigs[k][1], S(for (int c = 0; c < 3; ++c) r[c] = std::max(a[0][c], a[1][c]))});
    t.push_back({"clamp", R, tripleSigs[k][2], S(for (int c = 0; c < 3; ++c) r[c] = std::min(std::max(a[0][c], a[1][c]), a[2][c]))});
    t.push_back({"abs", R, tripleSigs[k][0], S(for (int c = 0; c < 3; ++c) r[c] = std::fabs(a[0][c]))});
    t.push_back({"floor", R, tripleSigs[k][0], S(for (int c = 0; c < 3; ++c) r[c] = std::floor(a[0][c]))});
    t.push_back({"mod", R, tripleSigs[k][1], S(for (int c = 0; c < 3; ++c) r[c] = a[0][c] - a[1][c] * std::floor(a[0][c] / a[1][c]))});
    t.push_back({"smoothstep", R, tripleSigs[k][2], S(for (int c = 0; c < 3; ++c) r[c] = smoothstepf(a[0][c], a[1][c], a[2][c]))});
    t.push_back({"step", R, tripleSigs[k][1], S(for (int c = 0; c < 3; ++c) r[c] = a[1][c] < a[0][c] ? 0.0f : 1.0f)});
  }
  // spline(t, k0, k1, ...) in the Catmull-Rom basis, for 4 to 16 knots.
  static std::deque<std::string> splineSigs;  // a deque: the c_str()s stay put
  for (char code : {'f', 'c', 'p'}) {
    for (int n = 4; n <= 16; ++n) {
      splineSigs.push_back("f" + std::string(size_t(n), code));
      t.push_back(Builtin{"spline", code, splineSigs.back().c_str(), nullptr});
      splineSigs.push_back("sf" + std::string(size_t(n), code));
      t.push_back(Builtin{"spline", code, splineSigs.back().c_str(), nullptr});
    }
  }
  const Builtin grids[] = {
      {"ambient", 'c', "", nullptr, gAmbient, true},
      {"diffuse", 'c', "n", nullptr, gDiffuse, true},
      {"specular", 'c', "nvf", nullptr, gSpecular, true},
      {"phong", 'c', "nvf", nullptr, gPhong, true},
      {"Du", 'f', "f", nullptr, gDu, true},
      {"Dv", 'f', "f", nullptr, gDv, true},
      {"Du", 'v', "p", nullptr, gDu, true},
      {"Dv", 'v', "p", nullptr, gDv, true},
      {"Du", 'c', "c", nullptr, gDu, true},
      {"Dv", 'c', "c", nullptr, gDv, true},
      {"area", 'f', "p", nullptr, gArea, true},
      {"depth", 'f', "p", nullptr, gDepth, true},
      {"calculatenormal", 'n', "p", nullptr, gCalculatenormal, true},
      {"transform", 'p', "sp", nullptr, gTransformTo<Kind::Point>},
      {"transform", 'p', "ssp", nullptr, gTransformFromTo<Kind::Point>},
      {"transform", 'p', "mp", nullptr, gTransformMatrix<Kind::Point>},
      {"vtransform", 'v', "sv", nullptr, gTransformTo<Kind::Vector>},
      {"vtransform", 'v', "ssv", nullptr, gTransformFromTo<Kind::Vector>},
      {"vtransform", 'v', "mv", nullptr, gTransformMatrix<Kind::Vector>},
      {"ntransform", 'n', "sn", nullptr, gTransformTo<Kind::Normal>},
      {"ntransform", 'n', "ssn", nullptr, gTransformFromTo<Kind::Normal>},
      {"ntransform", 'n', "mn", nullptr, gTransformMatrix<Kind::Normal>},
      {"__matrixfrom", 'm', "sm", nullptr, gMatrixFrom},
      {"__colorfrom", 'c', "sc", nullptr, gColorFrom},
      {"ctransform", 'c', "sc", nullptr, gCtransformTo},
      {"ctransform", 'c', "ssc", nullptr, gCtransformFromTo},
      {"shadername", 's', "", nullptr, gShadername},
      {"concat", 's', "ss", nullptr, gConcat},
      {"concat", 's', "sss", nullptr, gConcat},
      {"concat", 's', "ssss", nullptr, gConcat},
      {"concat", 's', "sssss", nullptr, gConcat},
      {"concat", 's', "ssssss", nullptr, gConcat},
      {"match", 'f', "ss", nullptr, gMatch},
      {"random", 'f', "", nullptr, gRandom, true},
      {"random", 'c', "", nullptr, gRandom, true},
      {"random", 'p', "", nullptr, gRandom, true},
      {"Deriv", 'f', "ff", nullptr, gDeriv, true},
  };
  for (const Builtin& b : grids) t.push_back(b);
  // format and printf take any arguments after the format string: 0 to 8 of
  // them, each a float, a colour or a string.
  static std::deque<std::string> varargSigs;
  std::vector<std::string> tails = {""};
  for (int n = 1; n <= 4; ++n) {
    std::vector<std::string> next;
    for (auto& tail : tails)
      if (int(tail.size()) == n - 1)
        for (char c : {'f', 'c', 'p', 's', 'v', 'n'}) next.push_back(tail + c);
    tails.insert(tails.end(), next.begin(), next.end());
  }
  for (auto& tail : tails) {
    varargSigs.push_back("s" + tail);
    t.push_back({"format", 's', varargSigs.back().c_str(), nullptr, gFormat});
    t.push_back({"printf", 'x', varargSigs.back().c_str(), nullptr, gPrintf});
  }
  addTextureBuiltins(t);
  addQueryBuiltins(t);
  addMessageBuiltins(t);
  return t;
}

#undef S

}  // namespace

const std::vector<Builtin>& builtins() {
  static const std::vector<Builtin> table = makeTable();
  return table;
}

// Each signature is found in the table once, on its first lookup: indexing
// all of the table's thousands of signatures (printf's and format's argument
// lists are most of them) cost every process a millisecond at start-up,
// for the handful a frame's shaders call.
const Builtin* findBuiltin(const std::string& signature) {
  static std::mutex mutex;
  static std::unordered_map<std::string, const Builtin*> found;
  std::lock_guard<std::mutex> lock(mutex);
  if (auto it = found.find(signature); it != found.end()) return it->second;
  const size_t open = signature.find('(');
  const Builtin* match = nullptr;
  if (open != std::string::npos && signature.back() == ')') {
    const std::string_view name(signature.data(), open);
    const std::string_view args(signature.data() + open + 1, signature.size() - open - 2);
    for (const Builtin& b : builtins())
      if (b.name == name && b.args == args) {
        match = &b;  // the first of the same signature, as the compiler picks
        break;
      }
  }
  if (match) found.emplace(signature, match);  // (a program naming no builtin fails to load)
  return match;
}

bool writesWholeResult(const Builtin& b) {
  using G = void (*)(Machine&, const Instruction&, const Mask&);
  static const G whole[] = {gAmbient, gDiffuse, gSpecular, gPhong, gDu, gDv, gDeriv, gCalculatenormal, gDepth, gArea,
                            gNormalize, gFaceforward, gTransformTo<Kind::Point>, gTransformTo<Kind::Vector>,
                            gTransformTo<Kind::Normal>, gTransformFromTo<Kind::Point>,
                            gTransformFromTo<Kind::Vector>, gTransformFromTo<Kind::Normal>,
                            gTransformMatrix<Kind::Point>, gTransformMatrix<Kind::Vector>,
                            gTransformMatrix<Kind::Normal>};
  if (!b.grid) return b.scalar || std::strcmp(b.name, "spline") == 0;
  for (G g : whole)
    if (g == b.grid) return true;
  return false;
}

bool dependsOnArgumentsOnly(const Builtin& b) {
  using G = void (*)(Machine&, const Instruction&, const Mask&);
  static const G pure[] = {gNormalize, gTransformTo<Kind::Point>, gTransformTo<Kind::Vector>,
                           gTransformTo<Kind::Normal>, gTransformFromTo<Kind::Point>,
                           gTransformFromTo<Kind::Vector>, gTransformFromTo<Kind::Normal>,
                           gTransformMatrix<Kind::Point>, gTransformMatrix<Kind::Vector>,
                           gTransformMatrix<Kind::Normal>, gMatrixFrom};
  if (b.alwaysVarying) return false;
  if (!b.grid) return b.scalar || std::strcmp(b.name, "spline") == 0;
  for (G g : pure)
    if (g == b.grid) return true;
  return false;
}

void callBuiltin(const Builtin& b, Machine& M, const Instruction& in, const Mask& m) {
  if (b.grid) {
    b.grid(M, in, m);
    return;
  }
  const Program& P = M.program();
  constexpr size_t kMaxArgs = 20;
  const size_t nargs = std::min(in.args.size(), kMaxArgs);
  // Output arguments: which argument positions are written back.
  bool isOut[kMaxArgs + 1] = {};
  size_t k = 0;
  for (const char* p = b.args; *p && k <= kMaxArgs; ++p) {
    if (*p == '!') isOut[k - 1] = true;
    else ++k;
  }
  bool varying = in.dst >= 0 && M.vstep(in.dst);
  for (k = 0; k < nargs; ++k) varying |= isOut[k] && M.vstep(in.args[k]);
  const size_t count = varying ? M.size() : 1;
  // Each argument's components: where they are and how they step.
  float* src[kMaxArgs][16];
  size_t step[kMaxArgs];
  int comps[kMaxArgs];
  for (k = 0; k < nargs; ++k) {
    const int32_t reg = in.args[k];
    comps[k] = M.components(reg);
    step[k] = M.vstep(reg);
    for (int c = 0; c < comps[k]; ++c) src[k][c] = M.ptr(reg, 0, c);
  }
  float* dst[16];
  const int dcomps = in.dst >= 0 ? M.components(in.dst) : 0;
  const size_t dstep = in.dst >= 0 ? M.vstep(in.dst) : 0;
  for (int c = 0; c < dcomps; ++c) dst[c] = M.ptr(in.dst, 0, c);
  float buf[kMaxArgs][16];
  float* args[kMaxArgs];
  float r[16] = {};
  const bool isSpline = std::strcmp(b.name, "spline") == 0;
  // spline("basis", t, ...): the basis is uniform, looked up once.
  const bool named = isSpline && P.regs[size_t(in.args[0])].type.base == Base::String;
  const SplineBasis* basis = &kSplineBases[0];
  if (named) {
    basis = findSplineBasis(M.str(in.args[0]));
    if (!basis) {
      M.fail(in, "unknown spline basis \"" + M.str(in.args[0]) +
                     "\" (catmull-rom, bezier, bspline, hermite and linear are known); catmull-rom is used");
      basis = &kSplineBases[0];
    }
  }
  bool simple = b.scalar && !isSpline && nargs <= 3 && dcomps <= 3;  // noise(p), abs(x), mix(a, b, t), ...
  for (k = 0; k < nargs; ++k) simple = simple && !isOut[k] && (comps[k] == 1 || comps[k] == 3);
  if (simple) {
    for (k = 0; k < nargs; ++k) args[k] = buf[k];
    for (size_t i = 0; i < count; ++i) {
      if (varying && !m[i]) continue;
      for (k = 0; k < nargs; ++k) {
        const size_t at = i * step[k];
        buf[k][0] = src[k][0][at];
        buf[k][1] = comps[k] == 3 ? src[k][1][at] : buf[k][0];
        buf[k][2] = comps[k] == 3 ? src[k][2][at] : buf[k][0];
      }
      b.scalar(args, r);
      for (int c = 0; c < dcomps; ++c) dst[c][i * dstep] = r[c];
    }
    return;
  }
  for (size_t i = 0; i < count; ++i) {
    if (varying && !m[i]) continue;
    for (k = 0; k < nargs; ++k) {
      const size_t at = i * step[k];
      for (int c = 0; c < comps[k]; ++c) buf[k][c] = src[k][c][at];
      if (comps[k] == 1) buf[k][1] = buf[k][2] = buf[k][0];
      args[k] = buf[k];
    }
    if (isSpline) {
      const int dc = P.regs[size_t(in.dst)].components();
      const size_t first = named ? 1 : 0;
      for (int c = 0; c < dc; ++c) r[c] = evalSpline(*basis, args[first][0], args + first + 1, int(nargs - first) - 1, c);
    } else if (b.scalar) {
      b.scalar(args, r);
    }
    for (int c = 0; c < dcomps; ++c) dst[c][i * dstep] = r[c];
    for (k = 0; k < nargs; ++k) {
      if (!isOut[k]) continue;
      const size_t at = i * step[k];
      for (int c = 0; c < comps[k]; ++c) src[k][c][at] = buf[k][c];
    }
  }
}

}  // namespace reyes::sl
