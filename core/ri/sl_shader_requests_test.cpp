// Surface and LightSource with Shading Language shaders found on the shader
// search path, compiled on the fly.
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "core/ri/test_harness.h"
#include "core/shading/shader.h"

namespace reyes {
namespace {

using testing::RiRun;

std::string shaderDir() {
  static const std::string dir = [] {
    auto d = std::filesystem::temp_directory_path() / ("reyes_ri_sl_" + std::to_string(::getpid()));
    std::filesystem::create_directories(d);
    std::ofstream(d / "stripes.sl") << "surface stripes(float freq = 4;) {\n  Oi = Os;\n"
                                       "  Ci = Os * Cs * mod(floor(s * freq), 2);\n}\n";
    std::ofstream(d / "glow.sl") << "light glow(float intensity = 1; point from = point \"shader\" (0,0,0);) {\n"
                                    "  illuminate(from) Cl = intensity;\n}\n";
    std::ofstream(d / "broken.sl") << "surface broken() {\n  Ci = undefinedname;\n}\n";
    return d.string();
  }();
  return dir;
}

TEST(SlShaderRequests, FoundOnTheSearchPathAndCompiled) {
  RiRun run("Option \"searchpath\" \"shader\" [\"" + shaderDir() +
            ":@\"]\nWorldBegin\nLightSource \"glow\" 1 \"intensity\" 2\nSurface \"stripes\" \"float freq\" 8\n",
            /*closeAtEnd=*/false);
  EXPECT_TRUE(run.errors().empty()) << run.firstError();
  EXPECT_TRUE(run.warnings().empty()) << run.firstWarning();
  EXPECT_EQ(run.ri().attributes().surface->name(), "stripes");
  ASSERT_EQ(run.ri().attributes().lights.size(), 1u);
  EXPECT_EQ(run.ri().attributes().lights[0]->name(), "glow");
  EXPECT_FALSE(run.ri().attributes().lights[0]->isAmbient());
}

TEST(SlShaderRequests, ACompileErrorNamesTheShaderAndTheFile) {
  RiRun run("Option \"searchpath\" \"shader\" [\"" + shaderDir() + "\"]\nSurface \"matte\"\nSurface \"broken\"\n");
  EXPECT_EQ(run.firstError(), "t.rib:3:9: error: Surface: shader \"broken\": " + shaderDir() +
                                  "/broken.sl:2:8: error: undefined variable 'undefinedname'");
  EXPECT_EQ(run.ri().attributes().surface->name(), "matte");
}

TEST(SlShaderRequests, TheKindMustMatch) {
  RiRun run("Option \"searchpath\" \"shader\" [\"" + shaderDir() + "\"]\nLightSource \"stripes\" 1\n");
  EXPECT_NE(run.firstError().find("is a surface shader, not a light shader"), std::string::npos) << run.firstError();
}

TEST(SlShaderRequests, TheStandardLibraryIsOnTheDefaultPath) {
  // A name neither built in nor in the standard library (or the RIB directory) is an error.
  RiRun run("Surface \"paintedplastic\"\nSurface \"nosuchshader\"\n");
  EXPECT_EQ(run.ri().attributes().surface->name(), "paintedplastic");
  EXPECT_NE(run.firstError().find("unknown surface shader \"nosuchshader\""), std::string::npos);
}

}  // namespace
}  // namespace reyes

namespace reyes {
namespace {

TEST(SlShaderRequests, DisplacementAtmosphereAndImagerBindTheirShaders) {
  RiRun run("Imager \"background\" \"color background\" [0 0 1]\nWorldBegin\nDisplacement \"bumpy\" \"float Km\" 2\n"
            "Atmosphere \"fog\" \"distance\" 3\n",
            /*closeAtEnd=*/false);
  EXPECT_TRUE(run.errors().empty()) << run.firstError();
  EXPECT_TRUE(run.warnings().empty()) << run.firstWarning();
  ASSERT_TRUE(run.ri().attributes().displacement);
  EXPECT_EQ(run.ri().attributes().displacement->name(), "bumpy");
  ASSERT_TRUE(run.ri().attributes().atmosphere);
  EXPECT_EQ(run.ri().attributes().atmosphere->name(), "fog");
  ASSERT_TRUE(run.ri().options().imager);
  EXPECT_EQ(run.ri().options().imager->name(), "background");
}

TEST(SlShaderRequests, NullBindsNoShaderAndTheKindMustMatch) {
  RiRun run("WorldBegin\nDisplacement \"bumpy\"\nAtmosphere \"fog\"\nDisplacement \"null\"\nAtmosphere \"null\"\n"
            "Displacement \"fog\"\n",
            /*closeAtEnd=*/false);
  EXPECT_FALSE(run.ri().attributes().displacement);
  EXPECT_FALSE(run.ri().attributes().atmosphere);
  ASSERT_EQ(run.errors().size(), 1u);
  EXPECT_NE(run.firstError().find("t.rib:6:14: error: Displacement: shader \"fog\""), std::string::npos)
      << run.firstError();
  EXPECT_NE(run.firstError().find("is a volume shader, not a displacement shader"), std::string::npos);
}

TEST(SlShaderRequests, ImagerIsAnOption) {
  RiRun run("WorldBegin\nImager \"background\"\n", /*closeAtEnd=*/false);
  EXPECT_NE(run.firstError().find("options cannot change inside WorldBegin/WorldEnd"), std::string::npos)
      << run.firstError();
}

}  // namespace
}  // namespace reyes
