// Points against truth: a disc's coverage of every pixel against the
// analytic disc, per-point width and colour, round on screen under
// perspective; tiny discs keep their area, and so do moving and defocused
// ones; a request of many points (cut into clusters) draws each as its own.
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <random>
#include <sstream>

#include "core/render/render_rib.h"

namespace reyes {
namespace {

// One world unit is one pixel; the image centre is the origin.
std::string pixelCamera(int w, int h, const std::string& samples) {
  return "Format " + std::to_string(w) + " " + std::to_string(h) + " 1\nPixelSamples " + samples +
         "\nPixelFilter \"box\" 1 1\nProjection \"orthographic\"\nScreenWindow " + std::to_string(-w / 2) + " " +
         std::to_string(w / 2) + " " + std::to_string(-h / 2) + " " + std::to_string(h / 2) + "\n";
}

double alphaSum(const FilmImage& image) {
  double sum = 0;
  for (size_t p = 3; p < image.rgba.size(); p += 4) sum += image.rgba[p];
  return sum;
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

// `count` points of diameter d pixels at random places `spacing` apart (so
// they never overlap), in one Points request: the image's alpha sums to
// their analytic area within four standard deviations of the sampling noise
// (each of a pixel's s^2 strata holds one jittered sample: the variance of
// a disc's estimate is at most its area over s^2).
struct Field {
  std::string points;  // the Points request
  double area = 0, sigma = 0;
  int size = 0;
};
Field field(double d, int count, int samples, double z = 5) {
  const int side = int(std::ceil(std::sqrt(double(count)))), spacing = int(std::ceil(d)) + 4;
  Field f;
  f.size = side * spacing;
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> jitter(-1, 1);
  std::ostringstream p;
  p.precision(9);
  p << "Points \"P\" [";
  for (int k = 0; k < count; ++k)
    p << ((k % side) + 0.5) * spacing - f.size / 2 + jitter(rng) << " " << ((k / side) + 0.5) * spacing - f.size / 2 + jitter(rng)
      << " " << z << " ";
  p << "] \"constantwidth\" [" << d << "]\n";
  f.points = p.str();
  f.area = count * std::numbers::pi * d * d / 4;
  f.sigma = std::sqrt(f.area / (samples * samples));
  return f;
}

TEST(PointsImage, TinyPointsKeepTheirArea) {
  for (const auto& [d, count] : {std::pair{0.1, 4000}, std::pair{0.3, 2000}, std::pair{0.7, 1000},
                                 std::pair{1.4, 600}, std::pair{4.0, 200}}) {
    const Field f = field(d, count, 8);
    const FilmImage image = render(pixelCamera(f.size, f.size, "8 8") + "WorldBegin\nSurface \"constant\"\n" +
                                   f.points + "WorldEnd\n");
    EXPECT_NEAR(alphaSum(image), f.area, 4 * f.sigma) << count << " points " << d << " pixels across";
  }
}

// Each sample sees a moving or defocused disc where its own time and lens
// position put it: the image still holds the disc's area once, spread along
// its path (a streak of 20 pixels) or over its circle of confusion.
TEST(PointsImage, MovingAndDefocusedPointsKeepTheirArea) {
  const Field f = field(3, 36, 8);
  const std::string world = "WorldBegin\nSurface \"constant\"\n";
  const FilmImage moving = render(pixelCamera(f.size + 40, f.size, "8 8") + "Shutter 0 1\n" + world +
                                  "MotionBegin [0 1]\nTranslate -10 0 0\nTranslate 10 0 0\nMotionEnd\n" + f.points +
                                  "WorldEnd\n");
  EXPECT_NEAR(alphaSum(moving), f.area, 4 * f.sigma);
  // Streaked: no pixel is as covered as a still disc's centre (1). A pixel
  // on a row's centre line is crossed by 20 / 7 discs (7 pixels apart), each
  // over it about 3 / 20 of the shutter: 0.43 expected, 0.06 the noise of 64
  // samples, so the most of a few hundred such pixels stays below 0.75.
  float most = 0;
  for (size_t p = 3; p < moving.rgba.size(); p += 4) most = std::max(most, moving.rgba[p]);
  EXPECT_LT(most, 0.75f);
  // Out of focus: perspective, fov 90, the discs at depth z = half the
  // frame's width (one unit is one pixel there), in focus at 2z: the lens
  // (focal length 10, f/1) spreads each over its circle of confusion, a few
  // pixels wide, and it keeps its area.
  const int w = 60;
  const Field g = field(3, 36, 8, w / 2);
  const FilmImage defocused =
      render("Format 60 60 1\nPixelSamples 8 8\nPixelFilter \"box\" 1 1\nProjection \"perspective\" \"fov\" [90]\n"
             "DepthOfField 1 10 60\n" + world + g.points + "WorldEnd\n");
  EXPECT_NEAR(alphaSum(defocused), g.area, 4 * g.sigma);
  most = 0;
  for (size_t p = 3; p < defocused.rgba.size(); p += 4) most = std::max(most, defocused.rgba[p]);
  EXPECT_LT(most, 0.5f);
}

// A still point whose width grows linearly over the shutter (its radius r0
// at open, r1 at close) covers a point at distance d from its centre for the
// fraction of the shutter in which r(t) > d: all of it inside r0, none past
// r1, (r1 - d) / (r1 - r0) between. The same growth by a moving Scale gives
// the same image (orthographic: the depth it also moves does not matter).
TEST(PointsImage, AWidthThatChangesOverTheShutterBlursAsTheRadiusMoves) {
  const int w = 40, h = 40;
  const double r0 = 4, r1 = 12;
  const std::string head = pixelCamera(w, h, "8 8") + "Shutter 0 1\nWorldBegin\nSurface \"constant\"\n";
  const FilmImage grown = render(head + "MotionBegin [0 1]\nPoints \"P\" [0 0 5] \"constantwidth\" [" +
                                 std::to_string(2 * r0) + "]\nPoints \"P\" [0 0 5] \"constantwidth\" [" +
                                 std::to_string(2 * r1) + "]\nMotionEnd\nWorldEnd\n");
  ASSERT_EQ(grown.rgba.size(), size_t(w * h * 4));
  double sumSquared = 0, total = 0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      constexpr int n = 32;
      double truth = 0;
      for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
          const double d = std::hypot(x + (i + 0.5) / n - w / 2, y + (j + 0.5) / n - h / 2);
          truth += std::clamp((r1 - d) / (r1 - r0), 0.0, 1.0);
        }
      truth /= n * n;
      const double alpha = grown.rgba[size_t(y * w + x) * 4 + 3];
      sumSquared += (alpha - truth) * (alpha - truth);
      total += alpha;
    }
  // 64 samples a pixel, each at its own time: about 1/8 of noise in a
  // half-covered pixel, well below it over the ring.
  EXPECT_LT(std::sqrt(sumSquared / (w * h)), 0.02);
  const double area = std::numbers::pi * (r0 * r0 + r0 * r1 + r1 * r1) / 3;  // the mean of pi r(t)^2
  EXPECT_NEAR(total, area, 0.01 * area);
  // A disc kept at its shutter-open width would cover pi r0^2 alone.
  EXPECT_GT(total, 2 * std::numbers::pi * r0 * r0);

