#pragma once
// Primitive variables of one surface piece, ready to interpolate over (u, v).
#include <memory>
#include <string>
#include <vector>

#include "core/scene/basis.h"
#include "core/scene/params.h"

namespace reyes {

// A primitive variable that its primitive interpolates itself: a subdivision
// face's vertex and face-varying values go through its limit surface.
class PrimvarSource {
 public:
  virtual ~PrimvarSource() = default;
  // Writes `components` floats per (u, v) pair into out.
  virtual void evaluate(const float* u, const float* v, size_t n, float* out) const = 0;
};

struct Primvar {
  enum class Interp {
    Constant,  // one value (constant and uniform storage)
    Bilinear,  // four corner values: (u0,v0), (u1,v0), (u0,v1), (u1,v1)  (varying, facevarying)
    Bicubic,   // 16 control values, row by row in v (vertex storage on bicubic patches)
    Custom,    // `source` interpolates (values stay empty)
  };
  std::string name;
  Declaration decl;
  Interp interp = Interp::Constant;
  int components = 1;
  // Already in camera space for point / vector / normal types.
  std::vector<double> values;
  Basis uBasis, vBasis;  // for Bicubic
  std::shared_ptr<const PrimvarSource> source;  // for Custom

  // Writes `components` floats per (u, v) pair into out.
  void evaluate(const float* u, const float* v, size_t n, float* out) const;
};

struct Primvars {
  std::vector<Primvar> vars;
  const Primvar* find(const std::string& name) const {
    for (auto& p : vars)
      if (p.name == name) return &p;
    return nullptr;
  }
};

}  // namespace reyes
