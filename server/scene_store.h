#pragma once
// What a render server keeps: scenes by content hash, parsed from exactly the
// files shipped with them (a MemoryFileSystem: nothing else can be read), and
// the sorted scene of the frame being rendered. Thread-safe; the first
// render job that needs a scene or a frame loads or sorts it, the others wait.
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "core/render/prepared_scene.h"
#include "core/rib/parser.h"
#include "farm/protocol.h"
#include "server/shipped_textures.h"

namespace reyes::farm {

// One frame, sorted into buckets, ready for renderBucket().
struct PreparedFrame {
  std::shared_ptr<const Scene> scene;
  std::unique_ptr<DiagnosticSink> sink;
  std::unique_ptr<FrameContext> context;
  std::unique_ptr<PreparedScene> prepared;
  // The scene to render `bucket` from: `prepared` the first time, after
  // that (the dispatcher asked again, e.g. after this server rejoined) a
  // second sorting that keeps its pieces, made on first need.
  const PreparedScene& sceneFor(int bucket, RenderStats& stats) const;

 private:
  mutable std::once_flag replayMade_;
  mutable std::unique_ptr<PreparedScene> replay_;
};

class SceneStore {
 public:
  // Where a scene's parse diagnostics go (the server's log), if anywhere.
  using ParseLog = std::function<void(const std::string& sceneHash, const Diagnostic&)>;

  // `maxSceneBytes`: larger scenes are refused, and `maxArrayBytes` bounds
  // the memory of one request's values (a server protects its memory).
  explicit SceneStore(uint64_t maxSceneBytes, size_t maxArrayBytes = ParseLimits{}.maxArrayBytes,
                      ParseLog parseLog = nullptr, size_t scenesKept = 2);

  // The most the host's texture cache keeps (ShippedTextureFiles).
  void setTextureCacheBytes(uint64_t bytes) { textureCacheBytes_ = bytes; }
  // Where texture files the scenes did not ship are asked for (not owned).
  void setFileFetcher(FileFetcher* fetcher) { fetcher_ = fetcher; }

  bool has(const std::string& hash) const;
  // Checks the files against their hashes and keeps the scene (unparsed).
  // Returns an error message, empty on success.
  std::string add(const wire::Scene& scene);
  // The frame (index of its WorldEnd) ready to render, loading and sorting as
  // needed; adds the seconds spent to *loadSortSeconds. Throws
  // std::runtime_error with the reason when the scene cannot be loaded.
  // Null for a frame before one already asked for (frames come in order and
  // earlier ones are let go): a late request, to be ignored.
  std::shared_ptr<const PreparedFrame> frame(const std::string& hash, uint32_t frame, double* loadSortSeconds);
  // Buckets of the frame that other servers rendered: what the frame's
  // pieces keep for them is freed (PreparedScene::abandon), now or, for a
  // frame not sorted yet, as soon as it is. Unknown scenes, frames already
  // let go and buckets outside the frame are ignored.
  void abandon(const std::string& hash, uint32_t frame, const std::vector<uint32_t>& buckets);

 private:
  struct Entry;
  std::shared_ptr<Entry> find(const std::string& hash) const;

  uint64_t maxSceneBytes_;
  size_t maxArrayBytes_;
  ParseLog parseLog_;
  size_t scenesKept_;
  uint64_t textureCacheBytes_ = ShippedTextureFiles::kDefaultCacheBytes;
  FileFetcher* fetcher_ = nullptr;
  mutable std::mutex mutex_;
  std::map<std::string, std::shared_ptr<Entry>> entries_;
  std::vector<std::string> order_;  // oldest first
};

}  // namespace reyes::farm
