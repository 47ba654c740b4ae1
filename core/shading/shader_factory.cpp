// Surface "name" ... and LightSource "name" ...: the built-in standard shaders
// by name (RenderMan Interface Specification 3.2, Appendix A).
#include "core/shading/builtin_shaders.h"

namespace reyes {

std::shared_ptr<const SurfaceShader> makeSurfaceShader(const std::string& name, const ParamList& params,
                                                       const FileLoc& loc) {
  // With a texture, paintedplastic and shinymetal are the Shading Language
  // ones (shaders/*.sl); without, they are plastic and metal.
  if (name == "paintedplastic" || name == "shinymetal")
    if (const Param* t = params.find("texturename"); t && t->decl.isString() && !t->strings.empty() &&
                                                     !t->strings[0].empty())
      return nullptr;
  const ShaderParams p(params, "Surface", name, loc);
  if (name == "constant") return makeConstantSurface(p);
  if (name == "matte") return makeMatteSurface(p);
  if (name == "metal" || name == "shinymetal") return makeMetalSurface(p);
  if (name == "plastic" || name == "paintedplastic") return makePlasticSurface(p);
  if (name == "defaultsurface") return makeDefaultSurface(p);
  return nullptr;
}

std::shared_ptr<const LightShader> makeLightShader(const std::string& name, const ParamList& params,
                                                   const glm::dmat4& cameraFromShader, const FileLoc& loc) {
  const ShaderParams p(params, "LightSource", name, loc);
  if (name == "ambientlight") return makeAmbientLight(p);
  if (name == "distantlight") return makeDistantLight(p, cameraFromShader);
  if (name == "pointlight") return makePointLight(p, cameraFromShader);
  if (name == "spotlight") return makeSpotLight(p, cameraFromShader);
  return nullptr;
}

}  // namespace reyes
