#include "core/shading/shader_params.h"

#include <cmath>

#include "core/util/diagnostics.h"
#include "core/util/quote.h"

namespace reyes {

namespace {

const char* typeName(ParamType t) {
  switch (t) {
    case ParamType::Float: return "float";
    case ParamType::Integer: return "integer";
    case ParamType::String: return "string";
    case ParamType::Point: return "point";
    case ParamType::Vector: return "vector";
    case ParamType::Normal: return "normal";
    case ParamType::Color: return "color";
    case ParamType::HPoint: return "hpoint";
    case ParamType::Matrix: return "matrix";
  }
  return "value";
}

std::string describe(const Param& p) {
  std::string s = std::to_string(p.size()) + " " + typeName(p.decl.type);
  if (p.size() != 1) s += p.decl.type == ParamType::Matrix ? "es" : "s";
  return s;
}

}  // namespace

ShaderParams::ShaderParams(const ParamList& params, std::string request, std::string shader, FileLoc loc)
    : params_(params), request_(std::move(request)), shader_(std::move(shader)), loc_(std::move(loc)) {}

void ShaderParams::fail(const std::string& name, const std::string& message) const {
  FileLoc at = loc_;
  for (auto& p : params_.params())
    if (p.name == name && (p.loc.file || p.loc.line > 0)) {
      at = p.loc;
      break;
    }
  throw RibError(at, request_, shader_ + ": parameter " + quote(name) + " " + message);
}

float ShaderParams::getFloat(const std::string& name, float fallback) const {
  const Param* p = params_.find(name);
  if (!p) return fallback;
  const bool numeric = p->decl.type == ParamType::Float || p->decl.type == ParamType::Integer;
  if (!numeric || p->numbers.size() != 1) fail(name, "expects one float, got " + describe(*p));
  const double v = p->numbers[0];
  if (!std::isfinite(v)) fail(name, "must be finite");
  return float(v);
}

glm::vec3 ShaderParams::getColor(const std::string& name, const glm::vec3& fallback) const {
  const Param* p = params_.find(name);
  if (!p) return fallback;
  const bool ok = (p->decl.type == ParamType::Color || p->decl.type == ParamType::Float) && p->numbers.size() == 3;
  if (!ok) fail(name, "expects a color (3 floats), got " + describe(*p));
  for (double v : p->numbers)
    if (!std::isfinite(v)) fail(name, "must be finite");
  return glm::vec3(float(p->numbers[0]), float(p->numbers[1]), float(p->numbers[2]));
}

glm::dvec3 ShaderParams::getPoint(const std::string& name, const glm::dvec3& fallback) const {
  const Param* p = params_.find(name);
  if (!p) return fallback;
  const ParamType t = p->decl.type;
  const bool pointLike =
      t == ParamType::Point || t == ParamType::Vector || t == ParamType::Normal || t == ParamType::Float;
  const bool ok = pointLike && p->numbers.size() == 3;
  if (!ok) fail(name, "expects a point (3 floats), got " + describe(*p));
  for (double v : p->numbers)
    if (!std::isfinite(v)) fail(name, "must be finite");
  return glm::dvec3(p->numbers[0], p->numbers[1], p->numbers[2]);
}

std::string ShaderParams::getString(const std::string& name, const std::string& fallback) const {
  const Param* p = params_.find(name);
  if (!p) return fallback;
  if (!p->decl.isString() || p->strings.size() != 1) fail(name, "expects one string, got " + describe(*p));
  return p->strings[0];
}

}  // namespace reyes
