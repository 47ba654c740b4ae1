#include "core/render/frame_renderer.h"

#include <tbb/parallel_for.h>
#include <tbb/global_control.h>
#include <tbb/task_arena.h>

#include <atomic>
#include <functional>
#include <memory>
#include <mutex>
#include <thread>

#include "core/render/prepared_scene.h"
#include "core/texture/texture_context.h"
#include "core/util/usable_cores.h"

namespace reyes {

namespace {

// Renders every bucket of the frame into `film`, on threads.
void renderBuckets(const Scene& scene, const FrameContext& frame, const RenderSettings& settings, RenderStats& stats,
                   const std::function<Film&(int buckets)>& makeFilm) {
  PreparedScene prepared(scene, frame, stats);
  const int buckets = frame.layout.count();
  Film& film = makeFilm(buckets);

  int threads = settings.threads > 0 ? settings.threads : usableCores();
  threads = std::max(1, std::min(threads, std::max(1, buckets)));

  // Workers take buckets in index order, so the Film's waiting tiles and the
  // live grids stay within a band of neighbouring buckets.
  std::atomic<int> next{0};
  std::atomic<int> done{0};
  std::mutex statsMutex, progressMutex;
  auto work = [&](int) {
    RenderStats local;
    for (int b = next++; b < buckets; b = next++) {
      film.add(renderBucket(prepared, b, local));
      const int finished = ++done;
      if (settings.progress) {
        std::lock_guard lock(progressMutex);
        settings.progress(finished, buckets);
      }
    }
    std::lock_guard lock(statsMutex);
    stats.merge(local);
  };
  if (threads == 1) {
    work(0);
  } else {
    // As many as asked for, even beyond the cores this process may use
    // (oneTBB's own limit): the user chose to oversubscribe.
    tbb::global_control allowed(tbb::global_control::max_allowed_parallelism, size_t(threads));
    tbb::task_arena arena(threads);
    arena.execute([&] { tbb::parallel_for(0, threads, work, tbb::simple_partitioner()); });
  }
  if (scene.textures)
    if (const TextureLookups* cache = scene.textures->lookupsIfMade()) {
      stats.textureCacheBytes = uint64_t(std::max<int64_t>(0, cache->memoryUsed()));
      stats.textureCachePeakBytes = uint64_t(std::max<int64_t>(0, cache->peakMemoryUsed()));
    }
}

}  // namespace

FilmImage renderFrame(const Scene& scene, const FrameContext& frame, const RenderSettings& settings,
                      RenderStats& stats) {
  std::unique_ptr<Film> film;
  renderBuckets(scene, frame, settings, stats, [&](int buckets) -> Film& {
    film = std::make_unique<Film>(frame.camera.xResolution(), frame.camera.yResolution(), frame.camera.cropRect(),
                                  buckets, frame.wantDepth);
    film->setImager(frame.options.imager, &frame.diagnostics);
    return *film;
  });
  return film->resolve(frame.options.exposureGain, frame.options.exposureGamma);
}

void renderFrame(const Scene& scene, const FrameContext& frame, const RenderSettings& settings, RenderStats& stats,
                 FilmRows& out) {
  std::unique_ptr<Film> film;
  renderBuckets(scene, frame, settings, stats, [&](int) -> Film& {
    film = std::make_unique<Film>(frame.camera.xResolution(), frame.camera.yResolution(), frame.layout,
                                  frame.wantDepth, frame.options.exposureGain, frame.options.exposureGamma, out);
    film->setImager(frame.options.imager, &frame.diagnostics);
    return *film;
  });
}

}  // namespace reyes
