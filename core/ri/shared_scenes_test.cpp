// The real RIB files in ../shared/scenes (see its INDEX.md) through the whole
// RenderMan interface. The only errors allowed are shaders that are not built
// in (their .sl sources sit beside the scenes). Skipped when the folder is absent.
#include <gtest/gtest.h>

#include <filesystem>

#include "core/ri/context.h"
#include "core/rib/filesystem.h"
#include "core/rib/parser.h"

namespace reyes {
namespace {

bool isMissingShader(const Diagnostic& d) {
  for (const char* kind : {"surface", "light", "displacement", "volume", "imager"})
    if (d.message.find(std::string("unknown ") + kind + " shader") != std::string::npos) return true;
  return false;
}

TEST(SharedScenes, RunThroughTheInterface) {
  namespace fs = std::filesystem;
  fs::path root = NETREYES_SHARED_SCENES;
  std::error_code ec;
  if (!fs::is_directory(root, ec)) GTEST_SKIP() << "no shared scenes at " << root;
  int files = 0;
  for (const auto& entry : fs::recursive_directory_iterator(root)) {
    if (entry.path().extension() != ".rib" || entry.path().filename() == "simple_archive.rib") continue;
    ++files;
    DiagnosticSink sink;
    int frames = 0;
    size_t surfaces = 0;
    RiContext ri(sink, [&](Scene& s) {
      ++frames;
      surfaces += s.surfaces.size();
    });
    // Nothing is rendered, so the depth maps a MakeShadow reads are never
    // written: the Make* requests are checked, not run.
    ri.setTextureMaker([](const MakeTextureJob&, const FileLoc&) {});
    LocalFileSystem disk;
    EXPECT_TRUE(parseRibFile(entry.path().string(), ri, sink, disk)) << entry.path();
    for (const Diagnostic& d : sink.all())
      if (d.severity >= Severity::Error && !isMissingShader(d)) ADD_FAILURE() << d.format();
    EXPECT_GE(frames, 1) << entry.path();
    RecordProperty(entry.path().filename().string(), std::to_string(surfaces) + " surfaces");
  }
  EXPECT_GT(files, 0);
}

}  // namespace
}  // namespace reyes
