#include <gtest/gtest.h>

#include "core/ri/test_harness.h"
#include "core/ri/transforms.h"
#include "core/geometry/surface_motion.h"

#include <cmath>

namespace reyes {
namespace {

using testing::RiRun;

TEST(MotionBlocks, EveryTimeSampleIsKept) {
  RiRun run(
      "Shutter 0 1\nWorldBegin\nMotionBegin [0 1]\nTranslate 1 0 0\nTranslate 0 100 0\nMotionEnd\n"
      "MotionBegin [0 0.5 1]\nSphere 1 -1 1 360\nSphere 2 -2 2 360\nSphere 3 -3 3 360\nMotionEnd\nWorldEnd\n");
  EXPECT_TRUE(run.errors().empty()) << run.firstError();
  EXPECT_TRUE(run.warnings().empty());
  ASSERT_EQ(run.scenes.size(), 1u);
  EXPECT_EQ(run.scenes[0].options.shutterClose, 1.0f);
  EXPECT_TRUE(run.scenes[0].options.motionBlocks);
  ASSERT_EQ(run.scenes[0].surfaces.size(), 1u);
  const Surface& sphere = *run.scenes[0].surfaces[0];
  ASSERT_NE(sphere.motion(), nullptr);
  EXPECT_EQ(sphere.motion()->times, (std::vector<float>{0, 0.5f, 1}));
  ASSERT_EQ(sphere.motion()->later.size(), 2u);
  // Each deformation sample under the moving transformation at its own time
  // (linear between the transformation's keys).
  const Bound3 keys[3] = {sphere.bound(UvRect{}), sphere.motion()->later[0]->bound(UvRect{}),
                          sphere.motion()->later[1]->bound(UvRect{})};
  const float radius[3] = {1, 2, 3};
  const glm::vec2 centre[3] = {{1, 0}, {0.5f, 50}, {0, 100}};
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR((keys[k].min.x + keys[k].max.x) / 2, centre[k].x, 0.05) << k;
    EXPECT_NEAR((keys[k].min.y + keys[k].max.y) / 2, centre[k].y, 0.05) << k;
    EXPECT_NEAR(keys[k].max.y - keys[k].min.y, 2 * radius[k], 0.2 * radius[k]) << k;
  }
}

TEST(MotionBlocks, AMovingTransformationMovesWhatFollows) {
  RiRun run(
      "Shutter 0 1\nWorldBegin\nMotionBegin [0 1]\nTranslate 0 0 0\nTranslate 10 0 0\nMotionEnd\n"
      "Scale 2 2 2\nAttributeBegin\nTranslate 0 1 0\nSphere 1 -1 1 360\nAttributeEnd\nSphere 1 -1 1 360\n"
      "Identity\nSphere 1 -1 1 360\nWorldEnd\n");
  EXPECT_TRUE(run.errors().empty()) << run.firstError();
  ASSERT_EQ(run.scenes.size(), 1u);
  ASSERT_EQ(run.scenes[0].surfaces.size(), 3u);
  const auto& s = run.scenes[0].surfaces;
  for (int k = 0; k < 2; ++k) {
    ASSERT_NE(s[k]->motion(), nullptr) << k;
    const Bound3 b0 = s[k]->bound(UvRect{}), b1 = s[k]->motion()->later.at(0)->bound(UvRect{});
    EXPECT_NEAR(b1.min.x - b0.min.x, 10, 1e-3) << k;
    EXPECT_NEAR(b1.max.y - b1.min.y, 4, 0.2) << "scaled after the motion block";
  }
  EXPECT_NEAR(s[0]->bound(UvRect{}).min.y, 0, 0.1) << "Translate 0 1 0 in the scaled space";
  EXPECT_EQ(s[2]->motion(), nullptr) << "Identity: the world's own transformation, which does not move";
}

TEST(MotionBlocks, CameraMotionBeforeTheWorld) {
  RiRun run("MotionBegin [0 1]\nTranslate 1 10 -440\nTranslate 50 10 -440\nMotionEnd\nWorldBegin\n"
            "Sphere 1 -1 1 360\nWorldEnd\n");
  EXPECT_TRUE(run.errors().empty()) << run.firstError();
  ASSERT_EQ(run.scenes.size(), 1u);
  EXPECT_EQ(run.scenes[0].cameraFromWorld, translation({1, 10, -440}));
  ASSERT_EQ(run.scenes[0].surfaces.size(), 1u);
  const Surface& sphere = *run.scenes[0].surfaces[0];
  ASSERT_NE(sphere.motion(), nullptr);
  EXPECT_NEAR(sphere.motion()->later.at(0)->bound(UvRect{}).min.x - sphere.bound(UvRect{}).min.x, 49, 1e-3);
}

TEST(MotionBlocks, DeformationNeedsTheSamePrimitive) {
  RiRun run(
      "WorldBegin\nMotionBegin [0 1]\nSphere 1 -1 1 360\nCylinder 1 -1 1 360\nMotionEnd\n"
      "MotionBegin [0 1]\nSphere 1 -1 1 360\nSphere 1 -1 1 360\nMotionEnd\n"
      "MotionBegin [0 1]\nColor [1 0 0]\nColor [0 1 0]\nMotionEnd\nWorldEnd\n");
  EXPECT_EQ(run.errors(), (std::vector<std::string>{
                              "t.rib:4:1: error: Cylinder: a motion block holds one kind of request (this one "
                              "began with Sphere)",
                              "t.rib:5:1: error: MotionEnd: the motion block begun at t.rib:2:1 has 2 time samples "
                              "but 1 request",
                          }));
  EXPECT_EQ(run.warnings(), std::vector<std::string>{"t.rib:12:1: warning: Color: only transformations and "
                                                     "primitives move; the first time sample is used"});
  ASSERT_EQ(run.scenes.size(), 1u);
  ASSERT_EQ(run.scenes[0].surfaces.size(), 1u) << "the failed block adds nothing";
  EXPECT_NE(run.scenes[0].surfaces[0]->motion(), nullptr);
}

TEST(MotionBlocks, TimeSamplesAreBounded) {
  std::string times;
  for (int k = 0; k < 65; ++k) times += std::to_string(k) + " ";
  RiRun run("MotionBegin [" + times + "]\n");
  ASSERT_FALSE(run.errors().empty());
  EXPECT_EQ(run.errors().front(), "t.rib:1:1: error: MotionBegin: at most 64 time samples, got 65");
}

TEST(MotionBlocks, DepthOfFieldAndMotionFactor) {
  RiRun run("DepthOfField 2.8 0.05 3\nWorldBegin\nGeometricApproximation \"motionfactor\" 2\n"
            "Sphere 1 -1 1 360\nWorldEnd\nDepthOfField -1 1 1\nDepthOfField\nWorldBegin\nWorldEnd\n");
  EXPECT_EQ(run.errors(), std::vector<std::string>{"t.rib:6:1: error: DepthOfField: the f-stop must be positive, "
                                                   "got -1; ignored"});
  ASSERT_EQ(run.scenes.size(), 2u);
  EXPECT_EQ(run.scenes[0].options.fStop, 2.8f);
  EXPECT_EQ(run.scenes[0].options.focalLength, 0.05f);
  EXPECT_EQ(run.scenes[0].options.focalDistance, 3.0f);
  EXPECT_EQ(run.scenes[0].surfaces.at(0)->attributes().motionFactor, 2.0f);
  EXPECT_TRUE(std::isinf(run.scenes[1].options.fStop)) << "no arguments: a pinhole";
}

TEST(MotionBlocks, Errors) {
  RiRun run(
      "MotionBegin [0 1]\nTranslate 1 0 0\nRotate 90 0 0 1\nMotionEnd\nMotionEnd\nMotionBegin [1 0]\n"
      "MotionBegin [0 1]\nTranslate 1 0 0\nTranslate 2 0 0\nTranslate 3 0 0\nMotionBegin [0 1]\nMotionEnd\n"
      "MotionBegin [0 1]\nWorldBegin\nMotionEnd\n");
  std::vector<std::string> expected = {
      "t.rib:3:1: error: Rotate: a motion block holds one kind of request (this one began with Translate)",
      "t.rib:4:1: error: MotionEnd: the motion block begun at t.rib:1:1 has 2 time samples but 1 request",
      "t.rib:5:1: error: MotionEnd: no matching MotionBegin; ignored",
      "t.rib:6:13: error: MotionBegin: time samples must increase",
      "t.rib:10:1: error: Translate: more requests than the 2 time samples of MotionBegin at t.rib:7:1",
      "t.rib:11:1: error: MotionBegin: MotionBegin inside the motion block begun at t.rib:7:1; ignored",
      "t.rib:14:1: error: WorldBegin: not allowed inside MotionBegin/MotionEnd; ignored",
      "t.rib:15:1: error: MotionEnd: the motion block begun at t.rib:13:1 has 2 time samples but 0 requests",
  };
  EXPECT_EQ(run.errors(), expected);
}

}  // namespace
}  // namespace reyes
