// SubdivisionMesh, NuPatch and Geometry as RIB writes them: tags present or
// left out, exporters' placeholder arrays, string arguments, unknown tags and
// names warned about, malformed tag arrays refused at their file:line:col.
#include <gtest/gtest.h>

#include "core/ri/test_harness.h"

namespace reyes {
namespace {

using testing::RiRun;

const char* kQuad = "[4] [0 1 2 3] ";
const char* kP = "\"P\" [0 0 0  1 0 0  1 1 0  0 1 0]\n";

TEST(SubdivisionRequests, TagsMayBeLeftOutOrGivenAsExportersWriteThem) {
  RiRun run(std::string("WorldBegin\n") +
            "SubdivisionMesh \"catmull-clark\" " + kQuad + kP +  // no tags: the boundary face has no limit
            "SubdivisionMesh \"catmull-clark\" " + kQuad + "[\"interpolateboundary\"] [0 0] [0] [0] " + kP +
            "SubdivisionMesh \"catmull-clark\" " + kQuad +
            "[\"interpolateboundary\" \"creasemethod\"] [1 0 0 0 0 1] [1] [] [\"chaikin\"] " + kP +
            "HierarchicalSubdivisionMesh \"catmull-clark\" " + kQuad + "[\"interpolateboundary\"] [0 0 0] [] [] [] " +
            kP + "WorldEnd\n");
  EXPECT_TRUE(run.errors().empty()) << run.firstError();
  const std::vector<std::string> expected = {
      "t.rib:2:1: warning: SubdivisionMesh: the primitive has no area; nothing to render",
      "t.rib:4:47: warning: SubdivisionMesh: unknown subdivision tag \"creasemethod\"; ignored",
  };
  EXPECT_EQ(run.warnings(), expected);
  ASSERT_EQ(run.scenes.size(), 1u);
  EXPECT_EQ(run.scenes[0].surfaces.size(), 3u);
}

TEST(SubdivisionRequests, MalformedTagsAreRefusedWhereTheyAre) {
  RiRun run(std::string("WorldBegin\n") + "SubdivisionMesh \"catmull-clark\" " + kQuad +
            "[\"crease\"] [2] [0 1] [3] " + kP +  // one count for one tag: needs 2
            "SubdivisionMesh \"catmull-clark\" " + kQuad + "[\"crease\"] [3 1] [0 1] [3] " + kP +
            "SubdivisionMesh \"catmull-clark\" " + kQuad + "[\"hole\"] [1 0] [4] [] " + kP +
            "SubdivisionMesh \"catmull-clark\" " + kQuad + "\"interpolateboundary\" " + kP + "WorldEnd\n");
  const std::vector<std::string> expected = {
      "t.rib:2:58: error: SubdivisionMesh: expected 2 tag argument counts (2 per tag), got 1",
      "t.rib:3:58: error: SubdivisionMesh: tag \"crease\" takes 3 integer and 1 float arguments, more than the arrays "
      "have left",
      "t.rib:4:1: error: SubdivisionMesh: \"hole\" tag: face 4 is not one of the mesh's 1 faces",
  };
  const std::vector<std::string> errors = run.errors();
  ASSERT_GE(errors.size(), 3u) << run.firstError();
  for (size_t k = 0; k < 3; ++k) EXPECT_EQ(errors[k], expected[k]);
  EXPECT_EQ(errors.size(), 4u) << "a bare string where the tags go starts the parameter list";
}

TEST(SubdivisionRequests, NuPatchAndTheTeapot) {
  RiRun run(
      "WorldBegin\nNuPatch 2 2 [0 0 1 1] 0 1 2 2 [0 0 1 1] 0 1 \"Pw\" [0 0 0 1  1 0 0 1  0 1 0 1  1 1 0 1]\n"
      "Geometry \"teapot\"\nGeometry \"cow\"\nNuPatch 2 2 [0 0 1 1] 0 1 2 2 [0 0 1 1] [0 1] \"P\" [0 0 0]\nWorldEnd\n");
  const std::vector<std::string> warnings = {
      "t.rib:4:1: warning: Geometry: unknown geometry type \"cow\" (only \"teapot\"); ignored"};
  EXPECT_EQ(run.warnings(), warnings);
  ASSERT_EQ(run.errors().size(), 1u);
  EXPECT_EQ(run.errors()[0], "t.rib:5:41: error: NuPatch: expected vmin (a number), got an array of 2 numbers");
  ASSERT_EQ(run.scenes.size(), 1u);
  EXPECT_EQ(run.scenes[0].surfaces.size(), 1u + 32u);
}

}  // namespace
}  // namespace reyes
