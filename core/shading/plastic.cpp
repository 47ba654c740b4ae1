// surface plastic(float Ka = 1; float Kd = .5; float Ks = .5; float roughness = .1;
//                 color specularcolor = 1;)
//   Nf = faceforward(normalize(N), I); V = -normalize(I); Oi = Os;
//   Ci = Os * (Cs * (Ka*ambient() + Kd*diffuse(Nf)) +
//              specularcolor * Ks*specular(Nf, V, roughness));
// paintedplastic with no texture is plastic (with a texture it is
// shaders/paintedplastic.sl: shader_factory.cpp).
#include <vector>

#include "core/shading/builtin_shaders.h"
#include "core/shading/illuminance.h"

namespace reyes {

namespace {

class PlasticSurface final : public SurfaceShader {
 public:
  PlasticSurface(std::string name, float Ka, float Kd, float Ks, float roughness, glm::vec3 specularColor)
      : name_(std::move(name)), Ka_(Ka), Kd_(Kd), roughness_(roughness), KsSpecular_(Ks * specularColor) {}
  const std::string& name() const override { return name_; }
  bool opacityIsOs() const override { return true; }

  void shade(ShadingContext& ctx) const override {
    ShadingGrid& g = ctx.grid();
    prepareOutputs(g);
    const size_t n = g.size();
    const auto& run = ctx.runFlags();
    std::vector<glm::vec3> Nf(n), V(n), amb(n), diff(n), spec(n);
    frontNormal(ctx, Nf);
    viewVector(ctx, V);
    ambient(ctx, amb);
    diffuse(ctx, Nf, diff);
    specular(ctx, Nf, V, roughness_, spec);
    const VarRef<glm::vec3> Cs(g.Cs, glm::vec3(1.0f)), Os(g.Os, glm::vec3(1.0f));
    for (size_t i = 0; i < n; ++i) {
      if (!run[i]) continue;
      g.Oi.values[i] = finiteOrZero(ctx, Os[i]);
      g.Ci.values[i] =
          finiteOrZero(ctx, Os[i] * (Cs[i] * (Ka_ * amb[i] + Kd_ * diff[i]) + KsSpecular_ * spec[i]));
    }
  }

 private:
  std::string name_;
  float Ka_, Kd_, roughness_;
  glm::vec3 KsSpecular_;  // Ks * specularcolor, once per shader
};

}  // namespace

std::shared_ptr<const SurfaceShader> makePlasticSurface(const ShaderParams& p) {
  const float Ka = p.getFloat("Ka", 1.0f);
  const float Kd = p.getFloat("Kd", 0.5f);
  const float Ks = p.getFloat("Ks", 0.5f);
  const float roughness = p.getFloat("roughness", 0.1f);
  if (roughness < 0.0f) p.fail("roughness", "must not be negative, got " + std::to_string(roughness));
  const glm::vec3 specularColor = p.getColor("specularcolor", glm::vec3(1.0f));
  if (p.shader() == "paintedplastic") p.getString("texturename", "");  // empty: no texture
  return std::make_shared<PlasticSurface>(p.shader(), Ka, Kd, Ks, roughness, specularColor);
}

}  // namespace reyes
