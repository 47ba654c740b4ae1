#include "core/shading/illuminance.h"

#include <atomic>
#include <cmath>

#include <gtest/gtest.h>

#include "core/shading/test_grids.h"

namespace reyes {
namespace {

using namespace reyes::testing;

// A light with a fixed L and Cl that counts how often it is evaluated.
class CountingLight final : public LightShader {
 public:
  CountingLight(glm::vec3 L, glm::vec3 Cl, bool ambient = false) : L_(L), Cl_(Cl), ambient_(ambient) {}
  const std::string& name() const override { return name_; }
  bool isAmbient() const override { return ambient_; }
  void illuminate(const ShadingGrid& grid, const std::vector<uint8_t>& run, std::vector<glm::vec3>& L,
                  std::vector<glm::vec3>& Cl) const override {
    ++calls;
    lastRunFlags = run;
    for (size_t i = 0; i < grid.size(); ++i)
      if (run[i]) {
        L[i] = ambient_ ? glm::vec3(0.0f) : L_;
        Cl[i] = Cl_;
      }
  }
  mutable std::atomic<int> calls{0};
  mutable std::vector<uint8_t> lastRunFlags;

 private:
  std::string name_ = "counting";
  glm::vec3 L_, Cl_;
  bool ambient_;
};

TEST(Illuminance, AmbientSumsOnlyAmbientLights) {
  ShadingGrid g = flatGrid(3, 3);
  LightList lights{std::make_shared<CountingLight>(glm::vec3(0), glm::vec3(0.1f, 0.2f, 0.3f), true),
                   std::make_shared<CountingLight>(glm::vec3(0, 0, -1), glm::vec3(5.0f)),
                   std::make_shared<CountingLight>(glm::vec3(0), glm::vec3(0.4f, 0.4f, 0.4f), true)};
  ShadingContext ctx(g, lights);
  std::vector<glm::vec3> out(g.size(), glm::vec3(-1));
  ambient(ctx, out);
  for (auto& c : out) {
    EXPECT_FLOAT_EQ(c.x, 0.5f);
    EXPECT_FLOAT_EQ(c.y, 0.6f);
    EXPECT_FLOAT_EQ(c.z, 0.7f);
  }
}

TEST(Illuminance, DiffuseIsLambertAndIgnoresLightsBehind) {
  ShadingGrid g = flatGrid(2, 2);
  const glm::vec3 N(0, 0, -1);
  for (double deg : {0.0, 30.0, 60.0, 89.0, 91.0, 135.0, 180.0}) {
    const double a = glm::radians(deg);
    const glm::vec3 L(float(std::sin(a)) * 3.0f, 0.0f, -float(std::cos(a)) * 3.0f);  // not unit: diffuse normalises
    LightList lights{std::make_shared<CountingLight>(L, glm::vec3(2.0f))};
    ShadingContext ctx(g, lights);
    std::vector<glm::vec3> out(g.size());
    diffuse(ctx, std::vector<glm::vec3>{N}, out);
    const double expected = 2.0 * std::max(0.0, std::cos(a));
    for (auto& c : out) EXPECT_NEAR(c.x, expected, 1e-6) << deg << " degrees";
  }
}

TEST(Illuminance, SpecularPeaksWhereHalfVectorIsNormal) {
  ShadingGrid g = flatGrid(2, 2);
  const glm::vec3 N(0, 0, -1);
  const float roughness = 0.1f;
  // V fixed along N; L swept: the half vector meets N only when L = V.
  for (double deg : {0.0, 10.0, 20.0, 45.0, 80.0}) {
    const double a = glm::radians(deg);
    const glm::vec3 L(float(std::sin(a)), 0.0f, -float(std::cos(a)));
    LightList lights{std::make_shared<CountingLight>(L, glm::vec3(1.0f))};
    ShadingContext ctx(g, lights);
    std::vector<glm::vec3> out(g.size());
    specular(ctx, std::vector<glm::vec3>{N}, std::vector<glm::vec3>{N}, roughness, out);
    // H = normalize(L + V) is at a/2 from N.
    const double expected = std::pow(std::cos(a / 2), 8.0 / roughness);
    EXPECT_NEAR(out[0].x, expected, 1e-5) << deg;
    if (deg == 0.0) {
      EXPECT_FLOAT_EQ(out[0].x, 1.0f);
    }
  }
}

// The highlight's size: specular() = (N.H)^(8/roughness), so with V along N
// it falls to half where H is acos(2^(-roughness/8)) from N, that is where
// L is twice that from V. Checked on both sides of that angle too.
TEST(Illuminance, SpecularHighlightHalfWidthFollowsEightOverRoughness) {
  ShadingGrid g = flatGrid(2, 2);
  const glm::vec3 N(0, 0, -1);
  for (float roughness : {0.05f, 0.1f, 0.25f, 0.5f}) {
    const double half = 2.0 * std::acos(std::pow(2.0, -double(roughness) / 8.0));
    for (double f : {0.9, 1.0, 1.1}) {
      const double a = half * f;
      const glm::vec3 L(float(std::sin(a)), 0.0f, -float(std::cos(a)));
      LightList lights{std::make_shared<CountingLight>(L, glm::vec3(1.0f))};
      ShadingContext ctx(g, lights);
      std::vector<glm::vec3> out(g.size());
      specular(ctx, std::vector<glm::vec3>{N}, std::vector<glm::vec3>{N}, roughness, out);
      if (f == 1.0) EXPECT_NEAR(out[0].x, 0.5, 1e-4) << roughness;
      if (f < 1.0) EXPECT_GT(out[0].x, 0.5) << roughness;
      if (f > 1.0) EXPECT_LT(out[0].x, 0.5) << roughness;
    }
  }
}

TEST(Illuminance, SpecularExcludesLightsBelowTheHorizon) {
  // L just below the surface's horizon, V grazing the other way: H is near N,
  // but illuminance(P, N, PI/2) never sees the light.
  ShadingGrid g = flatGrid(2, 2);
  const glm::vec3 N(0, 0, -1);
  const glm::vec3 L = glm::normalize(glm::vec3(1, 0, 0.05f));
  const glm::vec3 V = glm::normalize(glm::vec3(-1, 0, -0.3f));
  LightList lights{std::make_shared<CountingLight>(L, glm::vec3(1.0f))};
  ShadingContext ctx(g, lights);
  std::vector<glm::vec3> out(g.size(), glm::vec3(7));
  specular(ctx, std::vector<glm::vec3>{N}, std::vector<glm::vec3>{V}, 0.5f, out);
  ASSERT_GT(specularbrdf(L, N, V, specularExponent(0.5f)), 0.1f);
  for (auto& c : out) EXPECT_EQ(c, glm::vec3(0.0f));
}

TEST(Illuminance, RoughnessZeroIsFiniteMirror) {
  ShadingGrid g = flatGrid(2, 2);
  const glm::vec3 N(0, 0, -1);
  for (glm::vec3 L : {N, glm::normalize(glm::vec3(0.01f, 0, -1))}) {
    LightList lights{std::make_shared<CountingLight>(L, glm::vec3(1.0f))};
    ShadingContext ctx(g, lights);
    std::vector<glm::vec3> out(g.size());
    specular(ctx, std::vector<glm::vec3>{N}, std::vector<glm::vec3>{N}, 0.0f, out);
    EXPECT_TRUE(finite(out[0]));
    EXPECT_FLOAT_EQ(out[0].x, L == N ? 1.0f : 0.0f);
  }
}

TEST(Illuminance, FaceforwardFlipsAgainstIUsingNref) {
  const std::vector<uint8_t> run{1, 1, 1, 1};
  const std::vector<glm::vec3> N{{0, 0, 1}, {0, 0, -1}, {0, 0, 1}, {1, 0, 0}};
  const std::vector<glm::vec3> I{{0, 0, 1}, {0, 0, 1}, {0, 0, -1}, {0, 0, 1}};
  const std::vector<glm::vec3> Nref{{0, 0, 1}, {0, 0, 1}, {0, 0, 1}, {0, 0, 1}};
  std::vector<glm::vec3> out(4);
  faceforward(N, I, Nref, run, out);
  // I.Nref > 0: flip; I.Nref < 0: keep. Nref decides, not N itself.
  EXPECT_EQ(out[0], glm::vec3(0, 0, -1));
  EXPECT_EQ(out[1], glm::vec3(0, 0, 1));
  EXPECT_EQ(out[2], glm::vec3(0, 0, 1));
  EXPECT_EQ(out[3], glm::vec3(-1, 0, 0));
}

TEST(Illuminance, NormalizeGuardsZeroAndNonFinite) {
  const std::vector<uint8_t> run{1, 1, 1, 1};
  const std::vector<glm::vec3> in{{3, 0, 4}, {0, 0, 0}, {1e-30f, 0, 0}, {INFINITY, 0, 0}};
  std::vector<glm::vec3> out(4, glm::vec3(9));
  normalize(in, run, out);
  EXPECT_NEAR(out[0].x, 0.6f, 1e-7);
  EXPECT_NEAR(out[0].z, 0.8f, 1e-7);
  EXPECT_EQ(out[1], glm::vec3(0));
  EXPECT_EQ(out[2], glm::vec3(0));
  EXPECT_EQ(out[3], glm::vec3(0));
}

TEST(Illuminance, FrontNormalUsesGeometricNormalAndEyeVector) {
  ShadingGrid g = flatGrid(2, 2);
  // Shading normals pointing away from the eye, Ng too: both flip.
  for (auto& n : g.N.values) n = glm::vec3(0, 0, 2);
  for (auto& n : g.Ng.values) n = glm::vec3(0, 0, 1);
  LightList none;
  ShadingContext ctx(g, none);
  std::vector<glm::vec3> Nf(g.size()), V(g.size());
  frontNormal(ctx, Nf);
  viewVector(ctx, V);
  for (size_t i = 0; i < g.size(); ++i) {
    EXPECT_EQ(Nf[i], glm::vec3(0, 0, -1));
    EXPECT_NEAR(glm::length(V[i]), 1.0f, 1e-6);
    EXPECT_NEAR(glm::dot(V[i], glm::normalize(g.E - g.P.values[i])), 1.0f, 1e-6);
  }
  // Without I the eye vector comes from P - E.
  g.I.values.clear();
  ShadingContext ctx2(g, none);
  std::vector<glm::vec3> V2(g.size());
  viewVector(ctx2, V2);
  for (size_t i = 0; i < g.size(); ++i) EXPECT_NEAR(glm::distance(V[i], V2[i]), 0.0f, 1e-6);
}

TEST(Illuminance, EachLightIsEvaluatedOncePerGrid) {
  ShadingGrid g = flatGrid(4, 4);
  auto amb = std::make_shared<CountingLight>(glm::vec3(0), glm::vec3(0.1f), true);
  auto key = std::make_shared<CountingLight>(glm::vec3(0, 0, -1), glm::vec3(1.0f));
  LightList lights{amb, key};
  ShadingContext ctx(g, lights);
  auto plastic = surface("plastic");
  plastic->shade(ctx);  // ambient + diffuse + specular all read the lights
  plastic->shade(ctx);  // same grid, same context: still cached
  EXPECT_EQ(amb->calls, 1);
  EXPECT_EQ(key->calls, 1);
  // A new grid evaluates them again.
  ShadingGrid g2 = flatGrid(4, 4);
  shade(*plastic, g2, lights);
  EXPECT_EQ(key->calls, 2);
  // invalidateLights() forces re-evaluation.
  ctx.invalidateLights();
  ctx.light(1);
  EXPECT_EQ(key->calls, 3);
}

TEST(Illuminance, RunFlagsAreRespected) {
  ShadingGrid g = flatGrid(4, 4);
  auto key = std::make_shared<CountingLight>(glm::vec3(0, 0, -1), glm::vec3(1.0f));
  LightList lights{key};
  ShadingContext ctx(g, lights);
  auto& run = ctx.runFlags();
  ASSERT_EQ(run.size(), g.size());
  for (uint8_t f : run) EXPECT_EQ(f, 1);
  for (size_t i = 0; i < run.size(); ++i) run[i] = uint8_t(i % 3 != 0);
  const glm::vec3 sentinel(-7.0f);
  g.Ci.setVarying(g.size(), sentinel);
  g.Oi.setVarying(g.size(), sentinel);
  surface("plastic")->shade(ctx);
  EXPECT_EQ(key->lastRunFlags, run);
  for (size_t i = 0; i < g.size(); ++i) {
    if (run[i]) {
      EXPECT_NE(g.Ci.values[i], sentinel) << i;
      EXPECT_EQ(g.Oi.values[i], glm::vec3(1.0f)) << i;
    } else {
      EXPECT_EQ(g.Ci.values[i], sentinel) << i;
      EXPECT_EQ(g.Oi.values[i], sentinel) << i;
    }
  }
  // The helpers leave switched-off entries of their outputs alone too.
  std::vector<glm::vec3> out(g.size(), sentinel);
  diffuse(ctx, std::vector<glm::vec3>{glm::vec3(0, 0, -1)}, out);
  for (size_t i = 0; i < g.size(); ++i) EXPECT_EQ(out[i] == sentinel, !run[i]) << i;
}

TEST(Illuminance, NullLightContributesNothing) {
  ShadingGrid g = flatGrid(2, 2);
  LightList lights{nullptr, std::make_shared<CountingLight>(glm::vec3(0, 0, -1), glm::vec3(1.0f))};
  shade(*surface("matte"), g, lights);
  for (auto& c : g.Ci.values) EXPECT_FLOAT_EQ(c.x, 1.0f);
}

}  // namespace
}  // namespace reyes
