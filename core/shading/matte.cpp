// surface matte(float Ka = 1; float Kd = 1;)
//   Nf = faceforward(normalize(N), I); Oi = Os;
//   Ci = Os * Cs * (Ka*ambient() + Kd*diffuse(Nf));
#include <vector>

#include "core/shading/builtin_shaders.h"
#include "core/shading/illuminance.h"

namespace reyes {

namespace {

class MatteSurface final : public SurfaceShader {
 public:
  MatteSurface(float Ka, float Kd) : Ka_(Ka), Kd_(Kd) {}
  const std::string& name() const override { return name_; }
  bool opacityIsOs() const override { return true; }

  void shade(ShadingContext& ctx) const override {
    ShadingGrid& g = ctx.grid();
    prepareOutputs(g);
    const size_t n = g.size();
    const auto& run = ctx.runFlags();
    std::vector<glm::vec3> Nf(n), amb(n), diff(n);
    frontNormal(ctx, Nf);
    ambient(ctx, amb);
    diffuse(ctx, Nf, diff);
    const VarRef<glm::vec3> Cs(g.Cs, glm::vec3(1.0f)), Os(g.Os, glm::vec3(1.0f));
    for (size_t i = 0; i < n; ++i) {
      if (!run[i]) continue;
      g.Oi.values[i] = finiteOrZero(ctx, Os[i]);
      g.Ci.values[i] = finiteOrZero(ctx, Os[i] * Cs[i] * (Ka_ * amb[i] + Kd_ * diff[i]));
    }
  }

 private:
  std::string name_ = "matte";
  float Ka_, Kd_;
};

}  // namespace

std::shared_ptr<const SurfaceShader> makeMatteSurface(const ShaderParams& p) {
  return std::make_shared<MatteSurface>(p.getFloat("Ka", 1.0f), p.getFloat("Kd", 1.0f));
}

}  // namespace reyes
