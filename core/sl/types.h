#pragma once
// The Shading Language's value types (RISpec 3.2 chapter 11): float, the
// triples color/point/vector/normal, matrix and string, each optionally a fixed
// array; every value is uniform (one per grid) or varying (one per vertex).
#include <string>

namespace reyes::sl {

enum class Base : unsigned char { Void, Float, Color, Point, Vector, Normal, Matrix, String };

struct Type {
  Base base = Base::Void;
  int arrayLength = 0;  // 0: not an array

  bool isArray() const { return arrayLength > 0; }
  bool isTriple() const { return base == Base::Color || base == Base::Point || base == Base::Vector ||
                                 base == Base::Normal; }
  bool isPointLike() const { return base == Base::Point || base == Base::Vector || base == Base::Normal; }
  bool isNumeric() const { return base == Base::Float || isTriple() || base == Base::Matrix; }
  // Floats per element: 1, 3 or 16; 0 for strings and void.
  int components() const {
    switch (base) {
      case Base::Float: return 1;
      case Base::Color: case Base::Point: case Base::Vector: case Base::Normal: return 3;
      case Base::Matrix: return 16;
      default: return 0;
    }
  }
  Type element() const { return Type{base, 0}; }
  bool operator==(const Type&) const = default;
};

inline const char* baseName(Base b) {
  switch (b) {
    case Base::Void: return "void";
    case Base::Float: return "float";
    case Base::Color: return "color";
    case Base::Point: return "point";
    case Base::Vector: return "vector";
    case Base::Normal: return "normal";
    case Base::Matrix: return "matrix";
    case Base::String: return "string";
  }
  return "?";
}

inline std::string typeName(const Type& t) {
  std::string s = baseName(t.base);
  if (t.isArray()) s += "[" + std::to_string(t.arrayLength) + "]";
  return s;
}

}  // namespace reyes::sl
