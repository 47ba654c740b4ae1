#pragma once
// Reading a request's primitive variables: P / Pw / Pz and every other
// parameter with its storage class, checked against the counts the RI spec
// gives for the primitive, and taken to camera space in double precision. The
// factories then pick, for each Surface they make, the elements it uses.
#include <array>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "core/geometry/camera_transform.h"
#include "core/geometry/primitives.h"
#include "core/geometry/primvars.h"

namespace reyes {

// How many elements each storage class holds for one primitive.
struct PrimvarCounts {
  size_t uniform = 1, varying = 1, vertex = 1, faceVarying = 1;
  size_t count(StorageClass s) const;
};

// One primitive variable as the request gave it (all elements), checked, with
// point / vector / normal / hpoint values in camera space.
struct PrimvarArray {
  std::string name;
  Declaration decl;  // effective declaration (standard names get Table 5.1's)
  int components = 1;
  std::vector<double> values;
};

// "Pz" height fields: vertex k sits at x = (k % columns) * xStep, y = (k / columns) * yStep.
struct HeightFieldLayout {
  size_t columns = 1;
  double xStep = 1, yStep = 1;
};

struct PrimitiveData {
  // Camera-space positions per vertex, homogeneous: w == 1 everywhere unless
  // "Pw" was given or cameraFromObject is projective.
  std::vector<glm::dvec4> P;
  bool rational = false;
  // Object-space position k as given (homogeneous; w == 1 unless "Pw"), and
  // divided by w (for polygons' default s, t). Read from the parameter when
  // asked: copies of every vertex would cost 56 bytes each.
  glm::dvec4 objectPw(size_t k) const;
  glm::dvec3 objectP(size_t k) const;
  // Every other primitive variable: N, Cs, Os, s, t, st and user ones.
  std::vector<PrimvarArray> vars;
  CameraTransform transform;

  // Where the positions come from: "P", "Pw" or "Pz" (with its layout), in
  // the ParamList given to readPrimitiveData, which outlives this.
  const Param* positions = nullptr;
  HeightFieldLayout heightField;
};

enum class Positions {
  None,      // quadrics: no "P" (a "P" parameter is left unused)
  Required,  // "P" or "Pw" must be given, one per vertex
};

// Reads and checks everything; throws RibError naming the variable, the count
// expected and the count given. `heightField` enables "Pz" (patches only).
// `transform`, when given, is checkedTransform(setup) already made by the
// caller (it is not cheap).
PrimitiveData readPrimitiveData(const PrimitiveSetup& setup, const ParamList& params, const PrimvarCounts& counts,
                                Positions positions, const HeightFieldLayout* heightField = nullptr,
                                const CameraTransform* transform = nullptr);

// Throws unless cameraFromObject is finite.
CameraTransform checkedTransform(const PrimitiveSetup& setup);

// Which element of each storage class one Surface uses.
struct PrimvarSelection {
  size_t uniform = 0;
  std::array<size_t, 4> varying{};      // corners (u0,v0), (u1,v0), (u0,v1), (u1,v1)
  std::array<size_t, 4> faceVarying{};  // the same corners in face-varying numbering
  // Vertex class: 16 control values (bicubic) or the first 4 as corners.
  std::array<size_t, 16> vertex{};
  bool bicubicVertex = false;
};

// Appends one Primvar per variable to `out`: constant/uniform as Constant,
// varying/facevarying as Bilinear, vertex as Bicubic (with the bases) or Bilinear.
void selectPrimvars(const PrimitiveData& data, const PrimvarSelection& sel, const Basis& uBasis, const Basis& vBasis,
                    Primvars& out);

std::string storageName(StorageClass s);
std::string typeName(ParamType t);

}  // namespace reyes
