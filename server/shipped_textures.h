#pragma once
// A render server's texture files: the ones shipped with the scene, written
// once to a local file named by their content hash (OpenImageIO reads files,
// not memory), and never anything else of this disk.
#include <memory>
#include <mutex>
#include <string>

#include "core/rib/memory_filesystem.h"
#include "core/texture/texture_context.h"

namespace reyes::farm {

class ShippedTextureFiles final : public TextureFiles {
 public:
  // `cacheDirectory`: where the local copies go (made if missing).
  ShippedTextureFiles(std::shared_ptr<MemoryFileSystem> shipped, std::string cacheDirectory);
  std::optional<std::string> localPath(const std::string& path) override;

  // The default cache: netreyes-textures-<uid> in the temporary directory.
  static std::string defaultCacheDirectory();

 private:
  std::shared_ptr<MemoryFileSystem> shipped_;
  std::string cache_;
  std::mutex mutex_;
};

}  // namespace reyes::farm
