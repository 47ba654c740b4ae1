#include "core/render/render_rib.h"

#include "core/render/frame_renderer.h"
#include "core/ri/context.h"
#include "core/rib/filesystem.h"
#include "core/rib/parser.h"

namespace reyes {

namespace {

template <typename Parse>
RibRenderResult render(DiagnosticSink& sink, int threads, int bucketSize, Parse parse) {
  RibRenderResult result;
  RiContext ri(sink, [&](Scene& scene) {
    if (bucketSize > 0) scene.options.bucketWidth = scene.options.bucketHeight = bucketSize;
    FrameContext frame(scene.options, scene.frameNumber, sink);
    RenderedFrame rendered;
    rendered.frame = scene.frameNumber;
    RenderSettings settings;
    settings.threads = threads;
    rendered.image = renderFrame(scene, frame, settings, rendered.stats);
    result.frames.push_back(std::move(rendered));
  });
  auto files = std::make_shared<LocalFileSystem>();
  ri.setProceduralInput(files, ParseLimits{});
  result.readable = parse(ri, *files);
  return result;
}

}  // namespace

RibRenderResult renderRibText(const std::string& rib, DiagnosticSink& sink, int threads, int bucketSize,
                              const std::string& name) {
  return render(sink, threads, bucketSize,
                [&](RiContext& ri, FileSystem& files) { return parseRibString(rib, name, ri, sink, files); });
}

RibRenderResult renderRibFile(const std::string& path, DiagnosticSink& sink, int threads) {
  return render(sink, threads, 0,
                [&](RiContext& ri, FileSystem& files) { return parseRibFile(path, ri, sink, files); });
}

}  // namespace reyes
