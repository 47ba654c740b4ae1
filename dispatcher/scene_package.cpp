#include "dispatcher/scene_package.h"

#include <iostream>
#include <iterator>
#include <map>
#include <stdexcept>

#include "core/ri/context.h"
#include "core/ri/procedurals.h"
#include "core/rib/filesystem.h"
#include "core/rib/parser.h"
#include "farm/content_hash.h"
#include "farm/scene_hash.h"

namespace reyes::farm {

namespace {

// Reads the local disk and remembers every file it served.
class RecordingFileSystem : public FileSystem {
 public:
  std::optional<std::string> read(const std::string& path) override {
    auto contents = disk_.read(path);
    if (contents) files[path] = *contents;
    return contents;
  }
  std::map<std::string, std::string> files;

 private:
  LocalFileSystem disk_;
};

}  // namespace

ScenePackage packageScene(const std::string& path, DiagnosticSink& sink, const ParseLimits& limits) {
  ScenePackage package;
  RecordingFileSystem files;
  std::string refusal;
  RiContext ri(sink, [&](Scene& scene) {
    // Only the options are needed here; the servers build the geometry. But
    // the files DelayedReadArchive procedurals read travel with the scene:
    // expanding them here reads (and records) them.
    try {
      expandForShipping(scene.surfaces, sink);
    } catch (const RibError& e) {
      if (refusal.empty()) refusal = e.diagnostic().format();
    }
    package.frames.push_back({uint32_t(package.frames.size()), scene.frameNumber, scene.options, scene.worldEndLoc});
  });
  ri.setProceduralInput(std::shared_ptr<FileSystem>(&files, [](FileSystem*) {}), limits);
  std::string mainPath = path;
  if (path == "-") {
    mainPath = "<stdin>";
    std::string text((std::istreambuf_iterator<char>(std::cin)), std::istreambuf_iterator<char>());
    files.files[mainPath] = text;
    package.readable = parseRibString(text, mainPath, ri, sink, files, limits);
  } else {
    if (!files.read(path)) throw std::runtime_error("cannot read " + path);
    package.readable = parseRibFile(path, ri, sink, files, limits);
  }
  if (!refusal.empty()) throw std::runtime_error(refusal);
  package.scene.set_main_path(mainPath);
  for (auto& [name, contents] : files.files) {
    auto* file = package.scene.add_files();
    file->set_path(name);
    file->set_hash(contentHash(contents));
    file->set_contents(std::move(contents));
  }
  package.scene.set_hash(sceneHash(package.scene));
  return package;
}

}  // namespace reyes::farm
