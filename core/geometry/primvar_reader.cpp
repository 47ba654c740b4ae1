#include "core/geometry/primvar_reader.h"

#include <cmath>
#include <cstdint>

#include "core/util/diagnostics.h"
#include "core/util/quote.h"

namespace reyes {

size_t PrimvarCounts::count(StorageClass s) const {
  switch (s) {
    case StorageClass::Constant:
      return 1;
    case StorageClass::Uniform:
      return uniform;
    case StorageClass::Varying:
      return varying;
    case StorageClass::Vertex:
      return vertex;
    case StorageClass::FaceVarying:
    case StorageClass::FaceVertex:
      return faceVarying;
  }
  return 1;
}

std::string storageName(StorageClass s) {
  switch (s) {
    case StorageClass::Constant:
      return "constant";
    case StorageClass::Uniform:
      return "uniform";
    case StorageClass::Varying:
      return "varying";
    case StorageClass::Vertex:
      return "vertex";
    case StorageClass::FaceVarying:
      return "facevarying";
    case StorageClass::FaceVertex:
      return "facevertex";
  }
  return "?";
}

std::string typeName(ParamType t) {
  switch (t) {
    case ParamType::Float:
      return "float";
    case ParamType::Integer:
      return "integer";
    case ParamType::String:
      return "string";
    case ParamType::Point:
      return "point";
    case ParamType::Vector:
      return "vector";
    case ParamType::Normal:
      return "normal";
    case ParamType::Color:
      return "color";
    case ParamType::HPoint:
      return "hpoint";
    case ParamType::Matrix:
      return "matrix";
  }
  return "?";
}

namespace {

const FileLoc& where(const PrimitiveSetup& setup, const Param& p) { return p.loc.file ? p.loc : setup.loc; }

std::string describe(const Declaration& d) {
  std::string s = storageName(d.storage);
  s += ' ';
  s += typeName(d.type);
  if (d.arraySize != 1) {
    s += '[';
    s += std::to_string(d.arraySize);
    s += ']';
  }
  return s;
}

// Table 5.1 of the RI spec: the standard geometric primitive variables.
struct Standard {
  const char* name;
  StorageClass storage;
  ParamType type;
  int arraySize;
};
const Standard kStandard[] = {
    {"P", StorageClass::Vertex, ParamType::Point, 1},   {"Pw", StorageClass::Vertex, ParamType::HPoint, 1},
    {"Pz", StorageClass::Vertex, ParamType::Float, 1},  {"N", StorageClass::Varying, ParamType::Normal, 1},
    {"Cs", StorageClass::Varying, ParamType::Color, 1}, {"Os", StorageClass::Varying, ParamType::Color, 1},
    {"s", StorageClass::Varying, ParamType::Float, 1},  {"t", StorageClass::Varying, ParamType::Float, 1},
    {"st", StorageClass::Varying, ParamType::Float, 2},
};

const Standard* standardOf(const std::string& name) {
  for (const Standard& s : kStandard)
    if (name == s.name) return &s;
  return nullptr;
}

// The declaration to read a parameter with. Standard names keep a declared
// storage class when the declared type is the standard one; otherwise (not
// declared, or declared as something else) they get the standard declaration.
// An undeclared "s", "t" (which arrive as "uniform float", the default) is
// read as uniform only when its length says so.
Declaration effectiveDeclaration(const Param& p, const PrimvarCounts& counts) {
  const Standard* st = standardOf(p.name);
  if (!st) return p.decl;
  Declaration d;
  d.storage = st->storage;
  d.type = st->type;
  d.arraySize = st->arraySize;
  const bool sameType = p.decl.type == st->type && p.decl.arraySize == st->arraySize;
  if (!sameType) return d;
  const bool looksUndeclared = p.decl.storage == StorageClass::Uniform;
  if (looksUndeclared) {
    const size_t elems = p.numbers.size() / size_t(d.components());
    if (elems == counts.uniform && elems != counts.count(st->storage)) d.storage = StorageClass::Uniform;
    return d;
  }
  d.storage = p.decl.storage;
  return d;
}

void checkCount(const PrimitiveSetup& setup, const Param& p, const Declaration& d, size_t elements) {
  const size_t comps = size_t(d.components());
  const size_t given = p.numbers.size();
  // Compared without forming elements * comps, which a hostile count could overflow.
  if (given % comps == 0 && given / comps == elements) return;
  std::string expected = std::to_string(elements) + " x " + std::to_string(comps);
  if (elements <= SIZE_MAX / comps) expected = std::to_string(elements * comps) + " numbers (" + expected + ")";
  throw RibError(where(setup, p), setup.request,
                 quote(p.name) + " (" + describe(d) + "): expected " + expected + ", got " + std::to_string(given));
}

void checkFinite(const PrimitiveSetup& setup, const Param& p) {
  for (size_t k = 0; k < p.numbers.size(); ++k)
    if (!std::isfinite(p.numbers[k]))
      throw RibError(where(setup, p), setup.request,
                     quote(p.name) + ": value " + std::to_string(k) + " is not a finite number");
}

}  // namespace

glm::dvec4 PrimitiveData::objectPw(size_t k) const {
  const std::vector<double>& x = positions->numbers;
  if (positions->name == "P") return glm::dvec4(x[3 * k], x[3 * k + 1], x[3 * k + 2], 1.0);
  if (positions->name == "Pw") return glm::dvec4(x[4 * k], x[4 * k + 1], x[4 * k + 2], x[4 * k + 3]);
  return glm::dvec4(double(k % heightField.columns) * heightField.xStep,
                    double(k / heightField.columns) * heightField.yStep, x[k], 1.0);
}

glm::dvec3 PrimitiveData::objectP(size_t k) const {
  const glm::dvec4 h = objectPw(k);
  return glm::dvec3(h) / h.w;
}

CameraTransform checkedTransform(const PrimitiveSetup& setup) {
  CameraTransform xf(setup.cameraFromObject);
  if (!xf.finite()) throw RibError(setup.loc, setup.request, "the current transformation is not finite");
  return xf;
}

PrimitiveData readPrimitiveData(const PrimitiveSetup& setup, const ParamList& params, const PrimvarCounts& counts,
                                Positions positions, const HeightFieldLayout* heightField,
                                const CameraTransform* transform) {
  PrimitiveData out;
  out.transform = transform ? *transform : checkedTransform(setup);
  const CameraTransform& xf = out.transform;

  // Positions: "P", else "Pw", else (patches) "Pz".
  const Param* pos = nullptr;
  if (positions == Positions::Required) {
    for (const char* name : {"P", "Pw", "Pz"}) {
      if (std::string(name) == "Pz" && !heightField) continue;
      const Param* p = params.find(name);
      if (p && !p->decl.isString()) {
        pos = p;
        break;
      }
    }
    if (!pos)
      throw RibError(setup.loc, setup.request,
                     std::string("missing \"P\"") + (heightField ? " (or \"Pw\", \"Pz\")" : " (or \"Pw\")"));
    {
      const Declaration d = effectiveDeclaration(*pos, counts);
      Declaration vd = d;
      vd.storage = StorageClass::Vertex;
      checkCount(setup, *pos, vd, counts.vertex);
      checkFinite(setup, *pos);
      const size_t n = counts.vertex;
      out.positions = pos;
      if (heightField) out.heightField = *heightField;
      out.P.resize(n);
      for (size_t k = 0; k < n; ++k) {
        const glm::dvec4 h = out.objectPw(k);
        if (h.w == 0.0)
          throw RibError(where(setup, *pos), setup.request,
                         quote(pos->name) + ": point " + std::to_string(k) + " has w = 0");
        out.P[k] = xf.homogeneous(h);
        if (out.P[k].w != 1.0) out.rational = true;
      }
    }
  }

  // Everything else.
  for (const Param& p : params.params()) {
    if (p.name == "P" || p.name == "Pw" || p.name == "Pz") continue;  // positions, not shading data
    if (p.decl.isString()) continue;  // not interpolated; left unused for the caller to report
    bool duplicate = false;
    for (const PrimvarArray& a : out.vars) duplicate |= a.name == p.name;
    if (duplicate) continue;
    const Declaration d = effectiveDeclaration(p, counts);
    if (d.components() <= 0) continue;
    checkCount(setup, p, d, counts.count(d.storage));
    checkFinite(setup, p);
    p.used = true;
    PrimvarArray a;
    a.name = p.name;
    a.decl = d;
    a.components = d.components();
    a.values = p.numbers;
    const size_t per = size_t(Declaration::componentsOf(d.type));
    const size_t n = a.values.size() / per;
    double* v = a.values.data();
    for (size_t k = 0; k < n; ++k, v += per) {
      switch (d.type) {
        case ParamType::Point: {
          const glm::dvec3 q = xf.point(glm::dvec3(v[0], v[1], v[2]));
          v[0] = q.x, v[1] = q.y, v[2] = q.z;
          break;
        }
        case ParamType::Vector: {
          const glm::dvec3 q = xf.vector(glm::dvec3(v[0], v[1], v[2]));
          v[0] = q.x, v[1] = q.y, v[2] = q.z;
          break;
        }
        case ParamType::Normal: {
          const glm::dvec3 q = xf.normal(glm::dvec3(v[0], v[1], v[2]));
          v[0] = q.x, v[1] = q.y, v[2] = q.z;
          break;
        }
        case ParamType::HPoint: {
          const glm::dvec4 q = xf.homogeneous(glm::dvec4(v[0], v[1], v[2], v[3]));
          v[0] = q.x, v[1] = q.y, v[2] = q.z, v[3] = q.w;
          break;
        }
        default:
          break;
      }
    }
    out.vars.push_back(std::move(a));
  }
  return out;
}

void selectPrimvars(const PrimitiveData& data, const PrimvarSelection& sel, const Basis& uBasis, const Basis& vBasis,
                    Primvars& out) {
  for (const PrimvarArray& a : data.vars) {
    Primvar pv;
    pv.name = a.name;
    pv.decl = a.decl;
    pv.components = a.components;
    const size_t c = size_t(a.components);
    auto gather = [&](const size_t* elements, size_t count) {
      pv.values.resize(count * c);
      for (size_t q = 0; q < count; ++q)
        for (size_t m = 0; m < c; ++m) pv.values[q * c + m] = a.values[elements[q] * c + m];
    };
    switch (a.decl.storage) {
      case StorageClass::Constant: {
        const size_t zero = 0;
        pv.interp = Primvar::Interp::Constant;
        gather(&zero, 1);
        break;
      }
      case StorageClass::Uniform:
        pv.interp = Primvar::Interp::Constant;
        gather(&sel.uniform, 1);
        break;
      case StorageClass::Varying:
        pv.interp = Primvar::Interp::Bilinear;
        gather(sel.varying.data(), 4);
        break;
      case StorageClass::FaceVarying:
      case StorageClass::FaceVertex:
        pv.interp = Primvar::Interp::Bilinear;
        gather(sel.faceVarying.data(), 4);
        break;
      case StorageClass::Vertex:
        if (sel.bicubicVertex) {
          pv.interp = Primvar::Interp::Bicubic;
          pv.uBasis = uBasis;
          pv.vBasis = vBasis;
          gather(sel.vertex.data(), 16);
        } else {
          pv.interp = Primvar::Interp::Bilinear;
          gather(sel.vertex.data(), 4);
        }
        break;
    }
    out.vars.push_back(std::move(pv));
  }
}

}  // namespace reyes
