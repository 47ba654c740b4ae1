#include "core/scene/params.h"

#include <sstream>

#include "core/util/diagnostics.h"
#include "core/util/quote.h"

namespace reyes {

int Declaration::componentsOf(ParamType type) {
  switch (type) {
    case ParamType::Float:
    case ParamType::Integer:
    case ParamType::String: return 1;
    case ParamType::Point:
    case ParamType::Vector:
    case ParamType::Normal:
    case ParamType::Color: return 3;
    case ParamType::HPoint: return 4;
    case ParamType::Matrix: return 16;
  }
  return 1;
}

std::optional<Declaration> parseDeclaration(const std::string& text, std::string* name) {
  std::istringstream in(text);
  std::vector<std::string> words;
  for (std::string w; in >> w;) words.push_back(w);
  if (words.empty()) return std::nullopt;

  Declaration decl;
  size_t k = 0;
  static const std::pair<const char*, StorageClass> storages[] = {
      {"constant", StorageClass::Constant},   {"uniform", StorageClass::Uniform},
      {"varying", StorageClass::Varying},     {"vertex", StorageClass::Vertex},
      {"facevarying", StorageClass::FaceVarying}, {"facevertex", StorageClass::FaceVertex}};
  for (auto& [word, storage] : storages)
    if (words[k] == word) {
      decl.storage = storage;
      ++k;
      break;
    }
  if (k >= words.size()) return std::nullopt;

  std::string type = words[k++];
  // "float[4]" or "float [4]"
  std::string arrayPart;
  if (auto open = type.find('['); open != std::string::npos) {
    arrayPart = type.substr(open);
    type = type.substr(0, open);
  } else if (k < words.size() && !words[k].empty() && words[k][0] == '[') {
    arrayPart = words[k++];
  }
  static const std::pair<const char*, ParamType> types[] = {
      {"float", ParamType::Float},   {"integer", ParamType::Integer}, {"int", ParamType::Integer},
      {"string", ParamType::String}, {"point", ParamType::Point},     {"vector", ParamType::Vector},
      {"normal", ParamType::Normal}, {"color", ParamType::Color},     {"hpoint", ParamType::HPoint},
      {"matrix", ParamType::Matrix}};
  bool found = false;
  for (auto& [word, t] : types)
    if (type == word) {
      decl.type = t;
      found = true;
      break;
    }
  if (!found) return std::nullopt;
  if (!arrayPart.empty()) {
    if (arrayPart.size() < 3 || arrayPart.back() != ']') return std::nullopt;
    try {
      size_t used = 0;
      int n = std::stoi(arrayPart.substr(1, arrayPart.size() - 2), &used);
      if (n <= 0 || n > 1 << 20) return std::nullopt;
      decl.arraySize = n;
    } catch (...) {
      return std::nullopt;
    }
  }
  std::string rest;
  for (; k < words.size(); ++k) rest += (rest.empty() ? "" : " ") + words[k];
  if (rest.find(' ') != std::string::npos) return std::nullopt;
  if (name) *name = rest;
  return decl;
}

const Param* ParamList::find(const std::string& name) const {
  for (auto& p : params_)
    if (p.name == name) {
      p.used = true;
      return &p;
    }
  return nullptr;
}

double ParamList::getFloat(const std::string& name, double fallback) const {
  const Param* p = find(name);
  if (!p) return fallback;
  if (p->decl.isString() || p->numbers.size() != 1)
    throw RibError(p->loc, "",
                   "parameter " + quote(name) + " expects one number, got " + std::to_string(p->size()) +
                       (p->decl.isString() ? " strings" : " values"));
  return p->numbers[0];
}

std::string ParamList::getString(const std::string& name, const std::string& fallback) const {
  const Param* p = find(name);
  if (!p) return fallback;
  if (!p->decl.isString() || p->strings.size() != 1)
    throw RibError(p->loc, "", "parameter " + quote(name) + " expects one string");
  return p->strings[0];
}

std::vector<double> ParamList::getNumbers(const std::string& name, size_t n, std::vector<double> fallback) const {
  const Param* p = find(name);
  if (!p) return fallback;
  if (p->decl.isString() || p->numbers.size() != n)
    throw RibError(
        p->loc, "",
        "parameter " + quote(name) + " expects " + std::to_string(n) + " numbers, got " + std::to_string(p->size()));
  return p->numbers;
}

}  // namespace reyes
