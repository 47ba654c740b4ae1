// light spotlight(float intensity = 1; color lightcolor = 1;
//                 point from = point "shader" (0,0,0); point to = point "shader" (0,0,1);
//                 float coneangle = radians(30); float conedeltaangle = radians(5);
//                 float beamdistribution = 2;)
//   A = normalize(to - from);
//   illuminate(from, A, coneangle) {
//     cosangle = L.A / length(L);                      (L from the light to the surface)
//     atten = pow(cosangle, beamdistribution) / (L.L);
//     atten *= smoothstep(cos(coneangle), cos(coneangle - conedeltaangle), cosangle);
//     Cl = atten * intensity * lightcolor; }
// Outside the cone (and exactly on its edge) Cl = 0. pow() sees max(cosangle, 0)
// so that a cone wider than 90 degrees cannot produce NaN.
#include <cmath>

#include "core/shading/builtin_shaders.h"
#include "core/shading/light_falloff.h"
#include "core/util/diagnostics.h"

namespace reyes {

namespace {

// RSL smoothstep: 0 below lo, 1 at or above hi, Hermite in between (lo < hi).
inline float smoothstepRsl(float lo, float hi, float x) {
  if (x < lo) return 0.0f;
  if (x >= hi) return 1.0f;
  const float t = (x - lo) / (hi - lo);
  return t * t * (3.0f - 2.0f * t);
}

class SpotLight final : public LightShader {
 public:
  SpotLight(glm::vec3 from, glm::vec3 axis, glm::vec3 color, float coneAngle, float coneDeltaAngle, float beam)
      : from_(from),
        axis_(axis),
        color_(color),
        cosOuter_(std::cos(coneAngle)),
        cosInner_(std::cos(coneAngle - coneDeltaAngle)),
        beam_(beam) {}
  const std::string& name() const override { return name_; }
  bool isAmbient() const override { return false; }

  bool mayReach(const glm::vec3& centre, float radius) const override {
    if (color_ == glm::vec3(0.0f)) return false;
    const glm::vec3 v = centre - from_;
    const float d = glm::length(v);
    if (!(d > radius) || !std::isfinite(d)) return true;  // the light is inside the ball
    // The ball is seen from the light within asin(radius / d) of its centre:
    // outside the cone widened by that angle, no point of it is lit.
    const double reach = std::acos(double(cosOuter_)) + std::asin(double(radius) / double(d));
    if (reach >= 3.14159265358979) return true;
    return double(glm::dot(v, axis_)) / double(d) > std::cos(reach) - 1e-6;
  }

  void illuminate(const ShadingGrid& grid, const std::vector<uint8_t>& run, std::vector<glm::vec3>& L,
                  std::vector<glm::vec3>& Cl) const override {
    const VarRef<glm::vec3> P(grid.P, glm::vec3(0.0f));
    for (size_t i = 0, n = grid.size(); i < n; ++i) {
      if (!run[i]) continue;
      const glm::vec3 toLight = from_ - P[i];
      const float d2 = glm::dot(toLight, toLight);
      L[i] = toLight;
      Cl[i] = glm::vec3(0.0f);
      if (!(d2 > 0.0f)) {
        L[i] = glm::vec3(0.0f);
        continue;
      }
      const float cosangle = -glm::dot(toLight, axis_) / std::sqrt(d2);
      if (!(cosangle > cosOuter_)) continue;  // outside illuminate()'s cone
      float atten = std::pow(std::max(cosangle, 0.0f), beam_) * inverseSquareFalloff(d2);
      atten *= smoothstepRsl(cosOuter_, cosInner_, cosangle);
      Cl[i] = color_ * atten;
    }
  }

 private:
  std::string name_ = "spotlight";
  glm::vec3 from_, axis_;  // camera space; axis unit length
  glm::vec3 color_;        // intensity * lightcolor
  float cosOuter_, cosInner_, beam_;
};

}  // namespace

std::shared_ptr<const LightShader> makeSpotLight(const ShaderParams& p, const glm::dmat4& cameraFromShader) {
  const float intensity = p.getFloat("intensity", 1.0f);
  const glm::vec3 color = p.getColor("lightcolor", glm::vec3(1.0f));
  const glm::dvec3 from = toCamera(cameraFromShader, p.getPoint("from", glm::dvec3(0, 0, 0)));
  const glm::dvec3 to = toCamera(cameraFromShader, p.getPoint("to", glm::dvec3(0, 0, 1)));
  const float coneAngle = p.getFloat("coneangle", float(glm::radians(30.0)));
  const float coneDeltaAngle = p.getFloat("conedeltaangle", float(glm::radians(5.0)));
  const float beam = p.getFloat("beamdistribution", 2.0f);
  const glm::dvec3 d = to - from;
  const double len = glm::length(d);
  if (!(len > 0.0) || !std::isfinite(len))
    throw RibError(p.loc(), p.request(), "spotlight: \"from\" and \"to\" are the same point in camera space, "
                                         "so the light has no direction");
  return std::make_shared<SpotLight>(glm::vec3(from), glm::vec3(d / len), intensity * color, coneAngle,
                                     coneDeltaAngle, beam);
}

}  // namespace reyes
