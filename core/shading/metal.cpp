// surface metal(float Ka = 1; float Ks = 1; float roughness = .1;)
//   Nf = faceforward(normalize(N), I); V = -normalize(I); Oi = Os;
//   Ci = Os * Cs * (Ka*ambient() + Ks*specular(Nf, V, roughness));
// shinymetal with no environment map is metal (with one it is
// shaders/shinymetal.sl: shader_factory.cpp).
#include <vector>

#include "core/shading/builtin_shaders.h"
#include "core/shading/illuminance.h"

namespace reyes {

namespace {

class MetalSurface final : public SurfaceShader {
 public:
  MetalSurface(std::string name, float Ka, float Ks, float roughness)
      : name_(std::move(name)), Ka_(Ka), Ks_(Ks), roughness_(roughness) {}
  const std::string& name() const override { return name_; }
  bool opacityIsOs() const override { return true; }

  void shade(ShadingContext& ctx) const override {
    ShadingGrid& g = ctx.grid();
    prepareOutputs(g);
    const size_t n = g.size();
    const auto& run = ctx.runFlags();
    std::vector<glm::vec3> Nf(n), V(n), amb(n), spec(n);
    frontNormal(ctx, Nf);
    viewVector(ctx, V);
    ambient(ctx, amb);
    specular(ctx, Nf, V, roughness_, spec);
    const VarRef<glm::vec3> Cs(g.Cs, glm::vec3(1.0f)), Os(g.Os, glm::vec3(1.0f));
    for (size_t i = 0; i < n; ++i) {
      if (!run[i]) continue;
      g.Oi.values[i] = finiteOrZero(ctx, Os[i]);
      g.Ci.values[i] = finiteOrZero(ctx, Os[i] * Cs[i] * (Ka_ * amb[i] + Ks_ * spec[i]));
    }
  }

 private:
  std::string name_;
  float Ka_, Ks_, roughness_;
};

}  // namespace

std::shared_ptr<const SurfaceShader> makeMetalSurface(const ShaderParams& p) {
  const float Ka = p.getFloat("Ka", 1.0f);
  const float Ks = p.getFloat("Ks", 1.0f);
  const float roughness = p.getFloat("roughness", 0.1f);
  if (roughness < 0.0f) p.fail("roughness", "must not be negative, got " + std::to_string(roughness));
  if (p.shader() == "shinymetal") {
    p.getFloat("Kr", 1.0f);  // known parameters without an effect when there is no map
    p.getString("texturename", "");
  }
  return std::make_shared<MetalSurface>(p.shader(), Ka, Ks, roughness);
}

}  // namespace reyes
