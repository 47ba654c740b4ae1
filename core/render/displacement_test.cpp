// Displacement shaders in the pipeline: what they move is where the image
// says it is, split seams stay closed however they move, and a point moved
// beyond its displacement bound is reported.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "core/render/render_rib.h"

namespace reyes {
namespace {

constexpr double kPi = 3.14159265358979323846;

// The test shaders, in a directory of their own put on the shader path.
std::string shaderDir() {
  static const std::string dir = [] {
    auto d = std::filesystem::temp_directory_path() / ("reyes_displace_test_" + std::to_string(::getpid()));
    std::filesystem::create_directories(d);
    // A ramp of sine bumps along s, rising with t: h(s, t) = amp t (1 + sin(2 pi k s)) / 2.
    std::ofstream(d / "ramp.sl") << "displacement ramp(float amp = 1, k = 2;) {\n"
                                    "  float h = amp * t * 0.5 * (1 + sin(2 * PI * k * s));\n"
                                    "  P += h * normalize(N);\n  N = calculatenormal(P);\n}\n";
    // Bumps that depend only on where the point is in shader space, in [-amp, amp].
    std::ofstream(d / "lumpy.sl") << "displacement lumpy(float amp = 0.1, freq = 4;) {\n"
                                     "  point Q = transform(\"shader\", P);\n"
                                     "  float n = noise(Q * freq);\n  float h = amp * (2 * n - 1);\n"
                                     "  P += h * normalize(N);\n  N = calculatenormal(P);\n}\n";
    // Sets only N: a bump map.
    std::ofstream(d / "tilt.sl") << "displacement tilt() {\n  N = normalize(N + vector(0.5, 0, 0));\n}\n";
    return d.string();
  }();
  return dir;
}

std::string searchPath() { return "Option \"searchpath\" \"shader\" [\"" + shaderDir() + ":@\"]\n"; }

FilmImage render(const std::string& rib, DiagnosticSink& sink, int threads = 1) {
  RibRenderResult r = renderRibText(rib, sink, threads, 0, "disp.rib");
  EXPECT_TRUE(r.readable);
  EXPECT_EQ(r.frames.size(), 1u);
  return r.frames.empty() ? FilmImage{} : r.frames[0].image;
}

float alphaAt(const FilmImage& im, int x, int y) { return im.rgba[(size_t(y) * size_t(im.crop.width()) + x) * 4 + 3]; }

// A plane seen edge-on (an orthographic camera looking along it, one unit a
// pixel): undisplaced it covers nothing; the ramp raises it towards the far
// edge, so column x of the image is covered from the plane up to the ramp's
// height there, amp (1 + sin(2 pi k s)) / 2, averaged over the pixel.
TEST(Displacement, AnEdgeOnPlaneShowsTheShadersAmplitude) {
  const int w = 64, h = 48;
  const double amp = 20, k = 1;
  const std::string camera =
      "Format 64 48 1\nPixelSamples 8 8\nPixelFilter \"box\" 1 1\n"
      "Projection \"orthographic\"\nScreenWindow -32 32 -24 24\n";
  // The plane y = -10, x over the frame, z from 1 (t = 0) to 11 (t = 1); its
  // normal points up (+y), towards the top of the image.
  const std::string plane = "Patch \"bilinear\" \"P\" [-32 -10 1  32 -10 1  -32 -10 11  32 -10 11]\n";
  const std::string rib = camera + searchPath() +
                          "WorldBegin\nSurface \"constant\"\nAttribute \"displacementbound\" \"sphere\" [20]\n"
                          "Displacement \"ramp\" \"float amp\" [20] \"float k\" [1]\nOrientation \"rh\"\n" +
                          plane + "WorldEnd\n";
  DiagnosticSink sink;
  const FilmImage im = render(rib, sink);
  ASSERT_EQ(sink.errorCount(), 0);
  EXPECT_EQ(sink.warningCount(), 0);
  ASSERT_EQ(im.crop.width(), w);
  // Which way is up for the plane's normal depends on its orientation: find
  // the covered side, then measure each column's covered height.
  double worst = 0, total = 0;
  for (int x = 0; x < w; ++x) {
    double covered = 0;
    for (int y = 0; y < h; ++y) covered += alphaAt(im, x, y);
    // The height averaged over pixel x (s runs 0..1 over x = -32..32).
    double truth = 0;
    const int steps = 64;
    for (int q = 0; q < steps; ++q) {
      const double s = (x + (q + 0.5) / steps) / w;
      truth += amp * 0.5 * (1 + std::sin(2 * kPi * k * s)) / steps;
    }
    worst = std::max(worst, std::abs(covered - truth));
    total += covered;
  }
  // The far edge is a seam: drawn as a polyline through its bisection
  // points, two micropolygons (pixels) apart, so it is off by at most
  // (amp / 2) (2 pi k / w)^2 2^2 / 8 = 0.048 pixels; the coverage of the
  // ends of a column by 64 samples a pixel is good to about 1/8 pixel.
  EXPECT_LT(worst, 0.2) << "a column's covered height differs from the shader's";
  EXPECT_NEAR(total, amp * 0.5 * w, 1.0);
  // It is raised above the plane (y = -10 is row 34), not below.
  EXPECT_GT(alphaAt(im, 15, 34 - 15), 0.99f);  // s = 1/4: the ramp is 20 pixels high
  EXPECT_LT(alphaAt(im, 15, 34 + 2), 0.01f);
}

// Extreme displacement: the edge-on plane is diced by its undisplaced size,
// one micropolygon deep, each stretched over the ramp's height (up to 20
// pixels); measured on the displaced surface its pieces are diced about a
// pixel deep (binary dicing: 16 rows where the ramp is 20 pixels high, fewer
// where it is lower), and the picture stays the same.
TEST(Displacement, ExtremeDisplacementDicesWhatTheShaderStretches) {
  auto scene = [](bool extreme) {
    return std::string(
               "Format 64 48 1\nPixelSamples 8 8\nPixelFilter \"box\" 1 1\n"
               "Projection \"orthographic\"\nScreenWindow -32 32 -24 24\n") +
           searchPath() + "WorldBegin\nSurface \"constant\"\nAttribute \"displacementbound\" \"sphere\" [20]\n" +
           (extreme ? "Attribute \"displacement\" \"extremedisplacement\" [1]\n" : "") +
           "Displacement \"ramp\" \"float amp\" [20] \"float k\" [1]\nOrientation \"rh\"\n"
           "Patch \"bilinear\" \"P\" [-32 -10 1  32 -10 1  -32 -10 11  32 -10 11]\nWorldEnd\n";
  };
  DiagnosticSink a, b;
  RibRenderResult plain = renderRibText(scene(false), a), extreme = renderRibText(scene(true), b);
  ASSERT_EQ(plain.frames.size(), 1u);
  ASSERT_EQ(extreme.frames.size(), 1u);
  const uint64_t rows = extreme.frames[0].stats.micropolygons / plain.frames[0].stats.micropolygons;
  EXPECT_EQ(plain.frames[0].stats.micropolygons, 64u) << "64 across, one deep";
  // The ramp averages 10 pixels high: 8 or 16 rows on most of it.
  EXPECT_GE(rows, 6u);
  EXPECT_LE(rows, 16u);
  const FilmImage& p = plain.frames[0].image;
  const FilmImage& e = extreme.frames[0].image;
  double covered = 0, coveredExtreme = 0;
  for (size_t k = 3; k < p.rgba.size(); k += 4) covered += p.rgba[k], coveredExtreme += e.rgba[k];
  EXPECT_NEAR(coveredExtreme, covered, 1.0);
}

// Pixels whose centre is at least `margin` inside the circle of radius r
// around (cx, cy) with alpha < 1: holes where the surface must cover.
int pinholes(const FilmImage& im, double cx, double cy, double r) {
  int holes = 0;
  for (int y = 0; y < im.crop.height(); ++y)
    for (int x = 0; x < im.crop.width(); ++x) {
      const double dx = x + 0.5 - cx, dy = y + 0.5 - cy;
      if (dx * dx + dy * dy < r * r && alphaAt(im, x, y) < 1.0f - 1e-6f) ++holes;
    }
  return holes;
}

// A lumpy sphere seen close up (so pieces at different distances are diced
// at different rates, and small grids force many splits): it encloses the
// sphere of radius 1 - amp, so every pixel inside that sphere's silhouette is
// covered by every sample.
TEST(Displacement, ADisplacedSphereHasNoPinholes) {
  const int w = 160, h = 160;
  const double amp = 0.08, distance = 2.2, fov = 60;
  for (int gridSize : {16, 64}) {
    const std::string rib = "Format 160 160 1\nPixelSamples 4 4\nPixelFilter \"box\" 1 1\n" + searchPath() +
                            "Option \"limits\" \"gridsize\" [" + std::to_string(gridSize) +
                            "]\nProjection \"perspective\" \"fov\" [60]\nWorldBegin\nSurface \"constant\"\n"
                            "Attribute \"displacementbound\" \"sphere\" [0.08]\n"
                            "Displacement \"lumpy\" \"float amp\" [0.08] \"float freq\" [6]\n"
                            "Translate 0 0 2.2\nRotate 40 1 1 0\nSphere 1 -1 1 360\nWorldEnd\n";
    DiagnosticSink sink;
    const FilmImage im = render(rib, sink);
    ASSERT_EQ(sink.errorCount(), 0);
    EXPECT_EQ(sink.warningCount(), 0);
    // The silhouette of a sphere of radius r at distance d: a circle of
    // radius f tan(asin(r / d)) pixels, f = (w / 2) / tan(fov / 2).
    const double f = (w / 2) / std::tan(fov / 2 * kPi / 180);
    const double inner = f * std::tan(std::asin((1 - amp) / distance)) - 1.5;
    const double outer = f * std::tan(std::asin((1 + amp) / distance)) + 1.5;
    EXPECT_EQ(pinholes(im, w / 2.0, h / 2.0, inner), 0) << "grid size " << gridSize;
    // Nothing outside the displaced sphere's reach, and the lumps are there:
    // some pixels beyond the undisplaced silhouette are covered.
    double outside = 0, beyond = 0;
    const double plain = f * std::tan(std::asin(1 / distance));
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        const double r = std::hypot(x + 0.5 - w / 2.0, y + 0.5 - h / 2.0);
        if (r > outer) outside += alphaAt(im, x, y);
        if (r > plain + 1.5) beyond += alphaAt(im, x, y);
      }
    EXPECT_EQ(outside, 0.0);
    EXPECT_GT(beyond, 20.0) << "the displacement should push the silhouette out in places";
  }
}

// A bicubic patch mesh tilted away from the camera (near parts diced finer
// than far ones), larger than the frame and displaced by up to amp towards
// or away from the eye: every pixel stays covered.
TEST(Displacement, ADisplacedPatchMeshHasNoPinholes) {
  std::string points;
  // 7 x 7 b-spline control points over [-6, 6]^2 in x, y, gently waved in z.
  for (int j = 0; j < 7; ++j)
    for (int i = 0; i < 7; ++i) {
      const double x = -6 + 2 * i, y = -6 + 2 * j, z = 0.3 * std::sin(0.65 * x) * std::cos(0.45 * y);
      points += std::to_string(x) + " " + std::to_string(y) + " " + std::to_string(z) + " ";
    }
  for (int gridSize : {16, 128}) {
    const std::string rib = "Format 120 90 1\nPixelSamples 4 4\nPixelFilter \"box\" 1 1\n" + searchPath() +
                            "Option \"limits\" \"gridsize\" [" + std::to_string(gridSize) +
                            "]\nProjection \"perspective\" \"fov\" [40]\nWorldBegin\nSurface \"constant\"\n"
                            "Attribute \"displacementbound\" \"sphere\" [0.1]\n"
                            "Displacement \"lumpy\" \"float amp\" [0.1] \"float freq\" [3]\n"
                            "Translate 0 0 5\nRotate -35 1 0 0\nBasis \"b-spline\" 1 \"b-spline\" 1\n"
                            "PatchMesh \"bicubic\" 7 \"nonperiodic\" 7 \"nonperiodic\" \"P\" [" +
                            points + "]\nWorldEnd\n";
    DiagnosticSink sink;
    const FilmImage im = render(rib, sink);
    ASSERT_EQ(sink.errorCount(), 0);
    EXPECT_EQ(sink.warningCount(), 0);
    int holes = 0;
    for (int y = 0; y < im.crop.height(); ++y)
      for (int x = 0; x < im.crop.width(); ++x) holes += alphaAt(im, x, y) < 1.0f - 1e-6f;
    EXPECT_EQ(holes, 0) << "grid size " << gridSize;
  }
}

// The image does not depend on how many threads render it (seams are
// displaced point by point, never by whichever grid comes first).
TEST(Displacement, TheImageIsTheSameForAnyThreadCount) {
  const std::string rib = "Format 96 96 1\nPixelSamples 2 2\n" + searchPath() +
                          "Option \"limits\" \"gridsize\" [16]\nProjection \"perspective\" \"fov\" [60]\n"
                          "WorldBegin\nLightSource \"distantlight\" 1\nSurface \"plastic\"\n"
                          "Attribute \"displacementbound\" \"sphere\" [0.08]\n"
                          "Displacement \"lumpy\" \"float amp\" [0.08] \"float freq\" [6]\n"
                          "Translate 0 0 2.5\nSphere 1 -1 1 360\nWorldEnd\n";
  DiagnosticSink a, b;
  const FilmImage one = render(rib, a, 1), four = render(rib, b, 4);
  ASSERT_EQ(one.rgba.size(), four.rgba.size());
  EXPECT_TRUE(one.rgba == four.rgba);
}

// A point moved farther than the displacement bound is reported once per
// primitive, at the primitive's file:line.
TEST(Displacement, APointBeyondTheBoundIsReportedOncePerPrimitive) {
  const std::string rib = "Format 64 64 1\n" + searchPath() +
                          "Option \"limits\" \"gridsize\" [16]\nProjection \"perspective\" \"fov\" [60]\n"
                          "WorldBegin\nSurface \"constant\"\n"
                          "Attribute \"displacementbound\" \"sphere\" [0.01]\n"
                          "Displacement \"lumpy\" \"float amp\" [0.08] \"float freq\" [6]\n"
                          "Translate -0.8 0 3\nSphere 0.6 -0.6 0.6 360\nTranslate 1.6 0 0\nSphere 0.5 -0.5 0.5 360\n"
                          "Attribute \"displacementbound\" \"sphere\" [0.09]\nTranslate 0 1 0\n"
                          "Sphere 0.4 -0.4 0.4 360\nWorldEnd\n";
  std::vector<std::string> warnings;
  DiagnosticSink sink([&](const Diagnostic& d) {
    if (d.severity == Severity::Warning) warnings.push_back(d.format());
  });
  render(rib, sink);
  std::sort(warnings.begin(), warnings.end());
  ASSERT_EQ(warnings.size(), 2u) << (warnings.empty() ? "" : warnings[0]);
  EXPECT_EQ(warnings[0].rfind("disp.rib:10:1: warning: Sphere: displacement shader \"lumpy\" moved a point by ", 0), 0u)
      << warnings[0];
  EXPECT_NE(warnings[0].find("beyond its bound of"), std::string::npos);
  EXPECT_EQ(warnings[1].rfind("disp.rib:12:1: warning: Sphere: ", 0), 0u) << warnings[1];
}

// A shader that sets only N changes the shading and not the silhouette.
TEST(Displacement, AShaderThatSetsOnlyNShadesDifferentlyAndCoversTheSame) {
  auto scene = [&](const std::string& displacement) {
    return "Format 48 48 1\nPixelSamples 4 4\nPixelFilter \"box\" 1 1\n" + searchPath() +
           "Projection \"perspective\" \"fov\" [60]\nWorldBegin\nLightSource \"distantlight\" 1\n"
           "Surface \"matte\"\n" +
           displacement + "Translate 0 0 2.5\nSphere 1 -1 1 360\nWorldEnd\n";
  };
  DiagnosticSink a, b;
  const FilmImage plain = render(scene(""), a), bumped = render(scene("Displacement \"tilt\"\n"), b);
  ASSERT_EQ(b.errorCount(), 0);
  double colour = 0;
  for (size_t p = 0; p < plain.rgba.size(); p += 4) {
    EXPECT_EQ(plain.rgba[p + 3], bumped.rgba[p + 3]);
    colour += std::abs(plain.rgba[p] - bumped.rgba[p]);
  }
  EXPECT_GT(colour, 1.0);
}

}  // namespace
}  // namespace reyes
