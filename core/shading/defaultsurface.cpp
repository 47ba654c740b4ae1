// surface defaultsurface(float Kd = .8, Ka = .2)
//   d = normalize(I).normalize(N); Ci = Os * Cs * (Ka + Kd*d*d); Oi = Os;
// Lights are not used: the surface is lit as if from the eye.
#include "core/shading/builtin_shaders.h"
#include "core/shading/illuminance.h"

namespace reyes {

namespace {

class DefaultSurface final : public SurfaceShader {
 public:
  DefaultSurface(float Ka, float Kd) : Ka_(Ka), Kd_(Kd) {}
  const std::string& name() const override { return name_; }
  bool opacityIsOs() const override { return true; }

  void shade(ShadingContext& ctx) const override {
    ShadingGrid& g = ctx.grid();
    prepareOutputs(g);
    const size_t n = g.size();
    const auto& run = ctx.runFlags();
    const GridVar<glm::vec3>& shadingN = g.N.present() ? g.N : g.Ng;
    const VarRef<glm::vec3> N(shadingN, glm::vec3(0.0f)), P(g.P, glm::vec3(0.0f));
    const bool haveI = g.I.values.size() == n;
    const VarRef<glm::vec3> Cs(g.Cs, glm::vec3(1.0f)), Os(g.Os, glm::vec3(1.0f));
    for (size_t i = 0; i < n; ++i) {
      if (!run[i]) continue;
      const glm::vec3 I = haveI ? g.I.values[i] : P[i] - g.E;
      const float d = glm::dot(safeNormalize(I), safeNormalize(N[i]));
      g.Oi.values[i] = finiteOrZero(ctx, Os[i]);
      g.Ci.values[i] = finiteOrZero(ctx, Os[i] * Cs[i] * (Ka_ + Kd_ * d * d));
    }
  }

 private:
  std::string name_ = "defaultsurface";
  float Ka_, Kd_;
};

}  // namespace

std::shared_ptr<const SurfaceShader> makeDefaultSurface(const ShaderParams& p) {
  return std::make_shared<DefaultSurface>(p.getFloat("Ka", 0.2f), p.getFloat("Kd", 0.8f));
}

}  // namespace reyes
