// Surface and LightSource with the standard library (core/stdlib): found by
// every process, whatever its disk holds; behind a shader of the same name in
// the RIB's directory; with their parameters' errors at file:line:col.
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "core/ri/context.h"
#include "core/ri/test_harness.h"
#include "core/shading/shader.h"
#include "core/stdlib/standard_library.h"

namespace reyes {
namespace {

using testing::RiRun;

// A server's shader files: nothing on any disk, nothing compiled.
struct NoShaderFiles : sl::ShaderFiles {
  std::optional<std::string> readCompiled(const std::string&) override { return std::nullopt; }
  bool mayCompile() const override { return false; }
};

TEST(StandardShaderRequests, EveryProcessFindsThemWithoutADisk) {
  DiagnosticSink sink;
  NoShaderFiles none;
  std::vector<Scene> scenes;
  RiContext ri(sink, [&](Scene& s) { scenes.push_back(std::move(s)); });
  ri.setShaderFiles(&none);
  MemoryFileSystem files;
  parseRibString("WorldBegin\nLightSource \"spotlight\" 1 \"intensity\" 3\nSphere 1 -1 1 360\nAttributeBegin\n"
                 "Surface \"plastic\" \"roughness\" 0.2\nSphere 1 -1 1 360\nAttributeEnd\nWorldEnd\n",
                 "t.rib", ri, sink, files);
  EXPECT_TRUE(sink.all().empty()) << sink.all().front().format();
  ASSERT_EQ(scenes.size(), 1u);
  ASSERT_EQ(scenes[0].surfaces.size(), 2u);
  // The first sphere has the surface every graphics state starts with.
  const Attributes& first = scenes[0].surfaces[0]->attributes();
  EXPECT_EQ(first.surface->name(), "defaultsurface");
  EXPECT_TRUE(first.surface->opacityIsOs());
  const Attributes& second = scenes[0].surfaces[1]->attributes();
  EXPECT_EQ(second.surface->name(), "plastic");
  ASSERT_EQ(second.lights.size(), 1u);
  EXPECT_EQ(second.lights[0]->name(), "spotlight");
}

TEST(StandardShaderRequests, TheyComeLastEvenWhenTheSearchPathLeavesThemOut) {
  RiRun run("Option \"searchpath\" \"shader\" [\"/nonexistent\"]\nSurface \"metal\"\nLightSource \"pointlight\" 1\n",
            /*closeAtEnd=*/false);
  EXPECT_TRUE(run.errors().empty()) << run.firstError();
  EXPECT_EQ(run.ri().attributes().surface->name(), "metal");
}

TEST(StandardShaderRequests, AShaderOfTheSameNameInTheRibDirectoryComesFirst) {
  const auto dir = std::filesystem::temp_directory_path() / ("reyes_ri_stdlib_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "matte.sl") << "surface matte(float Kd = 1; float mine = 1;) {\n  Oi = Os;\n  Ci = Cs;\n}\n";
  const std::string rib = (dir / "scene.rib").string();
  std::ofstream(rib) << "Surface \"matte\" \"mine\" [2]\n";
  DiagnosticSink sink;
  RiContext ri(sink, [](Scene&) {});
  LocalFileSystem disk;
  parseRibFile(rib, ri, sink, disk);
  // "mine" is a parameter of the RIB directory's matte alone.
  EXPECT_TRUE(sink.all().empty()) << sink.all().front().format();
  EXPECT_EQ(ri.attributes().surface->name(), "matte");
  std::filesystem::remove_all(dir);
}

TEST(StandardShaderRequests, ParameterErrorsNameTheFileLineAndColumn) {
  struct Case {
    std::string rib, where, what;
  };
  for (const Case& c : {Case{"Surface \"plastic\"\n  \"roughness\" [-0.5]\n", "t.rib:2:3:",
                             "Surface: plastic: parameter \"roughness\" must not be negative"},
                        Case{"Surface \"matte\" \"Kd\" [1 2]\n", "t.rib:1:17:",
                             "Surface: matte: parameter \"Kd\" expects 1 number (float), got 2"},
                        Case{"LightSource \"spotlight\" 1 \"from\" [0 0 1] \"to\" [0 0 1]\n", "t.rib:1:42:",
                             "LightSource: spotlight: \"from\" and \"to\" are the same point"},
                        Case{"LightSource \"pointlight\" 1 \"intensity\" \"bright\"\n", "t.rib:1:28:",
                             "LightSource: parameter \"intensity\" (uniform float) expects numbers"}}) {
    RiRun run(c.rib, /*closeAtEnd=*/false);
    const std::string e = run.firstError();
    EXPECT_EQ(e.rfind(c.where, 0), 0u) << e;
    EXPECT_NE(e.find(c.what), std::string::npos) << e;
  }
}

// Thousands of Surface requests naming one shader look for it once per world:
// each lookup tries the directories of the search path and parses the file.
TEST(StandardShaderRequests, AWorldLooksForEachShaderNameOnce) {
  struct CountingShaderFiles : NoShaderFiles {
    int reads = 0;
    std::optional<std::string> readCompiled(const std::string&) override {
      ++reads;
      return std::nullopt;
    }
  };
  DiagnosticSink sink;
  CountingShaderFiles counting;
  std::vector<Scene> scenes;
  RiContext ri(sink, [&](Scene& s) { scenes.push_back(std::move(s)); });
  ri.setShaderFiles(&counting);
  std::string world = "WorldBegin\n";
  for (int i = 0; i < 50; ++i) world += "AttributeBegin\nSurface \"plastic\" \"Kd\" 0.5\nSphere 1 -1 1 360\nAttributeEnd\n";
  world += "WorldEnd\n";
  MemoryFileSystem files;
  parseRibString("FrameBegin 1\n" + world + "FrameEnd\nFrameBegin 2\n" + world + "FrameEnd\n", "t.rib", ri, sink, files);
  EXPECT_TRUE(sink.all().empty()) << sink.all().front().format();
  ASSERT_EQ(scenes.size(), 2u);
  EXPECT_EQ(scenes[1].surfaces.size(), 50u);
  for (const Scene& scene : scenes)
    for (const auto& surface : scene.surfaces) EXPECT_EQ(surface->attributes().surface->name(), "plastic");
  // One read of the RIB directory's plastic.slb per world (the standard
  // library's comes from the program itself).
  EXPECT_EQ(counting.reads, 2);
}

// A shader rewritten between two frames is read anew by the second.
TEST(StandardShaderRequests, AShaderChangedBetweenFramesIsReadAgain) {
  const auto dir = std::filesystem::temp_directory_path() / ("reyes_ri_reread_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  auto writeShader = [&](const std::string& param) {
    std::ofstream(dir / "mine.sl") << "surface mine(float " << param << " = 1;) {\n  Oi = Os;\n  Ci = Cs;\n}\n";
  };
  const std::string rib = (dir / "scene.rib").string();
  DiagnosticSink sink;
  RiContext ri(sink, [](Scene&) {});
  LocalFileSystem disk;
  for (const std::string param : {"first", "second"}) {
    writeShader(param);
    std::filesystem::remove(dir / "mine.slb");
    std::ofstream(rib) << "WorldBegin\nSurface \"mine\" \"" << param << "\" [2]\nSphere 1 -1 1 360\nWorldEnd\n";
    parseRibFile(rib, ri, sink, disk);
    // A parameter of the shader as it was then: no "undeclared" warning.
    EXPECT_TRUE(sink.all().empty()) << param << ": " << sink.all().front().format();
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace reyes
