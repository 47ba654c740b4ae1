// ReadArchive reaches the RenderMan interface as the archive's own requests,
// each with its include chain.
#include <gtest/gtest.h>

#include "core/ri/test_harness.h"

namespace reyes {
namespace {

using testing::RiRun;

TEST(ReadArchiveThroughTheInterface, ArchivedGeometryJoinsTheWorld) {
  MemoryFileSystem files;
  files.add("scene/parts/ball.rib", "Color 1 0 0\nSphere 1 -1 1 360\nSphere 1 -1 1\n");
  RiRun run("WorldBegin\nAttributeBegin\nReadArchive \"scene/parts/ball.rib\"\nAttributeEnd\nDisk 0 1 360\nWorldEnd\n",
            true, files);
  ASSERT_TRUE(run.parsed);
  ASSERT_EQ(run.scenes.size(), 1u);
  const auto& s = run.scenes[0].surfaces;
  ASSERT_EQ(s.size(), 2u);
  EXPECT_EQ(s[0]->attributes().color, glm::vec3(1, 0, 0));
  EXPECT_EQ(s[0]->loc().toString(), "scene/parts/ball.rib:2:1");
  ASSERT_TRUE(s[0]->loc().includedFrom);
  EXPECT_EQ(s[0]->loc().includedFrom->toString(), "t.rib:3:1");
  EXPECT_EQ(s[1]->attributes().color, glm::vec3(1)) << "the archive's Color ended with the attribute block";
  ASSERT_EQ(run.sink.all().size(), 1u);
  EXPECT_EQ(run.sink.all()[0].format(),
            "scene/parts/ball.rib:3:1: error: Sphere: expected 4 numbers, got 3\n  included from t.rib:3:1");
}

TEST(ReadArchiveThroughTheInterface, SearchPathWithDefaultAndPrevious) {
  MemoryFileSystem files;
  files.add("lib/a.rib", "Sphere 1 -1 1 360\n");
  files.add("lib2/b.rib", "Disk 0 1 360\n");
  files.add("scene/c.rib", "Cone 1 1 360\n");
  files.add("lib2/c.rib", "Torus 1 0.5 0 360 360\n");
  // "@" (beside the including file) first, then lib2; then lib before the previous path ("&").
  RiRun run(
      "Option \"searchpath\" \"archive\" [\"@:lib2\"]\nOption \"searchpath\" \"archive\" [\"lib:&\"]\n"
      "WorldBegin\nReadArchive \"a.rib\"\nReadArchive \"b.rib\"\nReadArchive \"c.rib\"\n"
      "ReadArchive \"d.rib\"\nWorldEnd\n",
      true, files);
  // The main file is scene/main.rib's stand-in t.rib: "@" is its directory, ".".
  ASSERT_EQ(run.scenes.size(), 1u);
  const auto& s = run.scenes[0].surfaces;
  ASSERT_EQ(s.size(), 3u);
  EXPECT_EQ(s[0]->loc().toString(), "lib/a.rib:1:1");
  EXPECT_EQ(s[1]->loc().toString(), "lib2/b.rib:1:1");
  EXPECT_EQ(s[2]->loc().toString(), "lib2/c.rib:1:1") << "scene/ is on no search path";
  ASSERT_EQ(run.errors().size(), 1u);
  EXPECT_EQ(run.errors()[0],
            "t.rib:7:1: error: ReadArchive: cannot read archive \"lib/d.rib\", \"d.rib\" or \"lib2/d.rib\"");
}

}  // namespace
}  // namespace reyes
