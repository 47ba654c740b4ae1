#pragma once
// Renders a whole frame in one process: buckets in parallel on threads, tiles
// into the Film in bucket order.
#include <functional>

#include "core/film/film.h"
#include "core/render/frame_context.h"
#include "core/render/render_stats.h"
#include "core/scene/scene.h"

namespace reyes {

struct RenderSettings {
  int threads = 0;  // 0: all cores
  // Called after each bucket with (buckets done, buckets in all); from any thread, serialised.
  std::function<void(int, int)> progress;
};

FilmImage renderFrame(const Scene& scene, const FrameContext& frame, const RenderSettings& settings,
                      RenderStats& stats);
// The same, streaming: each row goes to `out` as soon as the buckets reaching
// it are done, and only that band of rows is held.
void renderFrame(const Scene& scene, const FrameContext& frame, const RenderSettings& settings, RenderStats& stats,
                 FilmRows& out);

}  // namespace reyes
