#include "core/render/frame_context.h"

#include <algorithm>

namespace reyes {

FrameContext::FrameContext(const Options& o, int frame, DiagnosticSink& sink)
    : FrameLayout(o),
      options(o),
      pattern(o.xSamples, o.ySamples, frame, /*needTime=*/false, /*needLens=*/false, o.samplePattern, o.sampleSeed),
      taps(filter, pattern),
      diagnostics(sink),
      gridSize(std::max(1, o.gridSize)),
      eyeSplitLimit(std::max(0, o.eyeSplits)) {}

}  // namespace reyes
