// light pointlight(float intensity = 1; color lightcolor = 1;
//                  point from = point "shader" (0,0,0);)
//   illuminate(from) Cl = intensity * lightcolor / (L.L);
// A surface point at the light (d = 0) gets L = 0, Cl = 0, and the 1/d^2
// falloff is capped at kMaxFalloff so that Cl stays finite.
#include "core/shading/builtin_shaders.h"
#include "core/shading/light_falloff.h"

namespace reyes {

namespace {

class PointLight final : public LightShader {
 public:
  PointLight(glm::vec3 from, glm::vec3 color) : from_(from), color_(color) {}
  const std::string& name() const override { return name_; }
  bool isAmbient() const override { return false; }
  bool mayReach(const glm::vec3&, float) const override { return color_ != glm::vec3(0.0f); }

  void illuminate(const ShadingGrid& grid, const std::vector<uint8_t>& run, std::vector<glm::vec3>& L,
                  std::vector<glm::vec3>& Cl) const override {
    const VarRef<glm::vec3> P(grid.P, glm::vec3(0.0f));
    for (size_t i = 0, n = grid.size(); i < n; ++i) {
      if (!run[i]) continue;
      const glm::vec3 toLight = from_ - P[i];
      const float d2 = glm::dot(toLight, toLight);
      if (!(d2 > 0.0f)) {
        L[i] = glm::vec3(0.0f);
        Cl[i] = glm::vec3(0.0f);
        continue;
      }
      L[i] = toLight;
      Cl[i] = color_ * inverseSquareFalloff(d2);
    }
  }

 private:
  std::string name_ = "pointlight";
  glm::vec3 from_;   // camera space
  glm::vec3 color_;  // intensity * lightcolor
};

}  // namespace

std::shared_ptr<const LightShader> makePointLight(const ShaderParams& p, const glm::dmat4& cameraFromShader) {
  const float intensity = p.getFloat("intensity", 1.0f);
  const glm::vec3 color = p.getColor("lightcolor", glm::vec3(1.0f));
  const glm::dvec3 from = toCamera(cameraFromShader, p.getPoint("from", glm::dvec3(0, 0, 0)));
  return std::make_shared<PointLight>(glm::vec3(from), intensity * color);
}

}  // namespace reyes
