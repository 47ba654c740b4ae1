// NuPatch and Geometry "teapot" rendered: a rational NuPatch disk covers
// pi r^2, a rational NuPatch sphere seen close up at mixed dicing rates
// leaves no pinhole, and Geometry "teapot" draws the Aqsis teapot scene's
// 32 NuPatches (Newell's data, 49.2 times as large, but for two points).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <regex>
#include <sstream>

#include "core/render/render_rib.h"

namespace reyes {
namespace {

FilmImage render(const std::string& rib, bool quiet = true) {
  DiagnosticSink sink;
  RibRenderResult r = renderRibText(rib, sink, 2);
  EXPECT_TRUE(r.readable);
  EXPECT_EQ(sink.errorCount(), 0) << (sink.all().empty() ? "" : sink.all()[0].format());
  if (quiet) EXPECT_EQ(sink.warningCount(), 0) << (sink.all().empty() ? "" : sink.all()[0].format());
  EXPECT_EQ(r.frames.size(), 1u);
  return r.frames.empty() ? FilmImage{} : r.frames[0].image;
}

float alpha(const FilmImage& im, int x, int y) { return im.rgba[(size_t(y) * size_t(im.crop.width()) + size_t(x)) * 4 + 3]; }

const double kHalf = std::sqrt(0.5);
// The nine homogeneous points of the rational quadratic unit circle, knots below.
const double kCircle[9][3] = {{1, 0, 1}, {1, 1, kHalf}, {0, 1, 1}, {-1, 1, kHalf}, {-1, 0, 1},
                              {-1, -1, kHalf}, {0, -1, 1}, {1, -1, kHalf}, {1, 0, 1}};
const char* kCircleKnots = "[0 0 0 0.25 0.25 0.5 0.5 0.75 0.75 1 1 1]";

std::string hpoint(double x, double y, double z, double w) {
  std::ostringstream s;
  s.precision(17);
  s << x * w << " " << y * w << " " << z * w << " " << w << "  ";
  return s.str();
}

TEST(NuPatchImage, ARationalDiskCoversPiRSquared) {
  const int w = 64, h = 64;
  const double radius = 23.7;  // pixels: one world unit is one pixel
  std::string pw;
  for (double r : {0.0, radius})
    for (const auto& c : kCircle) pw += hpoint(r * c[0], r * c[1], 0, c[2]);
  const FilmImage im = render("Format 64 64 1\nPixelSamples 8 8\nPixelFilter \"box\" 1 1\nProjection \"orthographic\"\n"
                              "ScreenWindow -32 32 -32 32\nWorldBegin\nSurface \"constant\"\nTranslate 0.3 -0.2 5\n"
                              "NuPatch 9 3 " + std::string(kCircleKnots) + " 0 1 2 2 [0 0 1 1] 0 1 \"Pw\" [" + pw +
                              "]\nWorldEnd\n");
  double total = 0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) total += alpha(im, x, y);
  // 64 stratified samples a pixel along a 150-pixel rim: the sum is within
  // a fraction of a pixel; 0.3% of the area is about 5 pixels.
  const double area = std::numbers::pi * radius * radius;
  EXPECT_NEAR(total, area, 0.003 * area);
}

// Pixels with alpha below 1 whose 8 neighbours are all covered.
int pinholes(const FilmImage& im, std::string* where) {
  const int w = im.crop.width(), h = im.crop.height();
  auto full = [&](int x, int y) { return alpha(im, x, y) >= 1 - 1e-6f; };
  int count = 0;
  for (int y = 1; y + 1 < h; ++y)
    for (int x = 1; x + 1 < w; ++x) {
      if (full(x, y)) continue;
      bool ring = true;
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) ring = ring && ((dx == 0 && dy == 0) || full(x + dx, y + dy));
      if (ring && count++ < 8) *where += " (" + std::to_string(x) + "," + std::to_string(y) + ")";
    }
  return count;
}

// The rational sphere: the circle in u swept by a rational semicircle in v
// (knots [0 0 0 .5 .5 1 1 1]), 4 x 2 spans of very different sizes on screen
// from close up.
TEST(NuPatchImage, ARationalSphereSeenCloseUpHasNoPinholes) {
  const double meridian[5][3] = {{0, -1, 1}, {1, -1, kHalf}, {1, 0, 1}, {1, 1, kHalf}, {0, 1, 1}};  // (r, z, w)
  std::string pw;
  for (const auto& m : meridian)
    for (const auto& c : kCircle) pw += hpoint(m[0] * c[0], m[0] * c[1], m[1], m[2] * c[2]);
  const std::string sphere = "NuPatch 9 3 " + std::string(kCircleKnots) + " 0 1 5 3 [0 0 0 0.5 0.5 1 1 1] 0 1 \"Pw\" [" +
                             pw + "]\n";
  for (const auto& [distance, turn, rate] : {std::tuple{1.3, "Rotate 30 1 0 0", "1"}, std::tuple{1.15, "Rotate 75 1 1 0", "4"},
                                             std::tuple{3.0, "Rotate -40 0 1 1", "0.5"}}) {
    const FilmImage im = render(std::string("Format 120 120 1\nPixelSamples 3 3\nShadingRate ") + rate +
                                "\nProjection \"perspective\" \"fov\" [90]\nTranslate 0 0 " + std::to_string(distance) +
                                "\nWorldBegin\nSides 1\n" + turn + "\nSurface \"constant\"\n" + sphere + "WorldEnd\n");
    std::string where;
    EXPECT_EQ(pinholes(im, &where), 0) << "from " << distance << ", " << turn << ":" << where;
    double covered = 0;
    for (size_t k = 3; k < im.rgba.size(); k += 4) covered += im.rgba[k];
    EXPECT_GT(covered, 1000) << "the sphere is in view";
  }
}

