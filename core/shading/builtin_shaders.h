#pragma once
// The built-in standard shaders of the RenderMan Interface Specification 3.2,
// Appendix A, one per file (constant.cpp, matte.cpp, ...). Each reads its
// parameters with their defaults; shader_factory.cpp maps names to these.
#include <cmath>
#include <memory>

#include <glm/glm.hpp>

#include "core/shading/shader.h"
#include "core/shading/shader_params.h"
#include "core/shading/varref.h"

namespace reyes {

std::shared_ptr<const SurfaceShader> makeConstantSurface(const ShaderParams& params);
std::shared_ptr<const SurfaceShader> makeMatteSurface(const ShaderParams& params);
std::shared_ptr<const SurfaceShader> makeMetalSurface(const ShaderParams& params);
std::shared_ptr<const SurfaceShader> makePlasticSurface(const ShaderParams& params);
std::shared_ptr<const SurfaceShader> makeDefaultSurface(const ShaderParams& params);

std::shared_ptr<const LightShader> makeAmbientLight(const ShaderParams& params);
std::shared_ptr<const LightShader> makeDistantLight(const ShaderParams& params, const glm::dmat4& cameraFromShader);
std::shared_ptr<const LightShader> makePointLight(const ShaderParams& params, const glm::dmat4& cameraFromShader);
std::shared_ptr<const LightShader> makeSpotLight(const ShaderParams& params, const glm::dmat4& cameraFromShader);

// Shared by the surfaces: make Ci and Oi varying over the grid (keeping values
// already there), and the final write of one vertex with non-finite
// components replaced by 0 so that no NaN leaves a shader.
void prepareOutputs(ShadingGrid& grid);
// The replacement is counted in the context, so the renderer can report it.
inline glm::vec3 finiteOrZero(ShadingContext& ctx, const glm::vec3& c) {
  if (std::isfinite(c.x) && std::isfinite(c.y) && std::isfinite(c.z)) return c;
  ctx.noteNonFinite();
  return glm::vec3(std::isfinite(c.x) ? c.x : 0.0f, std::isfinite(c.y) ? c.y : 0.0f,
                   std::isfinite(c.z) ? c.z : 0.0f);
}
// Transforms a shader-space point to camera space (double precision).
glm::dvec3 toCamera(const glm::dmat4& cameraFromShader, const glm::dvec3& p);

}  // namespace reyes
