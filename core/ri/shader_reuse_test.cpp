#include "core/ri/shader_reuse.h"

#include <gtest/gtest.h>

#include "core/ri/test_harness.h"
#include "core/shading/shader.h"

namespace reyes {
namespace {

using testing::RiRun;

// The surface shader of each primitive of the first world.
std::vector<const SurfaceShader*> surfacesOf(const RiRun& run) {
  std::vector<const SurfaceShader*> out;
  for (const auto& s : run.scenes.at(0).surfaces) out.push_back(s->attributes().surface.get());
  return out;
}

TEST(ShaderReuse, RepeatedSurfaceRequestsShareOneInstance) {
  RiRun run(
      "WorldBegin\n"
      "AttributeBegin Surface \"plastic\" \"roughness\" [0.08] Sphere 1 -1 1 360 AttributeEnd\n"
      "AttributeBegin Color [1 0 0] Surface \"plastic\" \"roughness\" [0.08] Translate 1 0 0 Sphere 1 -1 1 360 "
      "AttributeEnd\n"
      "AttributeBegin Surface \"plastic\" \"roughness\" [0.2] Sphere 1 -1 1 360 AttributeEnd\n"
      "AttributeBegin Translate 1 0 0 Surface \"plastic\" \"roughness\" [0.08] Sphere 1 -1 1 360 AttributeEnd\n"
      "AttributeBegin Surface \"matte\" Sphere 1 -1 1 360 AttributeEnd\n"
      "AttributeBegin Surface \"matte\" \"Kd\" [1] Sphere 1 -1 1 360 AttributeEnd\n"
      "WorldEnd\n");
  ASSERT_TRUE(run.errors().empty()) << run.firstError();
  const auto s = surfacesOf(run);
  ASSERT_EQ(s.size(), 6u);
  EXPECT_EQ(s[0], s[1]) << "the same program, values and shader space (a colour is not the shader's)";
  EXPECT_NE(s[1], s[2]) << "another roughness";
  EXPECT_NE(s[2], s[3]);
  EXPECT_NE(s[0], s[3]) << "another shader space";
  EXPECT_NE(s[3], s[4]) << "another program";
  EXPECT_NE(s[4], s[5]) << "a value given where the other takes the default";
}

TEST(ShaderReuse, AReusedRequestWarnsOfItsUnusedParametersAsTheFirstDid) {
  RiRun run(
      "Declare \"intensity\" \"float\"\n"
      "WorldBegin\n"
      "AttributeBegin Surface \"matte\" \"intensity\" 2 Sphere 1 -1 1 360 AttributeEnd\n"
      "AttributeBegin Surface \"matte\" \"intensity\" 2 Sphere 1 -1 1 360 AttributeEnd\n"
      "WorldEnd\n");
  const auto s = surfacesOf(run);
  ASSERT_EQ(s.size(), 2u);
  EXPECT_EQ(s[0], s[1]);
  ASSERT_EQ(run.warnings().size(), 2u) << run.firstWarning();
  EXPECT_NE(run.warnings()[1].find("t.rib:4:"), std::string::npos) << run.warnings()[1];
  EXPECT_NE(run.warnings()[1].find("\"intensity\" is not used by \"matte\""), std::string::npos)
      << run.warnings()[1];
}

TEST(ShaderReuse, ParamValuesCompareNamesDeclarationsAndValues) {
  auto list = [](const std::string& name, ParamType type, std::vector<double> numbers) {
    ParamList l;
    Param p;
    p.name = name;
    p.decl.type = type;
    p.numbers = std::move(numbers);
    l.add(p);
    return l;
  };
  EXPECT_TRUE(sameParamValues(list("Kd", ParamType::Float, {1}), list("Kd", ParamType::Float, {1})));
  EXPECT_FALSE(sameParamValues(list("Kd", ParamType::Float, {1}), list("Ks", ParamType::Float, {1})));
  EXPECT_FALSE(sameParamValues(list("Kd", ParamType::Float, {1}), list("Kd", ParamType::Float, {0.5})));
  EXPECT_FALSE(sameParamValues(list("c", ParamType::Color, {1, 1, 1}), list("c", ParamType::Point, {1, 1, 1})));
  EXPECT_FALSE(sameParamValues(list("Kd", ParamType::Float, {1}), ParamList{}));
}

}  // namespace
}  // namespace reyes