  const FilmImage scaled = render(head + "MotionBegin [0 1]\nScale 1 1 1\nScale " + std::to_string(r1 / r0) + " " +
                                  std::to_string(r1 / r0) + " " + std::to_string(r1 / r0) + "\nMotionEnd\nPoints \"P\" [0 0 5] \"constantwidth\" [" +
                                  std::to_string(2 * r0) + "]\nWorldEnd\n");
  ASSERT_EQ(scaled.rgba.size(), grown.rgba.size());
  double difference = 0;
  for (size_t p = 3; p < grown.rgba.size(); p += 4) difference = std::max(difference, double(std::abs(grown.rgba[p] - scaled.rgba[p])));
  EXPECT_LT(difference, 1e-4);
}

// Many points in one request are cut into clusters of nearby points; each
// is drawn as if it were alone: the same image as one Points request per point.
TEST(PointsImage, ManyPointsInOneRequestDrawAsPointsOneByOne) {
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> place(-30, 30), depth(4, 6), width(0.5, 3), colour(0, 1);
  std::ostringstream together, alone;
  together.precision(9);
  alone.precision(9);
  std::ostringstream P, W, C;
  P.precision(9), W.precision(9), C.precision(9);
  for (int k = 0; k < 3000; ++k) {
    const double x = place(rng), y = place(rng), z = depth(rng), w = width(rng);
    const double r = colour(rng), g = colour(rng), b = colour(rng);
    P << x << " " << y << " " << z << " ";
    W << w << " ";
    C << r << " " << g << " " << b << " ";
    alone << "Points \"P\" [" << x << " " << y << " " << z << "] \"width\" [" << w << "] \"Cs\" [" << r << " " << g
          << " " << b << "]\n";
  }
  together << "Points \"P\" [" << P.str() << "] \"width\" [" << W.str() << "] \"Cs\" [" << C.str() << "]\n";
  const std::string head = pixelCamera(64, 64, "4 4") + "WorldBegin\nSurface \"constant\"\n";
  const FilmImage a = render(head + together.str() + "WorldEnd\n");
  const FilmImage b = render(head + alone.str() + "WorldEnd\n");
  ASSERT_EQ(a.rgba.size(), b.rgba.size());
  EXPECT_EQ(a.rgba, b.rgba);
}

// A point is shaded once, at its centre, with no derivatives (RISpec 3.2,
// 5.6): a shader sees u = v = 0.5 and Du, Dv of anything as 0, so this one
// shades (u, v, |Du(s)| + |Dv(t)| + 0.25) over every disc, whatever its size.
TEST(PointsImage, APointIsShadedOnceAtItsCentreWithoutDerivatives) {
  const auto dir = std::filesystem::temp_directory_path() / ("reyes_points_test_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "centre.sl") << "surface centre() {\n  Oi = 1;\n"
                                      "  Ci = color(u, v, abs(Du(s)) + abs(Dv(t)) + abs(Du(xcomp(P))) + 0.25);\n}\n";
  const FilmImage image = render(pixelCamera(32, 32, "2 2") + "Option \"searchpath\" \"shader\" [\"" + dir.string() +
                                 ":@\"]\nWorldBegin\nSurface \"centre\"\n"
                                 "Points \"P\" [-8 0 5  8 0 5  0 8 5] \"width\" [12 12 6] \"s\" [0 1 0.5]\nWorldEnd\n");
  std::filesystem::remove_all(dir);
  ASSERT_EQ(image.rgba.size(), size_t(32 * 32 * 4));
  for (const auto& [x, y] : {std::pair{8, 16}, std::pair{24, 16}, std::pair{16, 8}, std::pair{10, 14}}) {
    const float* px = &image.rgba[size_t(y * 32 + x) * 4];
    EXPECT_FLOAT_EQ(px[3], 1.0f) << x << "," << y;
    EXPECT_FLOAT_EQ(px[0], 0.5f) << x << "," << y;
    EXPECT_FLOAT_EQ(px[1], 0.5f) << x << "," << y;
    EXPECT_FLOAT_EQ(px[2], 0.25f) << x << "," << y;
  }
}

}  // namespace
}  // namespace reyes
