#pragma once
// Parameter lists of RenderMan requests: "name" value pairs with their declared
// storage class and type (RiDeclare or inline "uniform float Kd").
#include <optional>
#include <string>
#include <vector>

#include "core/util/fileloc.h"

namespace reyes {

enum class StorageClass { Constant, Uniform, Varying, Vertex, FaceVarying, FaceVertex };
enum class ParamType { Float, Integer, String, Point, Vector, Normal, Color, HPoint, Matrix };

struct Declaration {
  StorageClass storage = StorageClass::Uniform;
  ParamType type = ParamType::Float;
  int arraySize = 1;  // "float[4]" -> 4

  // Numbers per element: point 3, color 3, hpoint 4, matrix 16, float 1, string 1.
  int components() const { return componentsOf(type) * arraySize; }
  static int componentsOf(ParamType type);
  bool isString() const { return type == ParamType::String; }
};

// Parses an inline declaration such as "uniform float Kd", "varying color Cs",
// "vertex point P", "float[2] foo" or a type alone ("color"). Returns the
// declaration and sets `name` (empty if the string holds only a type).
// Returns nullopt when the string is not a declaration.
std::optional<Declaration> parseDeclaration(const std::string& text, std::string* name);

struct Param {
  std::string name;         // without the inline declaration
  Declaration decl;
  std::vector<double> numbers;  // numeric values (double: scenes far from the origin)
  std::vector<std::string> strings;
  FileLoc loc;
  mutable bool used = false;  // set when a consumer reads it; unused ones can be reported

  size_t size() const { return decl.isString() ? strings.size() : numbers.size(); }
  // Number of elements (values / components).
  size_t elements() const { return size() / size_t(decl.components() > 0 ? decl.components() : 1); }
};

class ParamList {
 public:
  std::vector<Param>& params() { return params_; }
  const std::vector<Param>& params() const { return params_; }
  void add(Param p) { params_.push_back(std::move(p)); }

  // Returns the parameter and marks it used, or nullptr.
  const Param* find(const std::string& name) const;

  // Typed getters with defaults; the default is returned when absent. A present
  // parameter of the wrong size or type throws RibError at the parameter's loc.
  double getFloat(const std::string& name, double fallback) const;
  std::string getString(const std::string& name, const std::string& fallback) const;
  // Exactly n numbers (colors, points: 3), or the fallback.
  std::vector<double> getNumbers(const std::string& name, size_t n, std::vector<double> fallback) const;

 private:
  std::vector<Param> params_;
};

}  // namespace reyes
