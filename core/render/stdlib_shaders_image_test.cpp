// The standard library's volume, imager and null shaders (shaders/*.sl,
// RISpec 3.2 Appendix A) in rendered images, against their formulas.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "core/render/render_rib.h"

namespace reyes {
namespace {

// 64 x 16 pixels, orthographic, one unit a pixel, box-filtered samples.
const char* kCamera =
    "Format 64 16 1\nPixelSamples 4 4\nPixelFilter \"box\" 1 1\nProjection \"orthographic\"\n"
    "ScreenWindow -32 32 -8 8\n";

// A white plane over the whole frame whose depth grows along x: z = 2 at
// the left edge (x = -32) to 10 at the right (x = 32), so z = 6 + x / 8.
const char* kSlantedPlane = "Surface \"constant\"\nPolygon \"P\" [-32 -8 2  32 -8 10  32 8 10  -32 8 2]\n";

FilmImage render(const std::string& rib, DiagnosticSink& sink) {
  RibRenderResult r = renderRibText(rib, sink);
  EXPECT_TRUE(r.readable);
  EXPECT_EQ(r.frames.size(), 1u);
  return r.frames.empty() ? FilmImage{} : r.frames[0].image;
}

const float* pixel(const FilmImage& im, int x, int y) {
  return &im.rgba[(size_t(y) * size_t(im.crop.width()) + x) * 4];
}

// fog: a fraction exp(-length(I) / distance) of the surface's colour comes
// through, the rest is the background; orthographic I is (0, 0, z).
TEST(StandardShaders, FogBlendsExponentiallyWithDistance) {
  const double distance = 4;
  DiagnosticSink sink;
  const FilmImage im =
      render(std::string(kCamera) + "WorldBegin\nAtmosphere \"fog\" \"distance\" [4] \"background\" [0 0 1]\n" +
                 kSlantedPlane + "WorldEnd\n",
             sink);
  ASSERT_EQ(sink.errorCount(), 0);
  for (int x = 0; x < 64; x += 7) {
    const double z = 6 + (x + 0.5 - 32) / 8;
    const double through = std::exp(-z / distance);
    const float* p = pixel(im, x, 8);
    // exp is drawn linearly across a micropolygon (a pixel, 1/8 of a unit
    // of depth): off by at most (1/8)^2 / 8 / distance^2 of its value.
    EXPECT_NEAR(p[0], through, 2e-4) << x;
    EXPECT_NEAR(p[1], through, 2e-4) << x;
    EXPECT_NEAR(p[2], 1.0, 1e-5) << x;
    EXPECT_NEAR(p[3], 1.0, 1e-6) << x;
  }
}

// depthcue: the background's share grows linearly with depth(P) (0 at the
// near clipping plane, 1 at the far one) from mindistance to maxdistance.
TEST(StandardShaders, DepthcueBlendsLinearlyWithDepth) {
  DiagnosticSink sink;
  const FilmImage im = render(std::string(kCamera) +
                                  "Clipping 1 11\nWorldBegin\n"
                                  "Atmosphere \"depthcue\" \"mindistance\" [0.2] \"maxdistance\" [0.6] "
                                  "\"background\" [0 1 0]\n" +
                                  kSlantedPlane + "WorldEnd\n",
                              sink);
  ASSERT_EQ(sink.errorCount(), 0);
  for (int x = 0; x < 64; x += 3) {
    const double z = 6 + (x + 0.5 - 32) / 8;
    const double depth = (z - 1) / 10;
    const double d = std::clamp((depth - 0.2) / (0.6 - 0.2), 0.0, 1.0);
    const float* p = pixel(im, x, 8);
    // Linear in z, so the pixel's average is its centre's value but for
    // where the samples' mean lies: within 1/32 pixel of the centre (16
    // n-rooks strata in x), at a slope of 1/32 a pixel; and the pixels
    // where the clamp bends.
    const double tol = std::abs(depth - 0.2) < 0.02 || std::abs(depth - 0.6) < 0.02 ? 0.02 : 1e-3;
    EXPECT_NEAR(p[0], 1 - d, tol) << x;
    EXPECT_NEAR(p[1], 1.0, 1e-5) << x;
    EXPECT_NEAR(p[2], 1 - d, tol) << x;
  }
}

// background: Ci += (1 - alpha) background, then alpha = 1; it runs before
// the exposure, so the background's colour is exposed too.
TEST(StandardShaders, BackgroundFillsWhatIsNotCoveredBeforeExposure) {
  DiagnosticSink sink;
  const FilmImage im = render(std::string(kCamera) +
                                  "Exposure 2 1\nImager \"background\" \"background\" [0 0 0.25]\nWorldBegin\n"
                                  "Surface \"constant\"\nColor [0.5 0.5 0.5]\nTranslate 0.3 0.2 5\nDisk 0 5.5 360\n"
                                  "WorldEnd\n",
                              sink);
  ASSERT_EQ(sink.errorCount(), 0);
  int partial = 0;
  for (int y = 0; y < 16; ++y)
    for (int x = 0; x < 64; ++x) {
      const float* p = pixel(im, x, y);
      EXPECT_FLOAT_EQ(p[3], 1.0f);
      // Coverage a: red = 2 (0.5 a) = a, blue = 2 (0.5 a + (1 - a) 0.25) = 0.5 + 0.5 a.
      const double a = p[0];
      EXPECT_NEAR(p[1], a, 1e-6);
      EXPECT_NEAR(p[2], 0.5 + 0.5 * a, 1e-6) << x << " " << y;
      partial += a > 0.01 && a < 0.99;
    }
  EXPECT_GT(partial, 10) << "the disk's rim is partly covered";
  EXPECT_FLOAT_EQ(pixel(im, 0, 0)[2], 0.5f);
  EXPECT_FLOAT_EQ(pixel(im, 0, 0)[0], 0.0f);
}

// An imager's run-time error is reported (once, with its .sl file:line) and
// the frame still renders.
TEST(StandardShaders, AnImagersRunTimeErrorIsReported) {
  const auto dir = std::filesystem::temp_directory_path() / ("reyes_imager_test_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "oops.sl") << "imager oops(float k = 3;) {\n  float a[2];\n  a[0] = 0;\n  a[1] = 1;\n"
                                    "  Ci += a[k];\n}\n";
  std::vector<std::string> errors;
  DiagnosticSink sink([&](const Diagnostic& d) {
    if (d.severity >= Severity::Error) errors.push_back(d.format());
  });
  const FilmImage im = render(std::string(kCamera) + "Option \"searchpath\" \"shader\" [\"" + dir.string() +
                                  ":@\"]\nImager \"oops\"\nWorldBegin\n" + kSlantedPlane + "WorldEnd\n",
                              sink);
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_NE(errors[0].find("oops.sl:5:"), std::string::npos) << errors[0];
  EXPECT_NE(errors[0].find("imager shader \"oops\""), std::string::npos) << errors[0];
  EXPECT_FLOAT_EQ(pixel(im, 10, 8)[3], 1.0f);
}

// null: the surface sets nothing; it is opaque (Oi = Os) and black.
TEST(StandardShaders, NullSurfaceIsBlackAndOpaque) {
  DiagnosticSink sink;
  const FilmImage im = render(std::string(kCamera) +
                                  "WorldBegin\nSurface \"null\"\nColor [1 1 1]\n"
                                  "Polygon \"P\" [-40 -10 5  40 -10 5  40 10 5  -40 10 5]\nWorldEnd\n",
                              sink);
  ASSERT_EQ(sink.errorCount(), 0);
  for (size_t p = 0; p < im.rgba.size(); p += 4) {
    EXPECT_EQ(im.rgba[p], 0.0f);
    EXPECT_FLOAT_EQ(im.rgba[p + 3], 1.0f);
  }
}

// bumpy without a texture displaces nothing (and looks nothing up): the
// image is the undisplaced one but for float rounding where seams are
// placed through the displacement path.
TEST(StandardShaders, BumpyWithoutATextureLeavesTheSurface) {
  const std::string scene = std::string(kCamera) + "WorldBegin\nLightSource \"distantlight\" 1\nSurface \"matte\"\n";
  const std::string sphere = "Translate 0 0 20\nSphere 7 -7 7 360\nWorldEnd\n";
  DiagnosticSink a, b;
  const FilmImage plain = render(scene + sphere, a), bumpy = render(scene + "Displacement \"bumpy\"\n" + sphere, b);
  EXPECT_EQ(b.errorCount(), 0);
  ASSERT_EQ(plain.rgba.size(), bumpy.rgba.size());
  float worst = 0;
  for (size_t k = 0; k < plain.rgba.size(); ++k) worst = std::max(worst, std::abs(plain.rgba[k] - bumpy.rgba[k]));
  EXPECT_LT(worst, 1e-3f);
}

}  // namespace
}  // namespace reyes
