#include "core/render/frame_context.h"

#include <algorithm>

namespace reyes {

namespace {

// Option "sampling" "patterns", or the frame's own count.
uint32_t patternCount(const Options& o, int64_t pixels, DiagnosticSink& sink) {
  const int samplesPerPixel = std::max(1, o.xSamples) * std::max(1, o.ySamples);
  if (o.samplePatterns == 0) return SamplePattern::patternsFor(pixels, samplesPerPixel);
  const uint32_t allowed = SamplePattern::patternsAllowed(o.samplePatterns, samplesPerPixel);
  if (allowed < o.samplePatterns)
    sink.warnOnce("sampling patterns", {}, "Option",
                  "\"sampling\" \"patterns\" " + std::to_string(o.samplePatterns) + " at " +
                      std::to_string(samplesPerPixel) + " samples per pixel would make a table of more than " +
                      std::to_string(SamplePattern::kMaxRequestedTable) + " samples; " + std::to_string(allowed) +
                      " are made");
  return allowed;
}

}  // namespace

FrameContext::FrameContext(const Options& o, int frame, DiagnosticSink& sink)
    : FrameLayout(o),
      options(o),
      // No motion: no time samples; no depth of field: no lens samples.
      pattern(o.xSamples, o.ySamples, frame, /*needTime=*/o.motionBlocks && o.shutterClose > o.shutterOpen,
              /*needLens=*/ThinLens(o, camera).active, o.samplePattern, o.sampleSeed,
              patternCount(o, int64_t(camera.xResolution()) * camera.yResolution(), sink)),
      taps(filter, pattern),
      diagnostics(sink),
      gridSize(std::max(1, o.gridSize)),
      eyeSplitLimit(std::max(0, o.eyeSplits)),
      motionBlur(o.motionBlocks && o.shutterClose > o.shutterOpen),
      lens(o, camera) {
  const std::string filter = o.hiderParams.getString("depthfilter", "min");
  if (filter == "max") depthFilter = DepthFilter::Max;
  else if (filter == "average") depthFilter = DepthFilter::Average;
  else if (filter == "midpoint") depthFilter = DepthFilter::Midpoint;
  else if (filter != "min")
    sink.warnOnce("depthfilter", {}, "Hider", "unknown depthfilter \"" + filter + "\"; \"min\" is used");
}

}  // namespace reyes
