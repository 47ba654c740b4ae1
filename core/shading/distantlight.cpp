// light distantlight(float intensity = 1; color lightcolor = 1;
//                    point from = point "shader" (0,0,0); point to = point "shader" (0,0,1);)
//   solar(to - from, 0) Cl = intensity * lightcolor;
// The light travels along to - from, so L (surface towards the light) is
// from - to, the same at every point; it is stored unit length.
#include "core/shading/builtin_shaders.h"
#include "core/util/diagnostics.h"

namespace reyes {

namespace {

class DistantLight final : public LightShader {
 public:
  DistantLight(glm::vec3 towardsLight, glm::vec3 color) : towardsLight_(towardsLight), color_(color) {}
  const std::string& name() const override { return name_; }
  bool isAmbient() const override { return false; }
  bool mayReach(const glm::vec3&, float) const override { return color_ != glm::vec3(0.0f); }

  void illuminate(const ShadingGrid& grid, const std::vector<uint8_t>& run, std::vector<glm::vec3>& L,
                  std::vector<glm::vec3>& Cl) const override {
    for (size_t i = 0, n = grid.size(); i < n; ++i) {
      if (!run[i]) continue;
      L[i] = towardsLight_;
      Cl[i] = color_;
    }
  }

 private:
  std::string name_ = "distantlight";
  glm::vec3 towardsLight_;  // camera space, unit length
  glm::vec3 color_;         // intensity * lightcolor
};

}  // namespace

std::shared_ptr<const LightShader> makeDistantLight(const ShaderParams& p, const glm::dmat4& cameraFromShader) {
  const float intensity = p.getFloat("intensity", 1.0f);
  const glm::vec3 color = p.getColor("lightcolor", glm::vec3(1.0f));
  const glm::dvec3 from = toCamera(cameraFromShader, p.getPoint("from", glm::dvec3(0, 0, 0)));
  const glm::dvec3 to = toCamera(cameraFromShader, p.getPoint("to", glm::dvec3(0, 0, 1)));
  const glm::dvec3 d = from - to;
  const double len = glm::length(d);
  if (!(len > 0.0) || !std::isfinite(len))
    throw RibError(p.loc(), p.request(), "distantlight: \"from\" and \"to\" are the same point in camera space, "
                                         "so the light has no direction");
  return std::make_shared<DistantLight>(glm::vec3(d / len), intensity * color);
}

}  // namespace reyes
