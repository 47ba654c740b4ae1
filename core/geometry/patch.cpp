// RiPatch: one bilinear (4 points) or bicubic (16 points, the current bases) patch.
#include <array>

#include "core/geometry/bicubic_patch.h"
#include "core/geometry/bilinear_patch.h"
#include "core/geometry/primvar_reader.h"
#include "core/util/diagnostics.h"
#include "core/util/quote.h"

namespace reyes {

void makePatch(const PrimitiveSetup& setup, const std::string& type, const ParamList& params, SurfaceList& out) {
  const bool bicubic = type == "bicubic";
  if (!bicubic && type != "bilinear")
    throw RibError(setup.loc, setup.request,
                   "unknown patch type " + quote(type) + " (expected \"bilinear\" or \"bicubic\")");
  const Attributes* attrs = setup.attributes.get();
  const Basis ub = attrs ? attrs->uBasis : Basis::bezier();
  const Basis vb = attrs ? attrs->vBasis : Basis::bezier();

  PrimvarCounts counts;
  counts.uniform = 1;
  counts.varying = counts.faceVarying = 4;
  counts.vertex = bicubic ? 16 : 4;
  // "Pz": x, y are the control points' parametric positions.
  const HeightFieldLayout heights{bicubic ? size_t(4) : size_t(2), bicubic ? 1.0 / 3.0 : 1.0,
                                  bicubic ? 1.0 / 3.0 : 1.0};
  const PrimitiveData data = readPrimitiveData(setup, params, counts, Positions::Required, &heights);

  PrimvarSelection sel;
  for (size_t k = 0; k < 4; ++k) sel.varying[k] = sel.faceVarying[k] = k;
  for (size_t k = 0; k < 16; ++k) sel.vertex[k] = k;
  sel.bicubicVertex = bicubic;

  std::unique_ptr<Surface> s;
  if (bicubic) {
    std::array<glm::dvec4, 16> G;
    for (size_t k = 0; k < 16; ++k) G[k] = data.objectPw(k);
    s = std::make_unique<BicubicPatch>(setup, data.transform, G, ub, vb);
  } else {
    s = std::make_unique<BilinearPatch>(setup, std::array<glm::dvec4, 4>{data.P[0], data.P[1], data.P[2], data.P[3]});
  }
  selectPrimvars(data, sel, ub, vb, s->primvars());
  out.push_back(std::move(s));
}

}  // namespace reyes
