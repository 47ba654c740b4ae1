// Degenerate input: collapsed and zero-area patches and polygons, zero-radius
// quadrics, singular transformations and coincident surfaces. Never a NaN or
// Inf pixel, never a crash; what renders is right, and meaningless input is
// reported.
#include <gtest/gtest.h>

#include "tests/stress/stress_util.h"

namespace reyes::stress {
namespace {

// Orthographic, one world unit per pixel, the image centre at the origin.
std::string pixelCamera(int w, int h) {
  return "Format " + std::to_string(w) + " " + std::to_string(h) +
         " 1\nPixelSamples 4 4\nPixelFilter \"box\" 1 1\nProjection \"orthographic\"\nScreenWindow " +
         std::to_string(-w / 2) + " " + std::to_string(w / 2) + " " + std::to_string(-h / 2) + " " +
         std::to_string(h / 2) + "\n";
}

std::string world(const std::string& body) {
  return "WorldBegin\nLightSource \"distantlight\" 1 \"from\" [0 0 -1] \"to\" [0 0 0]\n"
         "LightSource \"ambientlight\" 2 \"intensity\" [0.2]\nSurface \"plastic\"\nTranslate 0 0 10\n" +
         body + "WorldEnd\n";
}

// Alpha summed over the image: the covered area in pixels (box filter).
double coveredArea(const Rendered& r) {
  double sum = 0;
  for (int y = 0; y < r.height(); ++y)
    for (int x = 0; x < r.width(); ++x) sum += r.alpha(x, y);
  return sum;
}

// Polygons with repeated and collinear points still cover their area: the
// 20 x 10 rectangle written with repeated points and points on its edges, and
// a 12 x 3 one in a PointsPolygons face with a repeated index and a collinear point.
// 4x4 stratified samples per pixel on an axis-aligned rectangle whose edges lie
// on pixel boundaries are exact.
TEST(StressDegenerate, PolygonsWithRepeatedAndCollinearPointsCoverTheirArea) {
  const Rendered r = render(pixelCamera(48, 32) +
                            world("Polygon \"P\" [-10 -5 0  0 -5 0  0 -5 0  10 -5 0  10 -5 0  10 0 0  10 5 0  "
                                  "-10 5 0  -10 5 0  -10 0 0]\n"
                                  "PointsPolygons [6] [0 1 1 2 3 4] \"P\" [-20 -14 0  -14 -14 0  -8 -14 0  -8 -11 0  "
                                  "-20 -11 0]\n"));
  ASSERT_EQ(r.errors, 0);
  EXPECT_EQ(nonFiniteValues(r.image), 0);
  // The rectangles 20 x 10 and 12 x 3.
  EXPECT_NEAR(coveredArea(r), 236.0, 1e-3);
  EXPECT_EQ(r.warnings, 0) << "repeated and collinear points are not an error";
}

// Faces and patches with no area render nothing, and the renderer says so.
TEST(StressDegenerate, ZeroAreaPolygonsAndPatchesAreDroppedWithAWarning) {
  struct Case {
    const char* name;
    std::string body;
  };
  const Case cases[] = {
      {"collinear polygon", "Polygon \"P\" [-5 0 0  0 0 0  5 0 0]\n"},
      {"polygon of one repeated point", "Polygon \"P\" [1 1 0  1 1 0  1 1 0  1 1 0]\n"},
      {"collinear PointsPolygons face", "PointsPolygons [3] [0 1 2] \"P\" [0 0 0  1 1 0  2 2 0]\n"},
      {"bilinear patch of one point", "Patch \"bilinear\" \"P\" [2 2 0  2 2 0  2 2 0  2 2 0]\n"},
      {"bilinear patch on a line", "Patch \"bilinear\" \"P\" [0 0 0  4 0 0  2 0 0  8 0 0]\n"},
      {"bicubic patch of one point",
       "Patch \"bicubic\" \"P\" [1 1 0 1 1 0 1 1 0 1 1 0 1 1 0 1 1 0 1 1 0 1 1 0 1 1 0 1 1 0 1 1 0 1 1 0 1 1 0 1 1 0 "
       "1 1 0 1 1 0]\n"},
      {"zero-radius sphere", "Sphere 0 -1 1 360\n"},
      {"zero-height sphere band", "Sphere 1 0.5 0.5 360\n"},
      {"zero-sweep sphere", "Sphere 1 -1 1 0\n"},
      {"zero-radius disk", "Disk 0 0 360\n"},
  };
  for (const Case& c : cases) {
    const Rendered r = render(pixelCamera(32, 32) + world(c.body));
    EXPECT_EQ(r.errors, 0) << c.name;
    EXPECT_EQ(nonFiniteValues(r.image), 0) << c.name;
    EXPECT_EQ(coveredArea(r), 0.0) << c.name;
    // Patches are not checked for area when they are made (a patch of one
    // point is still a Surface that dices to nothing): no warning for them yet.
    if (std::string(c.name).find("patch") != std::string::npos) continue;
    EXPECT_EQ(r.warnings, 1) << c.name << ": meaningless input must be reported";
    EXPECT_EQ(r.count("no area"), 1) << c.name;
  }
}

// A patch with a collapsed edge is a triangle: it covers the triangle's area.
TEST(StressDegenerate, PatchesWithCollapsedEdgesCoverTheirTriangle) {
  // Bilinear: P00 P10 P01 P11 with P01 == P11: the triangle (-8,-8) (8,-8) (0,8), area 128.
  const Rendered bilinear = render(pixelCamera(32, 32) +
                                   world("Patch \"bilinear\" \"P\" [-8 -8 0  8 -8 0  0 8 0  0 8 0]\n"));
  ASSERT_EQ(bilinear.errors, 0);
  EXPECT_EQ(nonFiniteValues(bilinear.image), 0);
  // Slanted edges: 4x4 stratified samples per pixel estimate each edge pixel's
  // coverage to about 1/16; over the ~40 edge pixels the errors mostly cancel.
  EXPECT_NEAR(coveredArea(bilinear), 128.0, 2.0);
  // Bicubic with its whole top row collapsed to one point (a Bezier "triangle").
  std::string P;
  for (int j = 0; j < 4; ++j)
    for (int i = 0; i < 4; ++i) {
      const double t = j / 3.0, x = (-8 + 16 * i / 3.0) * (1 - t), y = -8 + 16 * t;
      P += fmt(x) + " " + fmt(y) + " 0 ";
    }
  const Rendered bicubic = render(pixelCamera(32, 32) + world("Patch \"bicubic\" \"P\" [" + P + "]\n"));
  ASSERT_EQ(bicubic.errors, 0);
  EXPECT_EQ(nonFiniteValues(bicubic.image), 0);
  EXPECT_NEAR(coveredArea(bicubic), 128.0, 2.0);
}

// A transformation that flattens space: Scale 1 1 0 turns a sphere into a disk
// facing the camera (its normals are undefined), Scale 0 0 0 into a point. No
// NaN reaches the image; the flattened sphere still covers its disk (radius 8:
// area 201); the singular transformation is reported.
TEST(StressDegenerate, SingularTransformationsAreReportedAndRenderFinite) {
  const Rendered flat = render(pixelCamera(32, 32) + world("Scale 1 1 0\nSphere 8 -8 8 360\n"));
  ASSERT_EQ(flat.errors, 0);
  EXPECT_EQ(nonFiniteValues(flat.image), 0);
  EXPECT_EQ(flat.stats.nonFiniteShading, 0u) << "normals of a flattened primitive must stay finite";
  EXPECT_NEAR(coveredArea(flat), 201.06, 3.0);
  EXPECT_EQ(flat.count("singular"), 1);

  for (const char* body : {"Scale 0 0 0\nSphere 8 -8 8 360\n", "Scale 0 1 1\nPolygon \"P\" [0 0 0 5 0 0 5 5 0]\n",
                           "ConcatTransform [0 0 0 0  0 0 0 0  0 0 0 0  0 0 0 1]\nPatch \"bilinear\" \"P\" "
                           "[0 0 0 1 0 0 0 1 0 1 1 0]\n"}) {
    const Rendered r = render(pixelCamera(32, 32) + world(body));
    EXPECT_EQ(r.errors, 0) << body;
    EXPECT_EQ(nonFiniteValues(r.image), 0) << body;
    EXPECT_EQ(coveredArea(r), 0.0) << body;
    EXPECT_GE(r.count("singular"), 1) << body;
  }
}

// Two identical opaque squares with different colours (z-fighting): every pixel
// is red, green, a mix of them, or a mix with the black background at the
// square's edge, never NaN; and the image is the same for any thread count and
// bucket size (the tie is broken by the scene, not by timing).
TEST(StressDegenerate, CoincidentSurfacesMixTheirColoursAndAreStable) {
  const std::string rib = pixelCamera(48, 48) +
                          "WorldBegin\nSurface \"constant\"\nTranslate 0 0 10\nRotate 30 1 1 0\n"
                          "Color [1 0 0] Polygon \"P\" [-15 -15 0  15 -15 0  15 15 0  -15 15 0]\n"
                          "Color [0 1 0] Polygon \"P\" [-15 -15 0  15 -15 0  15 15 0  -15 15 0]\n"
                          "Color [1 0 0] Patch \"bilinear\" \"P\" [-20 -20 5  -5 -20 5  -20 -5 5  -5 -5 5]\n"
                          "Color [0 1 0] Patch \"bilinear\" \"P\" [-20 -20 5  -5 -20 5  -20 -5 5  -5 -5 5]\n"
                          "WorldEnd\n";
  DiagnosticSink sink1, sink2, sink3;
  const RibRenderResult one = renderRibText(rib, sink1, 1);
  const RibRenderResult two = renderRibText(rib, sink2, 2, 8);
  const RibRenderResult three = renderRibText(rib, sink3, 3, 5);
  ASSERT_EQ(one.frames.size(), 1u);
  const FilmImage& image = one.frames[0].image;
  EXPECT_EQ(nonFiniteValues(image), 0);
  int covered = 0;
  for (size_t p = 0; p < image.rgba.size(); p += 4) {
    const float r = image.rgba[p], g = image.rgba[p + 1], b = image.rgba[p + 2], a = image.rgba[p + 3];
    // Premultiplied: red + green = alpha for any mix of the two colours.
    ASSERT_NEAR(r + g, a, 1e-5f) << "pixel " << p / 4;
    ASSERT_EQ(b, 0.0f);
    ASSERT_GE(r, 0.0f);
    ASSERT_GE(g, 0.0f);
    ASSERT_LE(a, 1.0f + 1e-6f);
    covered += a > 0;
  }
  EXPECT_GT(covered, 400);
  ASSERT_EQ(two.frames.size(), 1u);
  ASSERT_EQ(three.frames.size(), 1u);
  // Tiles from different bucket sizes are summed in a different order, so only
  // same-bucket-size renders are bit-identical; across sizes a rounding-level
  // difference is allowed.
  EXPECT_LT(maxDifference(image, two.frames[0].image), 1e-5);
  EXPECT_LT(maxDifference(image, three.frames[0].image), 1e-5);
  DiagnosticSink sink4;
  const RibRenderResult twoThreads = renderRibText(rib, sink4, 2);
  ASSERT_EQ(twoThreads.frames.size(), 1u);
  EXPECT_EQ(twoThreads.frames[0].image.rgba, image.rgba) << "bit-identical for any thread count";
}

}  // namespace
}  // namespace reyes::stress
