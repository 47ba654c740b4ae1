#include "farm/scene_hash.h"

#include <algorithm>
#include <utility>
#include <vector>

#include "farm/content_hash.h"

namespace reyes::farm {

std::string sceneHash(const wire::Scene& scene) {
  std::vector<std::pair<std::string, std::string>> files;
  for (const auto& f : scene.files()) files.emplace_back(f.path(), f.hash());
  std::sort(files.begin(), files.end());
  // Lengths make the text unambiguous whatever the paths contain.
  std::string text = std::to_string(scene.main_path().size()) + ":" + scene.main_path() + "\n";
  for (const auto& [path, hash] : files) text += std::to_string(path.size()) + ":" + path + " " + hash + "\n";
  return contentHash(text);
}

}  // namespace reyes::farm
