// surface constant() { Oi = Os; Ci = Os * Cs; }
#include "core/shading/builtin_shaders.h"

namespace reyes {

namespace {

class ConstantSurface final : public SurfaceShader {
 public:
  const std::string& name() const override { return name_; }
  bool opacityIsOs() const override { return true; }

  void shade(ShadingContext& ctx) const override {
    ShadingGrid& g = ctx.grid();
    prepareOutputs(g);
    const auto& run = ctx.runFlags();
    const VarRef<glm::vec3> Cs(g.Cs, glm::vec3(1.0f)), Os(g.Os, glm::vec3(1.0f));
    for (size_t i = 0, n = g.size(); i < n; ++i) {
      if (!run[i]) continue;
      g.Oi.values[i] = finiteOrZero(ctx, Os[i]);
      g.Ci.values[i] = finiteOrZero(ctx, Os[i] * Cs[i]);
    }
  }

 private:
  std::string name_ = "constant";
};

}  // namespace

std::shared_ptr<const SurfaceShader> makeConstantSurface(const ShaderParams&) {
  return std::make_shared<ConstantSurface>();
}

}  // namespace reyes
