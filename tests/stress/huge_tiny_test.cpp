// Huge and tiny: a scene far from the origin or scaled by many orders of
// magnitude renders as it does at unit size at the origin, and a million
// sub-pixel polygons keep the image's mean coverage.
#include <gtest/gtest.h>

#include <chrono>

#include "tests/stress/stress_util.h"

namespace reyes::stress {
namespace {

// A small scene seen by a perspective camera: a plastic sphere, a matte
// polygon and a bicubic patch under a distant light (whose shading does not
// depend on distances, so a uniformly scaled scene shades the same). `offset` is
// added to the camera's world position and to everything in the world; `scale`
// scales the world about the eye (camera distances scale with it).
std::string scene(double offsetX, double offsetY, double offsetZ, double scale) {
  const std::string s = fmt(scale);
  return "Format 96 72 1\nPixelSamples 3 3\nProjection \"perspective\" \"fov\" [45]\n"
         "Rotate -12 1 0 0\nRotate 7 0 1 0\n"
         "Translate " +
         fmt(-offsetX) + " " + fmt(-offsetY) + " " + fmt(-offsetZ) +
         "\n"
         "WorldBegin\n"
         "Translate " +
         fmt(offsetX) + " " + fmt(offsetY) + " " + fmt(offsetZ) + "\nScale " + s + " " + s + " " + s +
         "\n"
         "LightSource \"distantlight\" 1 \"from\" [1 2 -2] \"to\" [0 0 0] \"intensity\" [1.2]\n"
         "LightSource \"ambientlight\" 2 \"intensity\" [0.1]\n"
         "AttributeBegin Color [0.9 0.4 0.2] Surface \"plastic\" Translate 0.4 -0.1 5 Sphere 1 -1 1 360 "
         "AttributeEnd\n"
         "AttributeBegin Color [0.3 0.8 0.3] Surface \"matte\"\n"
         "Polygon \"P\" [-3 -1.2 3  3 -1.2 3  3 -1.2 9  -3 -1.2 9]\nAttributeEnd\n"
         "AttributeBegin Color [0.3 0.4 0.9] Surface \"plastic\" Translate -1.6 0.2 6\n"
         "Patch \"bicubic\" \"P\" [-1 -1 0  -0.3 -1 0.6  0.3 -1 -0.6  1 -1 0\n"
         "  -1 -0.3 0.5  -0.3 -0.3 1  0.3 -0.3 -1  1 -0.3 0.3\n"
         "  -1 0.3 -0.5  -0.3 0.3 0.2  0.3 0.3 0.8  1 0.3 -0.3\n"
         "  -1 1 0  -0.3 1 -0.4  0.3 1 0.4  1 1 0]\nAttributeEnd\n"
         "WorldEnd\n";
}

// How different two renders may be when their camera-space positions differ
// only by rounding. A sample that falls within a rounding error of a
// micropolygon edge can land on the other side: that moves one pixel by one
// sample's filtered weight (up to about 1/9 here: 3x3 samples, gaussian 2x2).
// Such flips are rare: allow a few pixels to differ by that much, and require
// the image on average to match to 1e-4 (colours are O(1)).
void expectSameImage(const Rendered& a, const Rendered& b, const std::string& what) {
  ASSERT_EQ(a.image.rgba.size(), b.image.rgba.size());
  int differing = 0;
  for (size_t p = 0; p < a.image.rgba.size(); p += 4) {
    double d = 0;
    for (int c = 0; c < 4; ++c) d = std::max(d, double(std::abs(a.image.rgba[p + c] - b.image.rgba[p + c])));
    differing += d > 1e-3;
  }
  EXPECT_LE(differing, 3) << what;
  EXPECT_LT(meanDifference(a.image, b.image), 1e-4) << what;
  EXPECT_LT(maxDifference(a.image, b.image), 0.25) << what;
  EXPECT_EQ(nonFiniteValues(b.image), 0) << what;
}

TEST(StressHugeTiny, SceneAMillionUnitsFromTheOriginMatchesItAtTheOrigin) {
  const Rendered origin = render(scene(0, 0, 0, 1));
  ASSERT_EQ(origin.errors, 0);
  ASSERT_GT(meanAlpha(origin.image), 0.2) << "the scene must fill a good part of the frame";
  // Offsets not representable in float (nor summing exactly in double): the
  // camera-space positions come from cameraFromWorld * worldFromObject composed
  // in double, whose rounding (~1e6 * 2^-52 = 2e-10 units) is far below float
  // resolution at unit distances.
  for (const auto& offset : {std::array<double, 3>{1e6 + 0.337, 0, 0}, std::array<double, 3>{-1e6, 1e6, 1e6 + 0.71},
                             std::array<double, 3>{3e7 + 0.1, -2e7, 0}}) {
    const Rendered far = render(scene(offset[0], offset[1], offset[2], 1));
    ASSERT_EQ(far.errors, 0);
    expectSameImage(origin, far, "offset " + fmt(offset[0]) + " " + fmt(offset[1]) + " " + fmt(offset[2]));
  }
}

TEST(StressHugeTiny, SceneScaledByTenThousandOrOneTenThousandthMatches) {
  const Rendered unit = render(scene(0, 0, 0, 1));
  ASSERT_EQ(unit.errors, 0);
  // A uniform scale about the eye leaves the perspective image unchanged; only
  // rounding differs (1e-4 and 1e4 are not powers of two).
  for (double scale : {1e-4, 1e4, 1e-8, 1e8}) {
    const Rendered scaled = render(scene(0, 0, 0, scale));
    ASSERT_EQ(scaled.errors, 0);
    expectSameImage(unit, scaled, "scale " + fmt(scale));
  }
}

// A checkerboard of n x n cells over a w x w pixel image (orthographic, one
// world unit per pixel) with only the "black" cells present: n^2 / 2 tiny
// constant white quads in one PointsPolygons sharing the grid's vertices. With
// n even exactly half the image is covered, so the true mean alpha is 0.5.
std::string checkerboard(int w, int n) {
  std::string rib = "Format " + std::to_string(w) + " " + std::to_string(w) +
                    " 1\nPixelSamples 4 4\nPixelFilter \"box\" 1 1\nProjection \"orthographic\"\n"
                    "ScreenWindow 0 " +
                    std::to_string(w) + " 0 " + std::to_string(w) +
                    "\nWorldBegin\nSurface \"constant\"\nTranslate 0 0 1\nScale " + fmt(double(w) / n) + " " +
                    fmt(double(w) / n) + " 1\n";
  rib.reserve(size_t(n) * n * 20);
  const int faces = n * n / 2;
  rib += "PointsPolygons [";
  for (int f = 0; f < faces; ++f) rib += "4 ";
  rib += "] [";
  const int stride = n + 1;  // vertices per row
  for (int j = 0; j < n; ++j)
    for (int i = (j & 1); i < n; i += 2) {
      const int v = j * stride + i;
      rib += std::to_string(v) + " " + std::to_string(v + 1) + " " + std::to_string(v + 1 + stride) + " " +
             std::to_string(v + stride) + " ";
    }
  rib += "] \"P\" [";
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) rib += std::to_string(i) + " " + std::to_string(j) + " 0 ";
  rib += "]\nWorldEnd\n";
  return rib;
}

TEST(StressHugeTiny, AMillionSubPixelPolygonsKeepTheMeanCoverage) {
  // 1416^2 / 2 = 1,002,528 quads of 0.09 x 0.09 pixels over 128 x 128 pixels.
  const int w = 128, n = 1416;
  const auto start = std::chrono::steady_clock::now();
  const Rendered r = render(checkerboard(w, n));
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  ASSERT_EQ(r.errors, 0);
  EXPECT_GE(r.stats.primitives, uint64_t(n) * n / 2);
  // 16 stratified samples in each of 16384 pixels: if each sample were an
  // independent coin of p = 0.5 the mean would have a standard deviation of
  // sqrt(0.25 / 262144) = 0.001 (0.2% of 0.5); stratification only lowers it.
  // 1% of truth is five standard deviations: a miss is a coverage bug.
  EXPECT_NEAR(meanAlpha(r.image), 0.5, 0.005);
  EXPECT_EQ(nonFiniteValues(r.image), 0);
  RecordProperty("seconds", std::to_string(seconds));
  std::printf("a million sub-pixel quads: %.2f s (%llu micropolygons)\n", seconds,
              (unsigned long long)r.stats.micropolygons);
}

}  // namespace
}  // namespace reyes::stress
