// Curves against truth: a ribbon's width in pixels, the area of a cubic
// ribbon (width times arc length), thin hairs that keep their coverage, and
// ribbons oriented by "N".
#include <gtest/gtest.h>

#include <cmath>

#include "core/scene/basis.h"
#include "core/render/render_rib.h"

namespace reyes {
namespace {

std::string pixelCamera(int w, int h, const std::string& samples) {
  return "Format " + std::to_string(w) + " " + std::to_string(h) + " 1\nPixelSamples " + samples +
         "\nPixelFilter \"box\" 1 1\nProjection \"orthographic\"\nScreenWindow " + std::to_string(-w / 2) + " " +
         std::to_string(w / 2) + " " + std::to_string(-h / 2) + " " + std::to_string(h / 2) + "\n";
}

struct Image {
  FilmImage film;
  int w = 0, h = 0;
  float alpha(int x, int y) const { return film.rgba[size_t(y * w + x) * 4 + 3]; }
  double column(int x) const {
    double sum = 0;
    for (int y = 0; y < h; ++y) sum += alpha(x, y);
    return sum;
  }
  double total() const {
    double sum = 0;
    for (int x = 0; x < w; ++x) sum += column(x);
    return sum;
  }
};

Image render(int w, int h, const std::string& samples, const std::string& world) {
  DiagnosticSink sink;
  RibRenderResult r =
      renderRibText(pixelCamera(w, h, samples) + "WorldBegin\nSurface \"constant\"\n" + world + "\nWorldEnd\n", sink);
  EXPECT_TRUE(r.readable);
  EXPECT_EQ(sink.errorCount() + sink.warningCount(), 0) << (sink.all().empty() ? "" : sink.all()[0].format());
  Image image;
  image.w = w, image.h = h;
  if (!r.frames.empty()) image.film = r.frames[0].image;
  EXPECT_EQ(image.film.rgba.size(), size_t(w * h * 4));
  return image;
}

TEST(CurvesImage, LinearRibbonIsItsWidthInPixels) {
  for (double width : {6.0, 2.5, 1.0}) {
    const Image image = render(64, 32, "8 8",
                               "Curves \"linear\" [2] \"nonperiodic\" \"P\" [-40 0.3 5  40 0.3 5] \"constantwidth\" [" +
                                   std::to_string(width) + "]");
    for (int x = 0; x < 64; ++x) EXPECT_NEAR(image.column(x), width, 0.02) << "width " << width << " column " << x;
  }
}

TEST(CurvesImage, VaryingWidthIsInterpolatedAlongTheCurve) {
  // Width 2 at x = -32, 10 at x = 32: the column at pixel centre x + 0.5 sees 6 + (x + 0.5 - 32) / 8.
  const Image image =
      render(64, 32, "8 8", "Curves \"linear\" [2] \"nonperiodic\" \"P\" [-32 0 5  32 0 5] \"width\" [2 10]");
  // Each slanted edge crosses a pixel column in a run of 8 sample rows: the
  // column's estimate may be off by up to half a row's share (1/16) at each
  // edge; over the whole ribbon the errors average out.
  double sumError = 0;
  for (int x = 2; x < 62; ++x) {
    const double error = image.column(x) - (2 + 8 * (x + 0.5) / 64);
    EXPECT_LT(std::abs(error), 0.125) << x;
    sumError += error;
  }
  EXPECT_LT(std::abs(sumError / 60), 0.01);
}

TEST(CurvesImage, CubicRibbonAreaIsWidthTimesArcLength) {
  const double P[4][2] = {{-24, -8}, {-8, 20}, {8, -20}, {24, 8}};
  const double width = 3;
  std::string points;
  for (auto& p : P) points += std::to_string(p[0]) + " " + std::to_string(p[1]) + " 5 ";
  const Image image = render(64, 48, "8 8",
                             "Basis \"bezier\" 3 \"bezier\" 3\nCurves \"cubic\" [4] \"nonperiodic\" \"P\" [" + points +
                                 "] \"constantwidth\" [" + std::to_string(width) + "]");
  // Arc length of the Bezier centre line, by the basis and 10^5 chords.
  Basis b = Basis::bezier();
  double length = 0, px = 0, py = 0;
  for (int k = 0; k <= 100000; ++k) {
    double w[4];
    b.weights(k / 100000.0, w);
    const double x = w[0] * P[0][0] + w[1] * P[1][0] + w[2] * P[2][0] + w[3] * P[3][0];
    const double y = w[0] * P[0][1] + w[1] * P[1][1] + w[2] * P[2][1] + w[3] * P[3][1];
    if (k) length += std::hypot(x - px, y - py);
    px = x, py = y;
  }
  // The curve's radius of curvature stays above the half width, so the
  // ribbon is exactly width x length, plus its two half-width end caps cut
  // square (no area).
  EXPECT_NEAR(image.total(), width * length, 0.01 * width * length);
}

TEST(CurvesImage, ThinHairsKeepTheirCoverage) {
  // 16 hairs a quarter pixel wide: none is lost, each covers a quarter of
  // every pixel it crosses on average.
  std::string world = "Curves \"linear\" [";
  for (int k = 0; k < 16; ++k) world += "2 ";
  world += "] \"nonperiodic\" \"P\" [";
  for (int k = 0; k < 16; ++k) {
    const double y = -30 + 4 * k + 0.37;
    world += "-40 " + std::to_string(y) + " 5  40 " + std::to_string(y + 1) + " 5  ";
  }
  world += "] \"constantwidth\" [0.25]";
  const Image image = render(64, 64, "8 8", world);
  const double length = std::hypot(64.0, 64.0 / 80);
  EXPECT_NEAR(image.total(), 16 * 0.25 * length, 0.03 * 16 * 0.25 * length);
  for (int x = 0; x < 64; ++x) EXPECT_NEAR(image.column(x), 16 * 0.25, 0.6) << x;
}

TEST(CurvesImage, NormalsOrientTheRibbon) {
  // Along x, N towards the eye: the full width; N at 45 degrees: width / sqrt 2;
  // N along y: edge on, nothing.
  auto ribbon = [](const std::string& n) {
    return render(64, 32, "8 8",
                  "Curves \"linear\" [2] \"nonperiodic\" \"P\" [-40 0 5  40 0 5] \"constantwidth\" [8] \"N\" [" + n +
                      " " + n + "]");
  };
  EXPECT_NEAR(ribbon("0 0 -1").column(32), 8, 0.02);
  EXPECT_NEAR(ribbon("0 1 -1").column(32), 8 / std::sqrt(2.0), 0.15);
  EXPECT_NEAR(ribbon("0 1 0").total(), 0, 1e-6);
}

TEST(CurvesImage, PeriodicCurvesClose) {
  // A periodic linear square: four sides of 40 pixels, 2 wide.
  const Image image = render(64, 64, "8 8",
                             "Curves \"linear\" [4] \"periodic\" \"P\" [-20 -20 5  20 -20 5  20 20 5  -20 20 5] "
                             "\"constantwidth\" [2]");
  // Each side ends square at its corner: the 42-wide outer square less the
  // 38-wide inner one, less a 1 x 1 notch outside each corner.
  EXPECT_NEAR(image.total(), 42.0 * 42 - 38.0 * 38 - 4, 2);
  EXPECT_GT(image.alpha(32, 32 - 20), 0.99f);  // the closing side (x = -20) is drawn
  EXPECT_GT(image.alpha(12, 32), 0.99f);
}

}  // namespace
}  // namespace reyes
