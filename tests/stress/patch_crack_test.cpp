// Patch cracks: surfaces made of many bicubic patches, seen so that adjacent
// patches dice at different rates (perspective, close up, patches of very
// different sizes). One-sided surfaces let a crack show the background, so a
// pinhole is a pixel with alpha below 1 inside the silhouette.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <numbers>
#include <regex>
#include <sstream>

#include "tests/stress/stress_util.h"

namespace reyes::stress {
namespace {

// For looking at a failure: NETREYES_STRESS_DUMP=dir writes name.ppm there.
void dumpIfAsked(const Rendered& r, const std::string& name) {
  const char* dir = std::getenv("NETREYES_STRESS_DUMP");
  if (!dir) return;
  std::ofstream out(std::string(dir) + "/" + name + ".ppm", std::ios::binary);
  out << "P6\n" << r.width() << " " << r.height() << "\n255\n";
  for (int y = 0; y < r.height(); ++y)
    for (int x = 0; x < r.width(); ++x)
      for (int c = 0; c < 3; ++c) {
        // Alpha in red where it is not 1 makes holes stand out.
        const float v = c == 0 && r.alpha(x, y) < 1 ? 1 - r.alpha(x, y) : r.channel(x, y, c);
        out.put(char(std::clamp(int(v * 255 + 0.5f), 0, 255)));
      }
}

// The pixels where alpha < 1 although every one of the 8 neighbours is fully
// covered (an isolated pinhole); with `across`, also those where both
// neighbours across it in some direction are (a crack one pixel wide, but also
// a pixel in a concave corner of the silhouette).
int pinholes(const Rendered& r, bool across, std::string* where) {
  auto full = [&](int x, int y) { return r.alpha(x, y) >= 1 - 1e-6f; };
  int count = 0;
  for (int y = 1; y + 1 < r.height(); ++y)
    for (int x = 1; x + 1 < r.width(); ++x) {
      if (full(x, y)) continue;
      bool ring = true;
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) ring = ring && (dx == 0 && dy == 0 ? true : full(x + dx, y + dy));
      const bool crack = across && ((full(x - 1, y) && full(x + 1, y)) || (full(x, y - 1) && full(x, y + 1)) ||
                          (full(x - 1, y - 1) && full(x + 1, y + 1)) || (full(x - 1, y + 1) && full(x + 1, y - 1)));
      if (ring || crack) {
        if (count < 8 && where) *where += " (" + std::to_string(x) + "," + std::to_string(y) + ": alpha " + std::to_string(r.alpha(x, y)) + ")";
        ++count;
      }
    }
  return count;
}

// A unit sphere from bicubic Bezier patches: a surface of revolution whose
// profile (a meridian quarter-arc) and sweep (parallels) are each cut at the
// given angles, every arc approximated by the standard cubic (handles at
// 4/3 tan(a/4) of the radius; radial error below 3e-4 for arcs up to 90
// degrees, so below 6e-4 for the product). Adjacent patches share their
// boundary control points exactly.
std::string bezierSphere(const std::vector<double>& thetaCuts, const std::vector<double>& phiCuts) {
  auto arc = [](double a0, double a1, double out[4][2]) {  // (cos, sin) control points of an arc
    const double k = 4.0 / 3.0 * std::tan((a1 - a0) / 4);
    const double c0 = std::cos(a0), s0 = std::sin(a0), c1 = std::cos(a1), s1 = std::sin(a1);
    const double p[4][2] = {{c0, s0}, {c0 - k * s0, s0 + k * c0}, {c1 + k * s1, s1 - k * c1}, {c1, s1}};
    for (int i = 0; i < 4; ++i) out[i][0] = p[i][0], out[i][1] = p[i][1];
  };
  std::string rib;
  for (size_t j = 0; j + 1 < phiCuts.size(); ++j) {
    double profile[4][2];  // (radius, z) = (cos phi, sin phi)
    arc(phiCuts[j], phiCuts[j + 1], profile);
    for (size_t i = 0; i + 1 < thetaCuts.size(); ++i) {
      double sweep[4][2];
      arc(thetaCuts[i], thetaCuts[i + 1], sweep);
      rib += "Patch \"bicubic\" \"P\" [";
      for (int b = 0; b < 4; ++b)
        for (int a = 0; a < 4; ++a)
          rib += fmt(profile[b][0] * sweep[a][0]) + " " + fmt(profile[b][0] * sweep[a][1]) + " " +
                 fmt(profile[b][1]) + " ";
      rib += "]\n";
    }
  }
  return rib;
}

std::vector<double> degrees(std::initializer_list<double> list) {
  std::vector<double> out;
  for (double d : list) out.push_back(d * std::numbers::pi / 180);
  return out;
}

// Patch sizes from 5 to 90 degrees, seen from 1.35 radii away with a wide lens:
// the near patches are large on screen, the ones at the silhouette are thin,
// and neighbours dice at very different rates. The sphere is centred on the
// view axis, so its silhouette is a circle of screen radius tan(asin(1 / D)).
void expectNoPinholes(double distance, const char* turn, const char* rate);

TEST(StressPatchCracks, ABicubicSphereHasNoPinholes) {
  expectNoPinholes(3.0, "Rotate -30 0 1 1", "0.5");
  expectNoPinholes(1.05, "Rotate 50 1 1 0", "2");
}

// From 1.35 radii one pixel used to get 8 of its 9 samples: a grid coarser
// than its seam's bisection missed a bisection point. Grids are now diced with
// a vertex at every bisection point of their seams (Seam::segmentsNeeded).
TEST(StressPatchCracks, ABicubicSphereSeenCloseUpHasNoPinholes) {
  expectNoPinholes(1.35, "Rotate 20 1 0 0 Rotate 10 0 1 0", "1");
  expectNoPinholes(1.35, "Rotate 85 1 0 0", "4");
}

void expectNoPinholes(double distance, const char* turn, const char* rate) {
  const auto theta = degrees({0, 5, 12, 40, 90, 100, 180, 185, 250, 270, 300, 355, 360});
  const auto phi = degrees({-90, -85, -60, -20, 0, 3, 45, 80, 90});
  const std::string sphere = bezierSphere(theta, phi);
  const int w = 120, h = 120;
  struct View {
    double distance;
    const char* turn;
    const char* rate;
  };
  for (const View& view : {View{distance, turn, rate}}) {
    const double fov = 100;
    const std::string rib = "Format " + std::to_string(w) + " " + std::to_string(h) +
                            " 1\nPixelSamples 3 3\nPixelFilter \"box\" 1 1\nProjection \"perspective\" \"fov\" [" +
                            fmt(fov) + "]\nWorldBegin\nShadingRate " + view.rate +
                            "\nSides 1\nSurface \"constant\"\nTranslate 0 0 " + fmt(view.distance) + "\n" +
                            view.turn + "\n" + sphere + "WorldEnd\n";
    const Rendered r = render(rib);
    ASSERT_EQ(r.errors, 0);
    dumpIfAsked(r, "sphere" + fmt(view.distance) + view.rate);
    // Screen radius of the silhouette in pixels (screen [-1, 1] over w pixels).
    const double silhouette = std::tan(std::asin(1 / view.distance)) / std::tan(fov / 2 * std::numbers::pi / 180) * w / 2;
    int holes = 0, spill = 0;
    std::string where;
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        const double d = std::hypot(x + 0.5 - w / 2, y + 0.5 - h / 2);
        // Pixels whose every point is 1 px inside the silhouette (radius error
        // < 6e-4 R is < 0.05 px here), or 1 px outside it.
        if (d + 0.71 < silhouette - 1 && r.alpha(x, y) < 1 - 1e-6f) {
          if (holes < 8)
            where += " (" + std::to_string(x) + "," + std::to_string(y) + ": alpha " + std::to_string(r.alpha(x, y)) + ")";
          ++holes;
        }
        if (d - 0.71 > silhouette + 1 && r.alpha(x, y) != 0) ++spill;
      }
    EXPECT_EQ(holes, 0) << "view at " << view.distance << ": holes at" << where;
    EXPECT_EQ(spill, 0) << "view at " << view.distance;
    EXPECT_EQ(nonFiniteValues(r.image), 0);
  }
}