TEST(NuPatchImage, TheTeapotIsTheAqsisTeapotsNewellData) {
  const std::string path = std::string(NETREYES_SHARED_SCENES) + "/aqsis/librib2/tests/teapot.rib";
  std::ifstream file(path);
  if (!file) GTEST_SKIP() << "shared scene missing: " << path;
  std::stringstream text;
  text << file.rdbuf();
  // Smaller and antialiased; the file's Display goes nowhere (renderRibText keeps the frames).
  std::string scene = std::regex_replace(text.str(), std::regex("Format 320 240 1"), "Format 160 120 1");
  scene = std::regex_replace(scene, std::regex("PixelSamples 1 1"), "PixelSamples 4 4");
  // That teapot is 3ds Max's ("Teekanne01"), which moves two points of each
  // lower handle patch: (-2.65, 0.9375) and (-2.5, 1.125) (x, z) where
  // Newell's data has (-2.65, 0.7875) and (-2.5, 0.975). Put Newell's back.
  const double scale = 49.2042;
  std::string fixed;
  {
    std::istringstream lines(scene);
    std::string line;
    const std::regex pw(R"("Pw" \[([^\]]*)\])");
    while (std::getline(lines, line)) {
      std::smatch m;
      if (line.rfind("NuPatch", 0) == 0 && std::regex_search(line, m, pw)) {
        std::istringstream numbers(m[1].str());
        std::vector<double> v;
        for (double x; numbers >> x;) v.push_back(x);
        for (size_t k = 0; k + 3 < v.size(); k += 4) {
          const double x = v[k] / scale, z = v[k + 2] / scale;
          if (std::abs(x + 2.65) < 1e-3 && std::abs(z - 0.9375) < 1e-3) v[k + 2] = 0.7875 * scale;
          if (std::abs(x + 2.5) < 1e-3 && std::abs(z - 1.125) < 1e-3) v[k + 2] = 0.975 * scale;
        }
        std::ostringstream out;
        out.precision(9);
        for (double x : v) out << x << " ";
        line = m.prefix().str() + "\"Pw\" [" + out.str() + "]" + m.suffix().str();
      }
      fixed += line + "\n";
    }
  }
  const FilmImage nurbs = render(fixed, false);
  // The 32 NuPatch lines, one per patch, become one Geometry "teapot".
  std::istringstream in(scene);
  std::string line, replaced;
  int patches = 0;
  while (std::getline(in, line)) {
    if (line.rfind("NuPatch", 0) == 0) {
      if (patches++ == 0) replaced += "Scale 49.2042 49.2042 49.2042\nGeometry \"teapot\"\n";  // 68.8859 / 1.4
      continue;
    }
    replaced += line + "\n";
  }
  ASSERT_EQ(patches, 32);
  const FilmImage newell = render(replaced, false);
  ASSERT_EQ(nurbs.rgba.size(), newell.rgba.size());
  double colourDiff = 0, colourSum = 0, alphaDiff = 0, coverage = 0, worstAlpha = 0;
  for (size_t k = 0; k < nurbs.rgba.size(); ++k) {
    const double d = std::abs(nurbs.rgba[k] - newell.rgba[k]);
    if (k % 4 == 3) {
      alphaDiff += d;
      worstAlpha = std::max(worstAlpha, d);
      coverage += nurbs.rgba[k];
    } else {
      colourDiff += d;
      colourSum += nurbs.rgba[k];
    }
  }
  EXPECT_GT(coverage, 0.1 * 160 * 120) << "the teapot is in view";
  // The same surfaces, diced along other parameter directions: the
  // coverage differs only at the silhouette, where the two polylines lie
  // within 1/32 pixel of the surface, so a few of a pixel's 16 samples at
  // most (a wrong control point would uncover whole pixels); the colour
  // (each micropolygon shaded flat) by the shading difference of the two
  // dicings.
  EXPECT_LE(worstAlpha, 4.0 / 16);
  EXPECT_LT(alphaDiff, 0.005 * coverage);
  EXPECT_LT(colourDiff, 0.01 * colourSum);
}

}  // namespace
}  // namespace reyes
