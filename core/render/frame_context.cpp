#include "core/render/frame_context.h"

#include <cmath>

namespace reyes {

namespace {
int filterMargin(float radius) { return std::max(0, int(std::ceil(radius - 0.5f))); }

bool displaysWantDepth(const Options& o) {
  for (auto& d : o.displays)
    if (d.mode.find('z') != std::string::npos) return true;
  return false;
}
}  // namespace

FrameContext::FrameContext(const Options& o, int frame, DiagnosticSink& sink)
    : options(o),
      camera(o),
      filter(o.filter, o.filterXWidth, o.filterYWidth),
      pattern(o.xSamples, o.ySamples, frame, /*needTime=*/false, /*needLens=*/false, o.samplePattern, o.sampleSeed),
      taps(filter, pattern),
      layout(camera.cropRect(), o.bucketWidth, o.bucketHeight, filterMargin(filter.xRadius()),
             filterMargin(filter.yRadius())),
      diagnostics(sink),
      wantDepth(displaysWantDepth(o)),
      gridSize(std::max(1, o.gridSize)),
      eyeSplitLimit(std::max(0, o.eyeSplits)) {}

}  // namespace reyes