// Turns the aqsis teapot's NuPatch requests (32 order-4 patches with a single
// Bezier span each, knots [0 0 0 0 1 1 1 1]) into Patch "bicubic" with
// P = Pw.xyz / w, which we render (NuPatch is not supported yet). Neighbouring
// patches share boundary control points, so the converted surface closes the
// same way the rational one does.
std::string teapotAsBicubicPatches(const std::string& text, int* converted) {
  std::istringstream in(text);
  std::string out, line;
  const std::regex knots(R"(NuPatch 4 4 \[\s*0\.0 0\.0 0\.0 0\.0 1\.0 1\.0 1\.0 1\.0\] 0\.0 1\.0 4 4 \[\s*)"
                         R"(0\.0 0\.0 0\.0 0\.0 1\.0 1\.0 1\.0 1\.0\] 0\.0 1\.0 "Pw" \[([^\]]*)\])");
  *converted = 0;
  while (std::getline(in, line)) {
    std::smatch m;
    if (std::regex_search(line, m, knots)) {
      std::istringstream numbers(m[1].str());
      std::vector<double> pw;
      for (double v; numbers >> v;) pw.push_back(v);
      if (pw.size() != 64) return "";
      out += "Patch \"bicubic\" \"P\" [";
      for (int k = 0; k < 16; ++k)
        for (int c = 0; c < 3; ++c) out += fmt(pw[size_t(k) * 4 + c] / pw[size_t(k) * 4 + 3]) + " ";
      out += "]\n";
      ++*converted;
    } else {
      out += line + "\n";
    }
  }
  return out;
}

