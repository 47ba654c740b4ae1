#include "server/scene_store.h"

#include <algorithm>
#include <stdexcept>

#include "core/util/process_time.h"
#include "farm/content_hash.h"
#include "farm/scene_hash.h"
#include "server/frame_feed.h"

namespace reyes::farm {

const PreparedScene& PreparedFrame::sceneFor(int bucket, RenderStats& stats) const {
  if (prepared->claim(bucket)) return *prepared;
  std::call_once(replayMade_, [&] {
    replay_ = std::make_unique<PreparedScene>(*scene, *context, stats, PreparedScene::Pieces::Kept);
  });
  return *replay_;
}

struct SceneStore::Entry {
  wire::Scene files;  // until the feed starts
  std::mutex mutex;   // guards everything below
  std::unique_ptr<FrameFeed> feed;
  double parseSecondsCounted = 0;  // of feed->parseSeconds(), already reported
  std::map<uint32_t, std::shared_ptr<const PreparedFrame>> prepared;
  // Buckets abandoned before their frame was sorted, by frame.
  std::map<uint32_t, std::vector<uint32_t>> abandonedEarly;
  uint32_t firstWanted = 0;  // frames before it are let go
};

namespace {

// A bound on the buckets kept for frames not sorted yet: a few frames of a
// 4K image in 16-pixel buckets. Beyond it they are dropped, which costs
// memory, never pixels.
constexpr size_t kMaxAbandonedEarly = size_t(1) << 20;

}  // namespace

SceneStore::SceneStore(uint64_t maxSceneBytes, size_t maxArrayBytes, ParseLog parseLog, size_t scenesKept)
    : maxSceneBytes_(maxSceneBytes),
      maxArrayBytes_(maxArrayBytes),
      parseLog_(std::move(parseLog)),
      scenesKept_(std::max<size_t>(1, scenesKept)) {}

bool SceneStore::has(const std::string& hash) const { return find(hash) != nullptr; }

std::shared_ptr<SceneStore::Entry> SceneStore::find(const std::string& hash) const {
  std::lock_guard lock(mutex_);
  auto it = entries_.find(hash);
  return it == entries_.end() ? nullptr : it->second;
}

std::string SceneStore::add(const wire::Scene& scene) {
  uint64_t bytes = 0;
  bool hasMain = false;
  for (const auto& f : scene.files()) {
    bytes += f.contents().size();
    if (contentHash(f.contents()) != f.hash()) return "file " + f.path() + " does not match its hash";
    hasMain = hasMain || f.path() == scene.main_path();
  }
  if (!hasMain) return "scene without its main file " + scene.main_path();
  if (sceneHash(scene) != scene.hash()) return "scene does not match its hash";
  if (bytes > maxSceneBytes_)
    return "scene of " + std::to_string(bytes) + " bytes is over this server's limit of " +
           std::to_string(maxSceneBytes_) + " bytes (--max-scene-bytes)";
  auto entry = std::make_shared<Entry>();
  entry->files = scene;
  std::lock_guard lock(mutex_);
  if (entries_.count(scene.hash())) return {};
  entries_[scene.hash()] = entry;
  order_.push_back(scene.hash());
  while (order_.size() > scenesKept_) {
    entries_.erase(order_.front());
    order_.erase(order_.begin());
  }
  return {};
}

std::shared_ptr<const PreparedFrame> SceneStore::frame(const std::string& hash, uint32_t frame,
                                                       double* loadSortSeconds) {
  auto entry = find(hash);
  if (!entry) throw std::runtime_error("scene " + hash + " is not on this server");
  std::lock_guard lock(entry->mutex);
  if (auto it = entry->prepared.find(frame); it != entry->prepared.end()) return it->second;

  if (!entry->feed) {
    ParseLimits limits;
    limits.maxArrayBytes = maxArrayBytes_;
    DiagnosticSink::Handler report;
    if (parseLog_) report = [log = parseLog_, hash](const Diagnostic& d) { log(hash, d); };
    entry->feed = std::make_unique<FrameFeed>(std::move(entry->files), limits, std::move(report), textureCacheBytes_,
                                              fetcher_);
  }
  std::shared_ptr<const Scene> scene = entry->feed->frame(frame);  // waits for the parser
  const double parsed = entry->feed->parseSeconds();
  *loadSortSeconds += parsed - entry->parseSecondsCounted;
  entry->parseSecondsCounted = parsed;
  if (!scene) return nullptr;  // already rendered and let go: a late request

  const double start = threadCpuSeconds();
  auto ready = std::make_shared<PreparedFrame>();
  ready->scene = std::move(scene);
  ready->sink = std::make_unique<DiagnosticSink>();
  ready->context = std::make_unique<FrameContext>(ready->scene->options, ready->scene->frameNumber, *ready->sink);
  RenderStats stats;
  ready->prepared = std::make_unique<PreparedScene>(*ready->scene, *ready->context, stats,
                                                   PreparedScene::Pieces::FreedWhenRenderedOrAbandoned);
  if (auto early = entry->abandonedEarly.find(frame); early != entry->abandonedEarly.end())
    for (uint32_t b : early->second) ready->prepared->abandon(int(std::min<uint32_t>(b, INT32_MAX)));
  // Frames are rendered in order: earlier ones are done with.
  for (auto it = entry->prepared.begin(); it != entry->prepared.end();)
    it = it->first < frame ? entry->prepared.erase(it) : std::next(it);
  for (auto it = entry->abandonedEarly.begin(); it != entry->abandonedEarly.end();)
    it = it->first <= frame ? entry->abandonedEarly.erase(it) : std::next(it);
  entry->firstWanted = std::max(entry->firstWanted, frame);
  entry->prepared[frame] = ready;
  *loadSortSeconds += threadCpuSeconds() - start;
  return ready;
}

void SceneStore::abandon(const std::string& hash, uint32_t frame, const std::vector<uint32_t>& buckets) {
  if (buckets.empty()) return;
  auto entry = find(hash);
  if (!entry) return;
  std::shared_ptr<const PreparedFrame> ready;
  {
    std::lock_guard lock(entry->mutex);
    if (auto it = entry->prepared.find(frame); it != entry->prepared.end()) {
      ready = it->second;
    } else if (frame >= entry->firstWanted) {
      auto& early = entry->abandonedEarly[frame];
      size_t held = 0;
      for (const auto& [f, list] : entry->abandonedEarly) held += list.size();
      if (held + buckets.size() <= kMaxAbandonedEarly) early.insert(early.end(), buckets.begin(), buckets.end());
      return;
    } else {
      return;  // a frame already let go
    }
  }
  // Outside the store's lock: render jobs asking for the frame need not wait.
  for (uint32_t b : buckets) ready->prepared->abandon(int(std::min<uint32_t>(b, INT32_MAX)));
}

}  // namespace reyes::farm
