// Geometry "name" ...parameterlist...: the named primitives a renderer
// provides. "teapot" is Newell's teapot (core/geometry/teapot.h); any other
// name is warned about and ignored, as the RI spec allows.
#include "core/geometry/teapot.h"
#include "core/ri/context.h"
#include "core/ri/request_args.h"
#include "core/util/quote.h"

namespace reyes {

void RiContext::geometry(RequestArgs& args) {
  const std::string type = args.string("the geometry type");
  ParamList params = args.params();
  if (type != "teapot") {
    sink_.warning(args.loc(), args.name(), "unknown geometry type " + quote(type) + " (only \"teapot\"); ignored");
    return;
  }
  addPrimitive(args, params, [&](const PrimitiveSetup& setup, SurfaceList& built) { makeTeapot(setup, built); });
}

}  // namespace reyes
