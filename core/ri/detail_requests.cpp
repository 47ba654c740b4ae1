// Level of detail (RISpec 3.2, 4.1.5 and 5.8): Detail names the bound whose
// raster area is a model's detail and DetailRange the details over which the
// primitives that follow are seen. Both are attributes; the renderer turns
// them into an importance with the frame's camera (core/render/detail_level.h).
#include <cmath>

#include "core/ri/context.h"
#include "core/ri/request_args.h"

namespace reyes {

// Detail [xmin xmax ymin ymax zmin zmax]
void RiContext::detail(RequestArgs& args) {
  const std::array<double, 6> b = args.numbers<6>();
  args.expectEnd();
  if (b[0] > b[1] || b[2] > b[3] || b[4] > b[5]) args.fail("the bound's minimum exceeds its maximum");
  std::array<glm::vec3, 8> corners;
  for (int c = 0; c < 8; ++c) {
    const glm::dvec4 p = ctm_ * glm::dvec4(b[(c & 1) ? 1 : 0], b[(c & 2) ? 3 : 2], b[(c & 4) ? 5 : 4], 1);
    corners[size_t(c)] = glm::vec3(glm::dvec3(p) / p.w);
    if (!std::isfinite(corners[size_t(c)].x) || !std::isfinite(corners[size_t(c)].y) ||
        !std::isfinite(corners[size_t(c)].z))
      args.fail("the bound is not finite in camera space");
  }
  Attributes& a = editAttributes();
  a.hasDetail = true;
  a.detailCorners = corners;
}

// DetailRange minvisible lowertransition uppertransition maxvisible
void RiContext::detailRange(RequestArgs& args) {
  const std::array<double, 4> v = args.numbers<4>();
  args.expectEnd();
  if (!(v[0] <= v[1] && v[1] <= v[2] && v[2] <= v[3]))
    args.fail("the range must not decrease (minvisible <= lowertransition <= uppertransition <= maxvisible)");
  if (!attributes().hasDetail)
    args.sink().warning(args.loc(), "DetailRange", "no Detail bound was given; the primitives are drawn whole");
  Attributes& a = editAttributes();
  a.hasDetailRange = true;
  for (size_t k = 0; k < 4; ++k) a.detailRange[k] = float(std::min(v[k], 3.0e38));
}

}  // namespace reyes
