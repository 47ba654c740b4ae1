#include "core/ri/param_builder.h"

#include <cmath>

#include "core/ri/number_format.h"
#include "core/util/quote.h"

namespace reyes {

namespace {

// An inline declaration holds a type as well as the name.
bool looksInline(const std::string& text) { return text.find_first_of(" \t[") != std::string::npos; }

Declaration inferredDeclaration(const Value& value) {
  Declaration d;
  d.storage = StorageClass::Uniform;
  d.type = value.isStringy() && !value.isNumeric() ? ParamType::String : ParamType::Float;
  return d;
}

}  // namespace

ParamList buildParamList(Request& request, size_t first, const DeclarationTable& declarations, DiagnosticSink& sink,
                         UndeclaredParams undeclared, const DeclarationTable* specific) {
  ParamList list;
  auto& values = request.values;
  for (size_t i = first; i < values.size(); i += 2) {
    const Value& nameValue = values[i];
    if (nameValue.kind != Value::Kind::String)
      throw RibError(nameValue.loc, request.name,
                     "expected a parameter name (a string), got " + nameValue.describe());
    if (i + 1 >= values.size())
      throw RibError(nameValue.loc, request.name, "parameter " + quote(nameValue.string) + " has no value");
    Value& value = values[i + 1];

    Param param;
    param.loc = nameValue.loc;
    const Declaration* declaration = nullptr;
    Declaration inlineDeclaration;
    if (looksInline(nameValue.string)) {
      std::optional<Declaration> parsed = parseDeclaration(nameValue.string, &param.name);
      if (!parsed || param.name.empty())
        throw RibError(
            nameValue.loc, request.name,
            quote(nameValue.string) + " is not a valid inline declaration (expected e.g. \"uniform float Kd\")");
      inlineDeclaration = *parsed;
      declaration = &inlineDeclaration;
    } else {
      param.name = nameValue.string;
      if (specific) declaration = specific->find(param.name);
      if (!declaration) declaration = declarations.find(param.name);
    }
    if (!declaration) {
      if (undeclared == UndeclaredParams::WarnAndSkip) {
        sink.warning(nameValue.loc, request.name,
                     "parameter \"" + param.name +
                         "\" is not declared; ignored (Declare it, or write its type: \"uniform float " +
                         param.name + "\")");
        continue;
      }
      inlineDeclaration = inferredDeclaration(value);
      declaration = &inlineDeclaration;
    }
    param.decl = *declaration;

    // Built only for a message.
    auto described = [&] { return "parameter " + quote(param.name) + " (" + describeDeclaration(param.decl) + ")"; };
    if (param.decl.isString()) {
      if (!value.isStringy())
        throw RibError(nameValue.loc, request.name, described() + " expects strings, got " + value.describe());
      if (value.kind == Value::Kind::String)
        param.strings.push_back(value.string);
      else
        param.strings = std::move(value.strings);
    } else {
      if (!value.isNumeric())
        throw RibError(nameValue.loc, request.name, described() + " expects numbers, got " + value.describe());
      if (value.kind == Value::Kind::Number)
        param.numbers.push_back(value.number);
      else
        param.numbers = std::move(value.numbers);
      if (param.decl.type == ParamType::Integer)
        for (double x : param.numbers)
          if (x != std::floor(x) || std::fabs(x) > 2147483647.0)
            throw RibError(nameValue.loc, request.name, described() + " expects integers, got " + formatNumber(x));
    }
    size_t components = size_t(param.decl.components());
    if (param.size() % components != 0)
      throw RibError(nameValue.loc, request.name,
                     described() + " needs a multiple of " + std::to_string(components) + " values, got " +
                         std::to_string(param.size()));

    // A repeated name: the later one wins, as it would in a renderer reading in order.
    bool replaced = false;
    for (Param& existing : list.params())
      if (existing.name == param.name) {
        sink.warning(nameValue.loc, request.name,
                     "parameter " + quote(param.name) + " given twice; the last one is used");
        existing = std::move(param);
        replaced = true;
        break;
      }
    if (!replaced) list.add(std::move(param));
  }
  return list;
}

void warnUnusedParams(const ParamList& params, const std::string& request, const std::string& user,
                      DiagnosticSink& sink) {
  for (const Param& p : params.params())
    if (!p.used) sink.warning(p.loc, request, "parameter " + quote(p.name) + " is not used by " + user + "; ignored");
}

}  // namespace reyes
