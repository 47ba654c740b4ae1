// light ambientlight(float intensity = 1; color lightcolor = 1;)
//   Cl = intensity * lightcolor;   (no direction: L = 0)
#include "core/shading/builtin_shaders.h"

namespace reyes {

namespace {

class AmbientLight final : public LightShader {
 public:
  explicit AmbientLight(glm::vec3 color) : color_(color) {}
  const std::string& name() const override { return name_; }
  bool isAmbient() const override { return true; }
  bool mayReach(const glm::vec3&, float) const override { return color_ != glm::vec3(0.0f); }

  void illuminate(const ShadingGrid& grid, const std::vector<uint8_t>& run, std::vector<glm::vec3>& L,
                  std::vector<glm::vec3>& Cl) const override {
    for (size_t i = 0, n = grid.size(); i < n; ++i) {
      if (!run[i]) continue;
      L[i] = glm::vec3(0.0f);
      Cl[i] = color_;
    }
  }

 private:
  std::string name_ = "ambientlight";
  glm::vec3 color_;  // intensity * lightcolor
};

}  // namespace

std::shared_ptr<const LightShader> makeAmbientLight(const ShaderParams& p) {
  const float intensity = p.getFloat("intensity", 1.0f);
  const glm::vec3 color = p.getColor("lightcolor", glm::vec3(1.0f));
  return std::make_shared<AmbientLight>(intensity * color);
}

}  // namespace reyes
