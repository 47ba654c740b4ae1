#pragma once
// Geometry "teapot": Newell's teapot (the Utah teapot) as its 32 bicubic
// Bezier patches, z up, standing on z = 0, 3.15 high, the spout along +x.
#include "core/geometry/primitives.h"

namespace reyes {

void makeTeapot(const PrimitiveSetup& setup, SurfaceList& out);

}  // namespace reyes
