#include <gtest/gtest.h>

#include "core/ri/test_harness.h"

namespace reyes {
namespace {

using testing::RiRun;

TEST(DetailRequests, TheBoundIsKeptInCameraSpaceWithTheRange) {
  RiRun run("WorldBegin\nTranslate 0 0 5\nDetail [-1 1 -2 2 -3 3]\nDetailRange [0 0 20 30]\nSphere 1 -1 1 360\n"
            "WorldEnd\n");
  EXPECT_TRUE(run.errors().empty()) << run.firstError();
  ASSERT_EQ(run.scenes.size(), 1u);
  ASSERT_EQ(run.scenes[0].surfaces.size(), 1u);
  const Attributes& a = run.scenes[0].surfaces[0]->attributes();
  ASSERT_TRUE(a.hasDetail && a.hasDetailRange);
  EXPECT_EQ(a.detailCorners[0], glm::vec3(-1, -2, 2));
  EXPECT_EQ(a.detailCorners[7], glm::vec3(1, 2, 8));
  EXPECT_EQ(a.detailRange, (std::array<float, 4>{0, 0, 20, 30}));
}

TEST(DetailRequests, BadBoundsAndRangesAreRefusedAndARangeWithoutABoundWarns) {
  RiRun run("WorldBegin\nDetailRange [0 0 20 30]\nDetailRange [5 4 3 2]\nDetail [1 0 0 1 0 1]\nWorldEnd\n");
  const std::vector<std::string> errors = {
      "t.rib:3:1: error: DetailRange: the range must not decrease (minvisible <= lowertransition <= "
      "uppertransition <= maxvisible)",
      "t.rib:4:1: error: Detail: the bound's minimum exceeds its maximum",
  };
  EXPECT_EQ(run.errors(), errors);
  ASSERT_EQ(run.warnings().size(), 1u);
  EXPECT_EQ(run.warnings()[0], "t.rib:2:1: warning: DetailRange: no Detail bound was given; the primitives are drawn whole");
}

}  // namespace
}  // namespace reyes
