#include "core/ri/declarations.h"

#include "core/ri/context.h"
#include "core/ri/request_args.h"
#include "core/util/diagnostics.h"
#include "core/util/quote.h"

namespace reyes {

DeclarationTable::DeclarationTable() {
  struct Standard {
    const char* name;
    const char* declaration;
  };
  static const Standard standard[] = {
      // Primitive variables.
      {"P", "vertex point"},
      {"Pz", "vertex float"},
      {"Pw", "vertex hpoint"},
      {"N", "varying normal"},
      {"Np", "uniform normal"},
      {"Cs", "varying color"},
      {"Os", "varying color"},
      {"s", "varying float"},
      {"t", "varying float"},
      {"st", "varying float[2]"},
      {"width", "varying float"},
      {"constantwidth", "constant float"},
      // Parameters of the standard shaders.
      {"Ka", "uniform float"},
      {"Kd", "uniform float"},
      {"Ks", "uniform float"},
      {"Kr", "uniform float"},
      {"roughness", "uniform float"},
      {"specularcolor", "uniform color"},
      {"texturename", "uniform string"},
      {"intensity", "uniform float"},
      {"lightcolor", "uniform color"},
      {"from", "uniform point"},
      {"to", "uniform point"},
      {"coneangle", "uniform float"},
      {"conedeltaangle", "uniform float"},
      {"beamdistribution", "uniform float"},
      {"shadowname", "uniform string"},
      {"amplitude", "uniform float"},
      {"mindistance", "uniform float"},
      {"maxdistance", "uniform float"},
      {"distance", "uniform float"},
      {"background", "uniform color"},
      // Projection, Display, Option and Attribute parameters.
      {"fov", "uniform float"},
      {"origin", "uniform integer[2]"},
      {"sphere", "uniform float"},
      {"coordinatesystem", "uniform string"},
      {"name", "uniform string"},
  };
  for (const Standard& s : standard) {
    std::string ignored;
    declarations_[s.name] = *parseDeclaration(s.declaration, &ignored);
  }
}

const Declaration* DeclarationTable::find(const std::string& name) const {
  auto it = declarations_.find(name);
  return it == declarations_.end() ? nullptr : &it->second;
}

void DeclarationTable::declare(const std::string& name, const Declaration& declaration) {
  declarations_[name] = declaration;
}

std::string describeDeclaration(const Declaration& d) {
  static const char* const storages[] = {"constant", "uniform", "varying", "vertex", "facevarying", "facevertex"};
  static const char* const types[] = {"float", "integer", "string", "point", "vector",
                                      "normal", "color", "hpoint", "matrix"};
  std::string out = std::string(storages[int(d.storage)]) + " " + types[int(d.type)];
  if (d.arraySize != 1) {
    out += '[';
    out += std::to_string(d.arraySize);
    out += ']';
  }
  return out;
}

// Declare "name" "declaration"   e.g. Declare "Kd" "uniform float"
void RiContext::declare(RequestArgs& args) {
  std::string name = args.string("a parameter name");
  const Value& text = args.value("a declaration");
  if (text.kind != Value::Kind::String) args.fail(text.loc, "expected a declaration (a string), got " + text.describe());
  args.expectEnd();
  if (name.empty() || name.find_first_of(" \t[]") != std::string::npos)
    args.fail("invalid parameter name " + quote(name));
  std::string declaredName;
  std::optional<Declaration> declaration = parseDeclaration(text.string, &declaredName);
  if (!declaration) args.fail(text.loc, quote(text.string) + " is not a declaration (expected e.g. \"uniform float\")");
  if (!declaredName.empty() && declaredName != name)
    args.fail(text.loc, "the declaration " + quote(text.string) + " names another parameter than " + quote(name));
  declarations_.declare(name, *declaration);
}

}  // namespace reyes
