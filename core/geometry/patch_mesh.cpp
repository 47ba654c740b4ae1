// RiPatchMesh: a grid of nu x nv control points cut into bilinear or bicubic
// patches (per the current bases and steps), each patch its own Surface.
//   bicubic:  nonperiodic (n - 4) / step + 1 patches, periodic n / step;
//   bilinear: nonperiodic n - 1, periodic n.
// Varying (and facevarying) values sit at the patch corners: patches + 1 along
// a nonperiodic direction, patches along a periodic one. Uniform: one per patch.
#include <array>
#include <cstdint>

#include "core/geometry/bicubic_patch.h"
#include "core/geometry/bilinear_patch.h"
#include "core/geometry/primvar_reader.h"
#include "core/util/diagnostics.h"
#include "core/util/quote.h"

namespace reyes {

namespace {

bool periodicWrap(const PrimitiveSetup& setup, const std::string& wrap, const char* which) {
  if (wrap == "periodic") return true;
  if (wrap == "nonperiodic") return false;
  throw RibError(setup.loc, setup.request,
                 std::string(which) + " wrap " + quote(wrap) + ": expected \"periodic\" or \"nonperiodic\"");
}

// Patches along one direction, or throws.
int64_t patchCount(const PrimitiveSetup& setup, bool bicubic, int64_t n, int step, bool periodic, const char* which) {
  const std::string name = which;
  if (!bicubic) {
    if (n < 2)
      throw RibError(setup.loc, setup.request,
                     "bilinear PatchMesh: n" + name + " must be at least 2, got " + std::to_string(n));
    return periodic ? n : n - 1;
  }
  if (step <= 0)
    throw RibError(setup.loc, setup.request,
                   "bicubic PatchMesh: the " + name + " basis step must be positive, got " + std::to_string(step));
  if (periodic) {
    if (n < 1 || n % step != 0)
      throw RibError(setup.loc, setup.request,
                     "periodic bicubic PatchMesh: n" + name + " = " + std::to_string(n) +
                         " must be a positive multiple of the " + name + " step " + std::to_string(step));
    return n / step;
  }
  if (n < 4 || (n - 4) % step != 0)
    throw RibError(setup.loc, setup.request,
                   "nonperiodic bicubic PatchMesh: n" + name + " = " + std::to_string(n) + " must be 4 + k * " +
                       std::to_string(step) + " (the " + name + " step)");
  return (n - 4) / step + 1;
}

}  // namespace

void makePatchMesh(const PrimitiveSetup& setup, const std::string& type, int nu, const std::string& uwrap, int nv,
                   const std::string& vwrap, const ParamList& params, SurfaceList& out) {
  const bool bicubic = type == "bicubic";
  if (!bicubic && type != "bilinear")
    throw RibError(setup.loc, setup.request,
                   "unknown patch type " + quote(type) + " (expected \"bilinear\" or \"bicubic\")");
  const bool uPeriodic = periodicWrap(setup, uwrap, "u");
  const bool vPeriodic = periodicWrap(setup, vwrap, "v");
  const Attributes* attrs = setup.attributes.get();
  const Basis ub = attrs ? attrs->uBasis : Basis::bezier();
  const Basis vb = attrs ? attrs->vBasis : Basis::bezier();
  const int uStep = attrs ? attrs->uStep : 3, vStep = attrs ? attrs->vStep : 3;

  const int64_t nup = patchCount(setup, bicubic, nu, uStep, uPeriodic, "u");
  const int64_t nvp = patchCount(setup, bicubic, nv, vStep, vPeriodic, "v");
  const int64_t nuVarying = uPeriodic ? nup : nup + 1;
  const int64_t nvVarying = vPeriodic ? nvp : nvp + 1;

  // nu, nv are positive ints: every product below fits in 64 bits, and the
  // vertex count is checked against the "P" actually given before anything is
  // allocated from it.
  PrimvarCounts counts;
  counts.vertex = size_t(int64_t(nu) * int64_t(nv));
  counts.uniform = size_t(nup * nvp);
  counts.varying = counts.faceVarying = size_t(nuVarying * nvVarying);
  const HeightFieldLayout heights{size_t(nu), 1.0 / double(uPeriodic ? nu : std::max(nu - 1, 1)),
                                  1.0 / double(vPeriodic ? nv : std::max(nv - 1, 1))};
  const PrimitiveData data = readPrimitiveData(setup, params, counts, Positions::Required, &heights);

  out.reserve(out.size() + counts.uniform);
  for (int64_t jp = 0; jp < nvp; ++jp)
    for (int64_t ip = 0; ip < nup; ++ip) {
      PrimvarSelection sel;
      sel.uniform = size_t(jp * nup + ip);
      for (int c = 0; c < 4; ++c) {
        const int64_t iu = (ip + (c & 1)) % nuVarying, jv = (jp + (c >> 1)) % nvVarying;
        sel.varying[size_t(c)] = sel.faceVarying[size_t(c)] = size_t(jv * nuVarying + iu);
      }
      std::unique_ptr<Surface> s;
      if (bicubic) {
        std::array<glm::dvec4, 16> G;
        for (int l = 0; l < 4; ++l)
          for (int k = 0; k < 4; ++k) {
            const int64_t col = (ip * uStep + k) % nu, row = (jp * vStep + l) % nv;
            const size_t index = size_t(row * nu + col);
            sel.vertex[size_t(l * 4 + k)] = index;
            G[size_t(l * 4 + k)] = data.objectPw(index);
          }
        sel.bicubicVertex = true;
        s = std::make_unique<BicubicPatch>(setup, data.transform, G, ub, vb);
      } else {
        std::array<glm::dvec4, 4> corners;
        for (int c = 0; c < 4; ++c) {
          const int64_t col = (ip + (c & 1)) % nu, row = (jp + (c >> 1)) % nv;
          const size_t index = size_t(row * nu + col);
          sel.vertex[size_t(c)] = index;
          corners[size_t(c)] = data.P[index];
        }
        s = std::make_unique<BilinearPatch>(setup, corners);
      }
      Surface::ParameterMap map;
      map.uScale = float(1.0 / double(nup));
      map.vScale = float(1.0 / double(nvp));
      map.uOffset = float(double(ip) / double(nup));
      map.vOffset = float(double(jp) / double(nvp));
      s->setParameterMap(map);
      selectPrimvars(data, sel, ub, vb, s->primvars());
      out.push_back(std::move(s));
    }
}

}  // namespace reyes
