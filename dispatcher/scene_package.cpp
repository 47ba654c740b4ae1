#include "dispatcher/scene_package.h"

#include <filesystem>
#include <iostream>
#include <iterator>
#include <map>
#include <stdexcept>

#include "core/ri/context.h"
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

// Compiled shaders are read through the recording file system, and shaders
// compiled on the fly are recorded as the .slb bytes the servers will read.
class RecordingShaderFiles : public sl::ShaderFiles {
 public:
  explicit RecordingShaderFiles(RecordingFileSystem& files) : files_(files) {}
  std::optional<std::string> readCompiled(const std::string& path) override {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec)) return std::nullopt;
    return files_.read(path);
  }
  void compiled(const std::string& slbPath, const std::string& bytes) override { files_.files[slbPath] = bytes; }

 private:
  RecordingFileSystem& files_;
};

}  // namespace

ScenePackage packageScene(const std::string& path, DiagnosticSink& sink, const ParseLimits& limits) {
  ScenePackage package;
  RecordingFileSystem files;
  RiContext ri(sink, [&package](Scene& scene) {
    // Only the options are needed here; the servers build the geometry.
    package.frames.push_back({uint32_t(package.frames.size()), scene.frameNumber, scene.options, scene.worldEndLoc});
  });
  RecordingShaderFiles shaderFiles(files);
  ri.setShaderFiles(&shaderFiles);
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
