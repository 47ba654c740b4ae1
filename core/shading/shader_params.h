#pragma once
// Reads a built-in shader's parameters, each with its default at the call, and
// checks their types: a parameter of the wrong type or size throws RibError at
// the parameter's own location. Parameters a shader does not know are never
// looked up, so they stay unmarked for the caller to report.
#include <string>

#include <glm/glm.hpp>

#include "core/scene/params.h"
#include "core/util/fileloc.h"

namespace reyes {

class ShaderParams {
 public:
  // request: "Surface" or "LightSource"; shader: the shader's name; loc: where
  // the request was written (used when a parameter carries no location).
  ShaderParams(const ParamList& params, std::string request, std::string shader, FileLoc loc);

  float getFloat(const std::string& name, float fallback) const;
  glm::vec3 getColor(const std::string& name, const glm::vec3& fallback) const;
  // Points stay in double until they are transformed to camera space.
  glm::dvec3 getPoint(const std::string& name, const glm::dvec3& fallback) const;
  std::string getString(const std::string& name, const std::string& fallback) const;

  // Throws RibError at the location of `name` (or of the request).
  [[noreturn]] void fail(const std::string& name, const std::string& message) const;
  const FileLoc& loc() const { return loc_; }
  const std::string& request() const { return request_; }
  const std::string& shader() const { return shader_; }

 private:
  const ParamList& params_;
  std::string request_, shader_;
  FileLoc loc_;
};

}  // namespace reyes
