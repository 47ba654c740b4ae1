#pragma once
// RiProcedural: DelayedReadArchive and RunProgram, expanded
// when the renderer first needs what their bound holds (see procedurals.cpp).
#include "core/geometry/surface.h"
#include "core/util/diagnostics.h"

namespace reyes {

// For a render farm's dispatcher, which ships every file a scene reads:
// expands every DelayedReadArchive among `surfaces`, and among what they make,
// so that their files are read (through the FileSystem given to the
// RiContext). Throws RibError at a RunProgram, which needs a
// program the farm cannot ship.
void expandForShipping(const SurfaceList& surfaces, DiagnosticSink& sink);

}  // namespace reyes
