#pragma once
// Helpers shared by the geometry tests (header only; not part of the library).
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "core/geometry/primitives.h"
#include "core/scene/params.h"
#include "core/util/diagnostics.h"

namespace reyes::test {

inline std::shared_ptr<Attributes> defaultAttributes() { return std::make_shared<Attributes>(); }

inline PrimitiveSetup makeSetup(const std::string& request, const glm::dmat4& cameraFromObject = glm::dmat4(1.0),
                                std::shared_ptr<const Attributes> attrs = nullptr) {
  PrimitiveSetup s;
  s.attributes = attrs ? attrs : defaultAttributes();
  s.cameraFromObject = cameraFromObject;
  s.request = request;
  s.loc.file = std::make_shared<const std::string>("test.rib");
  s.loc.line = 7;
  s.loc.column = 1;
  return s;
}

// A parameter from an inline declaration ("varying color Cs") or a bare name.
inline Param param(const std::string& declaration, std::vector<double> numbers) {
  Param p;
  std::string name;
  if (auto d = parseDeclaration(declaration, &name); d && !name.empty()) {
    p.decl = *d;
    p.name = name;
  } else {
    p.name = declaration;
  }
  p.numbers = std::move(numbers);
  return p;
}

inline ParamList params(std::vector<Param> ps) {
  ParamList l;
  for (auto& p : ps) l.add(std::move(p));
  return l;
}

inline ShadingGrid dice(const Surface& s, const UvRect& r, int nu, int nv) {
  ShadingGrid g;
  s.dice(r, nu, nv, g);
  return g;
}

// A rigid motion with a uniform scale, deterministic from the seed.
inline glm::dmat4 randomTransform(std::mt19937& rng, double translate = 5.0) {
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  glm::dvec3 axis(U(rng), U(rng), U(rng));
  if (glm::length(axis) < 1e-3) axis = glm::dvec3(0, 0, 1);
  glm::dmat4 m =
      glm::translate(glm::dmat4(1.0), glm::dvec3(U(rng), U(rng), U(rng)) * translate + glm::dvec3(0, 0, 3 * translate));
  m = glm::rotate(m, U(rng) * 3.0, glm::normalize(axis));
  m = glm::scale(m, glm::dvec3(0.5 + std::abs(U(rng))));
  return m;
}

inline UvRect randomPiece(std::mt19937& rng, const UvRect& in) {
  std::uniform_real_distribution<float> U(0.0f, 1.0f);
  float a = U(rng), b = U(rng), c = U(rng), d = U(rng);
  if (a > b) std::swap(a, b);
  if (c > d) std::swap(c, d);
  UvRect r;
  r.u0 = in.u0 + (in.u1 - in.u0) * a;
  r.u1 = in.u0 + (in.u1 - in.u0) * b;
  r.v0 = in.v0 + (in.v1 - in.v0) * c;
  r.v1 = in.v0 + (in.v1 - in.v0) * d;
  return r;
}

inline bool contains(const Bound3& b, const glm::vec3& p) {
  return p.x >= b.min.x && p.x <= b.max.x && p.y >= b.min.y && p.y <= b.max.y && p.z >= b.min.z && p.z <= b.max.z;
}

// Every diced point of the piece lies in its bound, for the piece itself and
// for random pieces of pieces.
inline void expectBoundsContainDicedPoints(const Surface& s, std::mt19937& rng, int pieces = 24) {
  std::vector<UvRect> todo{UvRect{}};
  for (int k = 0; k < pieces; ++k) todo.push_back(randomPiece(rng, todo[size_t(k / 3)]));
  for (const UvRect& r : todo) {
    const Bound3 b = s.bound(r);
    for (int n : {2, 5, 17}) {
      const ShadingGrid g = dice(s, r, n, n + 1);
      for (size_t k = 0; k < g.size(); ++k)
        ASSERT_TRUE(contains(b, g.P[k])) << s.request() << " piece [" << r.u0 << "," << r.u1 << "]x[" << r.v0 << ","
                                         << r.v1 << "] point " << g.P[k].x << " " << g.P[k].y << " " << g.P[k].z
                                         << " bound " << b.min.x << " " << b.min.y << " " << b.min.z << " .. "
                                         << b.max.x << " " << b.max.y << " " << b.max.z;
    }
  }
}

// Splitting a piece in u and in v: the halves' shared edge vertices are bit-identical.
inline void expectSharedEdgesBitIdentical(const Surface& s, std::mt19937& rng) {
  std::uniform_real_distribution<float> U(0.05f, 0.95f);
  for (int trial = 0; trial < 6; ++trial) {
    const UvRect r = trial == 0 ? UvRect{} : randomPiece(rng, UvRect{});
    const float um = r.u0 + (r.u1 - r.u0) * U(rng), vm = r.v0 + (r.v1 - r.v0) * U(rng);
    const int n = 9;
    {
      const ShadingGrid a = dice(s, {r.u0, um, r.v0, r.v1}, n, n), b = dice(s, {um, r.u1, r.v0, r.v1}, n, n);
      for (int j = 0; j < n; ++j) {
        const glm::vec3 pa = a.P[a.index(n - 1, j)], pb = b.P[b.index(0, j)];
        ASSERT_EQ(pa.x, pb.x);
        ASSERT_EQ(pa.y, pb.y);
        ASSERT_EQ(pa.z, pb.z);
        const glm::vec3 na = a.Ng[a.index(n - 1, j)], nb = b.Ng[b.index(0, j)];
        ASSERT_EQ(na, nb);
      }
    }
    {
      const ShadingGrid a = dice(s, {r.u0, r.u1, r.v0, vm}, n, n), b = dice(s, {r.u0, r.u1, vm, r.v1}, n, n);
      for (int i = 0; i < n; ++i) {
        const glm::vec3 pa = a.P[a.index(i, n - 1)], pb = b.P[b.index(i, 0)];
        ASSERT_EQ(pa.x, pb.x);
        ASSERT_EQ(pa.y, pb.y);
        ASSERT_EQ(pa.z, pb.z);
        ASSERT_EQ(a.Ng[a.index(i, n - 1)], b.Ng[b.index(i, 0)]);
      }
    }
  }
}

// N and Ng unit and finite everywhere; no vertex's normal differs from its
// grid neighbours' by more than maxDegrees (so poles and collapsed edges
// agree with the limit from their neighbours); maxDegrees >= 180 skips that.
inline void expectNormalsWellDefined(const ShadingGrid& g, double maxDegrees) {
  const double cosMax = std::cos(maxDegrees * 3.14159265358979 / 180.0);
  for (size_t k = 0; k < g.size(); ++k) {
    for (const glm::vec3& n : {g.N[k], g.Ng[k]}) {
      ASSERT_TRUE(std::isfinite(n.x) && std::isfinite(n.y) && std::isfinite(n.z));
      ASSERT_NEAR(glm::length(n), 1.0f, 1e-5f);
    }
  }
  if (maxDegrees >= 180) return;
  for (int j = 0; j < g.nv; ++j)
    for (int i = 0; i < g.nu; ++i) {
      const glm::vec3 n = g.Ng[g.index(i, j)];
      const int ni = i + 1 < g.nu ? i + 1 : i - 1, nj = j + 1 < g.nv ? j + 1 : j - 1;
      EXPECT_GT(glm::dot(n, g.Ng[g.index(ni, j)]), cosMax) << "vertex " << i << "," << j;
      EXPECT_GT(glm::dot(n, g.Ng[g.index(i, nj)]), cosMax) << "vertex " << i << "," << j;
    }
}

// Runs f and expects a RibError whose message contains every fragment.
template <typename F>
void expectRibError(F&& f, std::vector<std::string> fragments, const std::string& request = "") {
  try {
    f();
    ADD_FAILURE() << "expected a RibError";
  } catch (const RibError& e) {
    const std::string text = e.diagnostic().format();
    for (const std::string& frag : fragments) EXPECT_NE(text.find(frag), std::string::npos) << text;
    if (!request.empty()) {
      EXPECT_EQ(e.diagnostic().request, request);
    }
  }
}

}  // namespace reyes::test
