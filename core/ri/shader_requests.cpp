// Shaders: Surface, LightSource / AreaLightSource, Illuminate, Displacement,
// Atmosphere and Imager. Every shader is a Shading Language shader found on
// the shader search path (core/sl/shader_search.h), whose "@" is the
// standard library built into the program (core/stdlib); the name "null"
// binds no displacement, atmosphere or imager.
#include <algorithm>
#include <cstdio>
#include <mutex>

#include "core/ri/context.h"
#include "core/ri/request_args.h"
#include "core/shading/shader.h"
#include "core/sl/error.h"
#include "core/sl/shader_search.h"
#include "core/sl/sl_shader.h"
#include "core/stdlib/standard_library.h"
#include "core/util/quote.h"

namespace reyes {

namespace {

// The compiled shader `name`, or nullopt when none is on the search path.
// The standard library comes last even when the search path leaves "@" out,
// so that its shaders are always there. A shader that does not compile fails
// the request with the compiler's message.
std::optional<sl::FoundShader> findSlShader(const std::string& name, const std::string& searchPath,
                                            sl::ShaderFiles* files,
                                            const FileLoc& at, RequestArgs& args) {
  stdlib::StandardShaderFiles withStandard(files);
  std::optional<sl::FoundShader> found;
  try {
    found = sl::findShader(name, searchPath, at.file ? *at.file : std::string(), &withStandard);
  } catch (const sl::SlError& e) {
    args.fail(at, "shader " + quote(name) + ": " + e.what());
  }
  if (!found)
    if (auto program = stdlib::standardShader(name)) found = sl::FoundShader{program, stdlib::standardShaderPath(name)};
  if (found) found->standard = stdlib::isStandardShaderPath(found->path);
  return found;
}

ParamType paramTypeOf(sl::Base base) {
  switch (base) {
    case sl::Base::Color: return ParamType::Color;
    case sl::Base::Point: return ParamType::Point;
    case sl::Base::Vector: return ParamType::Vector;
    case sl::Base::Normal: return ParamType::Normal;
    case sl::Base::Matrix: return ParamType::Matrix;
    case sl::Base::String: return ParamType::String;
    default: return ParamType::Float;
  }
}

// The parameters a compiled shader declares, as the RIB may pass them
// without Declare (renderers read a shader's parameters from the shader).
DeclarationTable declarationsOf(const sl::Program& program) {
  DeclarationTable table{DeclarationTable::Empty{}};
  for (const sl::ParamInfo& pa : program.params) {
    const sl::Register& r = program.regs[size_t(pa.reg)];
    Declaration d;
    d.type = paramTypeOf(r.type.base);
    d.arraySize = std::max(1, r.type.arrayLength);
    table.declare(r.name, d);
  }
  return table;
}

}  // namespace

ParamList RiContext::shaderParams(RequestArgs& args, const std::string& name, const std::string& kind,
                                  const FileLoc& at, std::optional<sl::FoundShader>& found) {
  // The same name, search path and RIB file find the same shader. (A name
  // longer than any path is not kept: no file has it, so it is looked for
  // at no cost, and a hostile 50 MB name must not be copied once more.)
  constexpr size_t kLongestKept = 4096;
  if (name.size() > kLongestKept) {
    found = findSlShader(name, options_.shaderSearchPath, shaderFiles_, at, args);
  } else {
    std::string key = name + '\0' + options_.shaderSearchPath + '\0' + (at.file ? *at.file : std::string());
    auto known = shadersFound_.find(key);
    if (known == shadersFound_.end()) {
      std::optional<sl::FoundShader> lookedUp = findSlShader(name, options_.shaderSearchPath, shaderFiles_, at, args);
      known = shadersFound_.emplace(std::move(key), std::move(lookedUp)).first;
    }
    found = known->second;
  }
  if (found && found->program->kind != kind)
    args.fail(at, "shader " + quote(name) + " (" + found->path + ") is a " + found->program->kind + " shader, not a " +
                      kind + " shader");
  if (!found || !args.hasUndeclaredParams()) return args.params();
  const DeclarationTable declared = declarationsOf(*found->program);
  return args.params(UndeclaredParams::WarnAndSkip, &declared);
}

sl::ShaderSetup RiContext::slSetup() const {
  sl::ShaderSetup setup;
  setup.cameraFromShader = ctm_;
  setup.cameraFromWorld = cameraFromWorld_;
  setup.namedSpaces = coordinateSystems_;
  if (!textures_) textures_ = makeTextureContext(FileLoc{});
  setup.textures = textures_;
  setup.nearClip = options_.nearClip;
  setup.farClip = options_.farClip;
  setup.options.format[0] = float(options_.xResolution);
  setup.options.format[1] = float(options_.yResolution);
  setup.options.format[2] = options_.pixelAspectRatio;
  setup.options.frameAspectRatio = options_.frameAspectRatio.value_or(
      float(options_.xResolution) * options_.pixelAspectRatio / float(options_.yResolution));
  for (int k = 0; k < 4; ++k) setup.options.cropWindow[k] = options_.cropWindow[k];
  setup.options.depthOfField[0] = options_.fStop;
  setup.options.depthOfField[1] = options_.focalLength;
  setup.options.depthOfField[2] = options_.focalDistance;
  setup.options.shutter[0] = options_.shutterOpen;
  setup.options.shutter[1] = options_.shutterClose;
  setup.options.clipping[0] = options_.nearClip;
  setup.options.clipping[1] = options_.farClip;
  setup.options.user = options_.user;
  // printf() writes to stderr, each string whole (grids shade in parallel).
  setup.print = [](const std::string& text) {
    static std::mutex mutex;
    std::lock_guard lock(mutex);
    std::fputs(text.c_str(), stderr);
    std::fflush(stderr);
  };
  // Run-time errors go through the shading context to the renderer (the
  // sink of a server's parse is gone by the time it renders).
  return setup;
}

void RiContext::noteTextureNames(const sl::Program& program, const ParamList& params) const {
  if (!textureNames_) return;
  for (const sl::ParamInfo& pa : program.params) {
    const sl::Register& r = program.regs[size_t(pa.reg)];
    if (r.type.base != sl::Base::String) continue;
    const Param* p = params.find(r.name);
    for (const std::string& value : p && p->decl.isString() ? p->strings : pa.defaultStrings)
      if (!value.empty()) textureNames_(value, *textures_);
  }
}

// Surface "name" ...parameterlist...
void RiContext::surface(RequestArgs& args) {
  const FileLoc at = args.nextLoc();
  std::string name = args.string("a shader name");
  std::optional<sl::FoundShader> found;
  ParamList params = shaderParams(args, name, "surface", at, found);
  if (!found) args.fail(at, "unknown surface shader " + quote(name) + "; the current surface is kept");
  const sl::ShaderSetup setup = slSetup();
  std::shared_ptr<const SurfaceShader> shader = lastSurface_.find(found->program, params, setup);
  if (!shader) {
    shader = sl::makeSlSurface(found->program, params, setup, args.loc());
    lastSurface_.remember(found->program, params, setup, shader);
  }
  if (found->standard)
    stdlib::checkStandardParams(*found->program, params, ctm_, args.name(), args.loc());
  noteTextureNames(*found->program, params);
  warnUnusedParams(params, args.name(), quote(name), sink_);
  editAttributes().surface = std::move(shader);
}

std::shared_ptr<const sl::Program> RiContext::slOnlyShader(RequestArgs& args, const std::string& kind,
                                                          const std::string& slot, std::string& name,
                                                          ParamList& params) {
  const FileLoc at = args.nextLoc();
  name = args.string("a shader name");
  if (name == "null") {
    params = args.params();
    for (const Param& p : params.params()) p.used = true;
    return nullptr;
  }
  std::optional<sl::FoundShader> found;
  params = shaderParams(args, name, kind, at, found);
  if (!found) args.fail(at, "unknown " + kind + " shader " + quote(name) + "; the current " + slot + " is kept");
  return found->program;
}

// Displacement "name" ...parameterlist...
void RiContext::displacement(RequestArgs& args) {
  std::string name;
  ParamList params;
  auto program = slOnlyShader(args, "displacement", "displacement", name, params);
  editAttributes().displacement = program ? sl::makeSlDisplacement(program, params, slSetup(), args.loc()) : nullptr;
  warnUnusedParams(params, args.name(), quote(name), sink_);
}

// Atmosphere "name" ...parameterlist...
void RiContext::atmosphere(RequestArgs& args) {
  std::string name;
  ParamList params;
  auto program = slOnlyShader(args, "volume", "atmosphere", name, params);
  editAttributes().atmosphere = program ? sl::makeSlVolume(program, params, slSetup(), args.loc()) : nullptr;
  warnUnusedParams(params, args.name(), quote(name), sink_);
}

// Imager "name" ...parameterlist...  (an option: before WorldBegin)
void RiContext::imager(RequestArgs& args) {
  std::string name;
  ParamList params;
  auto program = slOnlyShader(args, "imager", "imager", name, params);
  options_.imager = program ? sl::makeSlImager(program, params, slSetup(), args.loc()) : nullptr;
  warnUnusedParams(params, args.name(), quote(name), sink_);
}

// LightSource "name" handle ...parameterlist...
// AreaLightSource "name" handle ...parameterlist...  (treated as LightSource)
// The light is placed by the current transformation and switched on.
void RiContext::lightSource(RequestArgs& args) {
  const FileLoc at = args.nextLoc();
  std::string name = args.string("a shader name");
  std::string handle = args.handle("a light handle");
  std::optional<sl::FoundShader> found;
  ParamList params = shaderParams(args, name, "light", at, found);
  if (args.name() == "AreaLightSource")
    sink_.warnOnce("AreaLightSource", args.loc(), args.name(),
                   "area lights are not supported yet; treated as a LightSource");
  if (!found) args.fail(at, "unknown light shader " + quote(name) + "; ignored");
  std::shared_ptr<const LightShader> light = sl::makeSlLight(found->program, params, slSetup(), args.loc());
  if (found->standard)
    stdlib::checkStandardParams(*found->program, params, ctm_, args.name(), args.loc());
  noteTextureNames(*found->program, params);
  warnUnusedParams(params, args.name(), quote(name), sink_);
  lights_.push_back(light);
  lightHandles_[handle] = light;
  editAttributes().lights.push_back(std::move(light));
}

// Illuminate handle onoff
void RiContext::illuminate(RequestArgs& args) {
  const FileLoc at = args.nextLoc();
  std::string handle = args.handle("a light handle");
  int on = args.integer("0 or 1");
  args.expectEnd();
  auto it = lightHandles_.find(handle);
  if (it == lightHandles_.end()) args.fail(at, "no light has the handle " + clipped(handle));
  const auto& light = it->second;
  auto& lights = editAttributes().lights;
  auto found = std::find(lights.begin(), lights.end(), light);
  if (on && found == lights.end()) lights.push_back(light);
  if (!on && found != lights.end()) lights.erase(found);
}

}  // namespace reyes