TEST(StressPatchCracks, TheTeapotHasNoPinholes) {
  const std::string path = std::string(NETREYES_SHARED_SCENES) + "/aqsis/librib2/tests/teapot.rib";
  std::ifstream file(path);
  if (!file) GTEST_SKIP() << "shared scene missing: " << path;
  std::stringstream text;
  text << file.rdbuf();
  int converted = 0;
  std::string teapot = teapotAsBicubicPatches(text.str(), &converted);
  ASSERT_EQ(converted, 32);
  teapot = std::regex_replace(teapot, std::regex("Format 320 240 1"), "Format 160 120 1");
  teapot = std::regex_replace(teapot, std::regex("PixelSamples 1 1"), "PixelSamples 3 3\nPixelFilter \"box\" 1 1");
  // One-sided, so a crack shows the background rather than the inside.
  teapot = std::regex_replace(teapot, std::regex("Color 0.603922 0.603922 0.898039"),
                              "Color 0.603922 0.603922 0.898039\nSides 1");
  for (const char* fov : {"36.0", "12.0"}) {  // the whole teapot, then close up
    const std::string rib = std::regex_replace(teapot, std::regex(R"("fov" \[36\.0\])"),
                                               std::string("\"fov\" [") + fov + "]");
    const Rendered r = render(rib);
    ASSERT_EQ(r.errors, 0);
    dumpIfAsked(r, std::string("teapot") + fov);
    EXPECT_GT(meanAlpha(r.image), 0.1) << "the teapot is in view";
    std::string where;
    EXPECT_EQ(pinholes(r, false, &where), 0) << "fov " << fov << ": at" << where;
    EXPECT_EQ(nonFiniteValues(r.image), 0);
  }
}

}  // namespace
}  // namespace reyes::stress
