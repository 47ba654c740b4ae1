// Points against truth: a disc's coverage of every pixel against the
// analytic disc, per-point width and colour, round on screen under
// perspective.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/render/render_rib.h"

namespace reyes {
namespace {

// One world unit is one pixel; the image centre is the origin.
std::string pixelCamera(int w, int h, const std::string& samples) {
  return "Format " + std::to_string(w) + " " + std::to_string(h) + " 1\nPixelSamples " + samples +
         "\nPixelFilter \"box\" 1 1\nProjection \"orthographic\"\nScreenWindow " + std::to_string(-w / 2) + " " +
         std::to_string(w / 2) + " " + std::to_string(-h / 2) + " " + std::to_string(h / 2) + "\n";
}

FilmImage render(const std::string& rib) {
  DiagnosticSink sink;
  RibRenderResult r = renderRibText(rib, sink);
  EXPECT_TRUE(r.readable);
  EXPECT_EQ(sink.errorCount(), 0) << (sink.all().empty() ? "" : sink.all()[0].format());
  EXPECT_EQ(sink.warningCount(), 0) << (sink.all().empty() ? "" : sink.all()[0].format());
  EXPECT_EQ(r.frames.size(), 1u);
  return r.frames.empty() ? FilmImage{} : r.frames[0].image;
}

double coverage(int px, int py, double cx, double cy, double radius) {
  constexpr int n = 128;
  int inside = 0;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const double x = px + (i + 0.5) / n - cx, y = py + (j + 0.5) / n - cy;
      inside += x * x + y * y < radius * radius;
    }
  return double(inside) / (n * n);
}

TEST(PointsImage, DiscCoverageMatchesTheAnalyticDisc) {
  const int w = 48, h = 48;
  const double cx = 0.37, cy = -0.21, width = 21.5;
  const FilmImage image =
      render(pixelCamera(w, h, "8 8") + "WorldBegin\nSurface \"constant\"\nPoints \"P\" [" + std::to_string(cx) + " " +
             std::to_string(cy) + " 5] \"constantwidth\" [" + std::to_string(width) + "]\nWorldEnd\n");
  ASSERT_EQ(image.rgba.size(), size_t(w * h * 4));
  double sumSquared = 0, total = 0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const double truth = coverage(x, y, cx + w / 2, h / 2 - cy, width / 2);
      const double alpha = image.rgba[size_t(y * w + x) * 4 + 3];
      sumSquared += (alpha - truth) * (alpha - truth);
      total += alpha;
    }
  EXPECT_LT(std::sqrt(sumSquared / (w * h)), 0.01);
  const double area = std::numbers::pi * width * width / 4;
  EXPECT_NEAR(total, area, 0.005 * area);
}

TEST(PointsImage, EachPointHasItsOwnWidthAndColour) {
  const int w = 64, h = 32;
  const FilmImage image = render(pixelCamera(w, h, "4 4") +
                                 "WorldBegin\nSurface \"constant\"\n"
                                 "Points \"P\" [-16 0 5  16 0 5] \"width\" [10 20] \"Cs\" [1 0 0  0 0 1]\nWorldEnd\n");
  ASSERT_EQ(image.rgba.size(), size_t(w * h * 4));
  auto at = [&](int x, int y, int c) { return image.rgba[size_t(y * w + x) * 4 + size_t(c)]; };
  // Centres: raster (16, 16) and (48, 16).
  EXPECT_FLOAT_EQ(at(16, 16, 0), 1);
  EXPECT_FLOAT_EQ(at(16, 16, 2), 0);
  EXPECT_FLOAT_EQ(at(48, 16, 0), 0);
  EXPECT_FLOAT_EQ(at(48, 16, 2), 1);
  double left = 0, right = 0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) (x < 32 ? left : right) += at(x, y, 3);
  EXPECT_NEAR(left, std::numbers::pi * 25, 0.02 * std::numbers::pi * 25);
  EXPECT_NEAR(right, std::numbers::pi * 100, 0.02 * std::numbers::pi * 100);
}

TEST(PointsImage, DiscsFaceTheCameraUnderPerspective) {
  // A point off the axis: its disc is parallel to the image plane, so it
  // projects to a circle of radius (width / 2) / z in screen units.
  const int w = 64, h = 64;
  const double x = 1.5, y = 1, z = 10, width = 2;  // screen window [-1, 1]: 32 pixels per unit at z = 1 ... fov 90
  const FilmImage image = render(
      "Format 64 64 1\nPixelSamples 8 8\nPixelFilter \"box\" 1 1\n"
      "Projection \"perspective\" \"fov\" [90]\nWorldBegin\nSurface \"constant\"\n"
      "Points \"P\" [" +
      std::to_string(x) + " " + std::to_string(y) + " " + std::to_string(z) + "] \"constantwidth\" [" +
      std::to_string(width) + "]\nWorldEnd\n");
  ASSERT_EQ(image.rgba.size(), size_t(w * h * 4));
  // fov 90 on a square frame: screen [-1, 1], 32 pixels per unit.
  const double cx = 32 + 32 * x / z, cy = 32 - 32 * y / z, radius = 32 * (width / 2) / z;
  double sumSquared = 0;
  for (int py = 0; py < h; ++py)
    for (int px = 0; px < w; ++px) {
      const double a = image.rgba[size_t(py * w + px) * 4 + 3] - coverage(px, py, cx, cy, radius);
      sumSquared += a * a;
    }
  EXPECT_LT(std::sqrt(sumSquared / (w * h)), 0.01);
}

TEST(PointsImage, ShadedDiscsFaceTheEyeWhateverTheOrientation) {
  // Lit from the eye: a disc facing away from its light would be black.
  for (const char* orientation : {"outside", "inside"}) {
    const FilmImage image =
        render(pixelCamera(16, 16, "2 2") +
               "WorldBegin\nLightSource \"distantlight\" 1 "
               "\"from\" [0 0 0] \"to\" [0 0 1]\nSurface \"matte\"\nOrientation \"" +
               orientation + "\"\nScale 1 1 -1\nPoints \"P\" [0 0 -5] \"constantwidth\" [12]\nWorldEnd\n");
    ASSERT_EQ(image.rgba.size(), size_t(16 * 16 * 4));
    EXPECT_GT(image.rgba[size_t(8 * 16 + 8) * 4], 0.5f) << orientation;
  }
}

}  // namespace
}  // namespace reyes
