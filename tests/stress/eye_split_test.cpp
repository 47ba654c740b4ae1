// Eye splits: primitives that pass behind the camera, surround it, or cross the
// near plane. The visible parts render without holes, the split tree stays
// bounded, and what is dropped at the eye-split limit is counted and reported.
#include <gtest/gtest.h>

#include "tests/stress/stress_util.h"

namespace reyes::stress {
namespace {

// A perspective camera at the origin looking down +z, fov 60 on the shorter (y)
// side. A box filter of one pixel keeps each pixel's alpha its own coverage, so
// an analytic silhouette predicts it exactly away from edges.
std::string camera(int w, int h, const std::string& extra = "") {
  return "Format " + std::to_string(w) + " " + std::to_string(h) +
         " 1\nPixelSamples 2 2\nPixelFilter \"box\" 1 1\n"
         "Projection \"perspective\" \"fov\" [60]\n" +
         extra;
}

// Upper bound on eye splits. Each piece may be eye-split only while fewer than
// `limit` of its ancestors were, so the eye splits of one primitive form a
// binary tree of depth <= limit: at most 2^limit - 1 nodes. Pieces off screen
// are dropped on the way, so real counts are far lower; the bound proves that
// the splitting terminates.
uint64_t eyeSplitBound(int limit, uint64_t primitives) { return ((uint64_t(1) << limit) - 1) * primitives; }

// A ground plane y = -height from z = -1000 (behind the camera) to z = 1000.
// Its horizon is the image's middle row: with the far edge at z = 1000 the
// covered region starts height/1000 * cot(30 deg) * h/2 pixels below it (< 0.06
// pixel here), so rows from h/2 + 1 down are fully covered and rows above h/2
// are empty; row h/2 is the one-pixel margin.
void expectGroundPlane(double height) {
  const int w = 96, h = 64;
  const std::string y = fmt(-height);
  const std::string rib = camera(w, h) +
                          "WorldBegin\nSurface \"constant\"\n"
                          "Patch \"bilinear\" \"P\" [-1000 " +
                          y + " -1000  1000 " + y + " -1000  -1000 " + y + " 1000  1000 " + y +
                          " 1000]\n"
                          "WorldEnd\n";
  const Rendered r = render(rib);
  ASSERT_EQ(r.errors, 0);
  int holes = 0, spill = 0;
  for (int py = 0; py < h; ++py)
    for (int px = 0; px < w; ++px) {
      if (py >= h / 2 + 1 && r.alpha(px, py) < 1 - 1e-6f) ++holes;
      if (py < h / 2 && r.alpha(px, py) != 0) ++spill;
    }
  EXPECT_EQ(holes, 0) << "height " << height;
  EXPECT_EQ(spill, 0) << "height " << height;
  EXPECT_EQ(nonFiniteValues(r.image), 0);
  EXPECT_GT(r.stats.eyeSplits, 0u) << "the plane spans the eye plane: it must be eye-split";
  EXPECT_LE(r.stats.eyeSplits, eyeSplitBound(10, 1));
  // A drop is always reported, once.
  EXPECT_EQ(r.count("eye-split limit"), r.stats.eyeSplitDropped > 0 ? 1 : 0);
}

TEST(StressEyeSplit, GroundPlaneUnderAndBehindTheCamera) { expectGroundPlane(1.0); }

// The plane a millimetre below the eye: it meets the eye plane at a grazing
// angle and its visible part comes within 2 mm of the eye.
TEST(StressEyeSplit, GroundPlaneGrazingTheEye) { expectGroundPlane(1e-3); }

// Camera inside a sphere (off centre): every pixel sees the inside.
TEST(StressEyeSplit, CameraInsideASphereSeesItsInsideEverywhere) {
  const int w = 80, h = 60;
  for (const char* world : {"Translate 0 0 0 Sphere 3 -3 3 360\n", "Translate -1.2 0.7 2.1 Sphere 3 -3 3 360\n",
                            "Translate 0.3 -0.2 -2.5 Rotate 70 1 0 0 Sphere 3 -3 3 360\n",
                            "Rotate 70 0 1 0 Sphere 3 -3 3 360\n", "Rotate 90 1 0 0 Sphere 3 -3 3 360\n"}) {
    const Rendered r = render(camera(w, h) + "WorldBegin\nSurface \"matte\"\n" + world + "WorldEnd\n");
    ASSERT_EQ(r.errors, 0);
    int holes = 0;
    for (int py = 0; py < h; ++py)
      for (int px = 0; px < w; ++px) holes += r.alpha(px, py) < 1 - 1e-6f;
    EXPECT_EQ(holes, 0) << world;
    EXPECT_EQ(nonFiniteValues(r.image), 0);
    EXPECT_LE(r.stats.eyeSplits, eyeSplitBound(10, 1)) << world;
    EXPECT_EQ(r.stats.eyeSplitDropped > 0, r.count("eye-split limit") == 1) << world;
    // A guard against the split tree exploding: the worst of these (the poles
    // on the eye plane, Rotate 90) measured 67,857 splits; unchecked doubling
    // down to the split-depth limit would be ~2^48.
    EXPECT_LT(r.stats.split, 200000u) << world;
  }
}

// A plane z = near + slope * x crosses the near plane (Clipping 0.5) along the
// vertical line x = 0, which projects to the image's middle column: the half
// with x > 0 is beyond the near plane and visible, the other half is clipped.
// With slope 1 the plane cuts the near plane at 45 degrees; with slope 0.01 it
// lies almost in it (grazing), the hardest case to split clear of the plane.
// Micropolygons with a vertex in front of the near plane are dropped whole, so
// the clipped edge may recede by up to a micropolygon (< 1 pixel at shading rate
// 1): one column of margin.
TEST(StressEyeSplit, PlanesCrossingTheNearPlaneAtGrazingAngles) {
  const int w = 64, h = 64;
  for (double slope : {1.0, 0.01}) {
    auto z = [&](double x) { return fmt(0.5 + slope * x); };
    const double x0 = -10, x1 = slope >= 1 ? 1000 : 50;
    const std::string rib = camera(w, h, "Clipping 0.5 10000\nProjection \"perspective\" \"fov\" [90]\n") +
                            "WorldBegin\nSurface \"constant\"\nPatch \"bilinear\" \"P\" [" + fmt(x0) + " -1e4 " +
                            z(x0) + "  " + fmt(x1) + " -1e4 " + z(x1) + "  " + fmt(x0) + " 1e4 " + z(x0) + "  " +
                            fmt(x1) + " 1e4 " + z(x1) + "]\nWorldEnd\n";
    const Rendered r = render(rib);
    ASSERT_EQ(r.errors, 0);
    // The plane's right end projects to x/z = 1000/1000.5 (slope 1) of the half
    // width: the last column is 99.9% covered. Use columns up to w - 2.
    int holes = 0, spill = 0;
    for (int py = 0; py < h; ++py)
      for (int px = 0; px < w; ++px) {
        if (px >= w / 2 + 1 && px <= w - 2 && r.alpha(px, py) < 1 - 1e-6f) ++holes;
        if (px < w / 2 - 1 && r.alpha(px, py) != 0) ++spill;
      }
    EXPECT_EQ(holes, 0) << "slope " << slope;
    EXPECT_EQ(spill, 0) << "slope " << slope;
    EXPECT_EQ(nonFiniteValues(r.image), 0);
    EXPECT_GT(r.stats.eyeSplits, 0u);
    EXPECT_LE(r.stats.eyeSplits, eyeSplitBound(10, 1));
    EXPECT_EQ(r.count("eye-split limit"), r.stats.eyeSplitDropped > 0 ? 1 : 0);
  }
}

// A sphere around the eye whose poles lie on the eye plane (Rotate 90) cannot
// be split clear of it: at the limit, what could not be diced is counted and
// warned about once, nothing may be eye-split more than the limit allows, and
// the run ends (1.2 s at limit 10, 4.5 s at limit 3 on 2 cores: the pieces at
// the limit are still split normally until they are small or at the depth
// limit). The ground plane beside it is split clear of the eye plane.
TEST(StressEyeSplit, ReachingTheLimitIsBoundedAndReported) {
  for (int limit : {3, 10}) {
    const std::string rib = camera(64, 48, "Option \"limits\" \"eyesplits\" [" + std::to_string(limit) + "]\n") +
                            "WorldBegin\nSurface \"constant\"\n"
                            "Patch \"bilinear\" \"P\" [-1000 -1e-3 -1000  1000 -1e-3 -1000  -1000 -1e-3 1000  "
                            "1000 -1e-3 1000]\n"
                            "Rotate 90 1 0 0 Sphere 2 -2 2 360\n"
                            "WorldEnd\n";
    const Rendered r = render(rib);
    ASSERT_EQ(r.errors, 0);
    EXPECT_LE(r.stats.eyeSplits, eyeSplitBound(limit, 2)) << "limit " << limit;
    EXPECT_GT(r.stats.eyeSplitDropped, 0u) << "limit " << limit << ": the primitives around the eye cannot all be "
                                              "split clear of it";
    EXPECT_EQ(r.count("eye-split limit"), 1) << "limit " << limit;
    EXPECT_EQ(nonFiniteValues(r.image), 0);
  }
}

}  // namespace
}  // namespace reyes::stress
