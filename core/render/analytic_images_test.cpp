// Images checked against truth computed independently of the renderer.
#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "core/render/render_rib.h"

namespace reyes {
namespace {

// An orthographic frame in which one world unit is one pixel and the image
// centre is the origin: raster x = X + W/2, raster y = H/2 - Y.
std::string pixelCamera(int w, int h, const std::string& samples, const std::string& filter) {
  return "Format " + std::to_string(w) + " " + std::to_string(h) + " 1\n" + "PixelSamples " + samples + "\n" +
         "PixelFilter " + filter + "\n" + "Projection \"orthographic\"\n" + "ScreenWindow " + std::to_string(-w / 2) +
         " " + std::to_string(w / 2) + " " + std::to_string(-h / 2) + " " + std::to_string(h / 2) + "\n";
}

FilmImage onlyFrame(const RibRenderResult& r) {
  EXPECT_TRUE(r.readable);
  EXPECT_EQ(r.frames.size(), 1u);
  return r.frames.at(0).image;
}

// Fraction of pixel (px, py) covered by the disk, by 256x256 point sampling.
double diskCoverage(int px, int py, double cx, double cy, double radius) {
  constexpr int n = 256;
  int inside = 0;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const double x = px + (i + 0.5) / n - cx, y = py + (j + 0.5) / n - cy;
      inside += x * x + y * y < radius * radius;
    }
  return double(inside) / (n * n);
}

TEST(AnalyticImage, ConstantDiskCoverageIsExact) {
  const int w = 64, h = 64;
  const double cx = 0.37, cy = -0.21, radius = 20.3;
  const std::string rib = pixelCamera(w, h, "8 8", "\"box\" 1 1") + "WorldBegin\nSurface \"constant\"\n" +
                          "Translate " + std::to_string(cx) + " " + std::to_string(cy) + " 5\n" + "Disk 0 " +
                          std::to_string(radius) + " 360\nWorldEnd\n";
  DiagnosticSink sink;
  const FilmImage image = onlyFrame(renderRibText(rib, sink));
  ASSERT_EQ(sink.errorCount(), 0);
  double sumSquared = 0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      // Raster centre of the disk: (cx + w/2, h/2 - cy).
      const double truth = diskCoverage(x, y, cx + w / 2, h / 2 - cy, radius);
      const double alpha = image.rgba[size_t(y * w + x) * 4 + 3];
      const double red = image.rgba[size_t(y * w + x) * 4 + 0];
      EXPECT_NEAR(red, alpha, 1e-6) << "constant white: colour equals coverage";
      sumSquared += (alpha - truth) * (alpha - truth);
    }
  const double rmse = std::sqrt(sumSquared / (w * h));
  EXPECT_LT(rmse, 0.01);
}

// Every sample pattern converges to the exact coverage, including those that
// are not stratified on the PixelSamples grid (the hider then searches whole
// pixels); the stratified ones beat independent random points.
TEST(AnalyticImage, EverySamplePatternConvergesToTheDiskCoverage) {
  const int w = 64, h = 64;
  const double cx = 0.37, cy = -0.21, radius = 20.3;
  std::vector<double> truth(size_t(w * h));
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) truth[size_t(y * w + x)] = diskCoverage(x, y, cx + w / 2, h / 2 - cy, radius);
  // RMSE over four sampling seeds: one image's error is itself noisy.
  const int kSeeds = 4;
  std::map<std::string, double> rmse;
  for (const char* samples : {"3 3", "4 4"})
    for (const char* pattern : {"cmj", "jittered", "random", "sobol"}) {
      double sumSquared = 0;
      for (int seed = 0; seed < kSeeds; ++seed) {
        const std::string rib = pixelCamera(w, h, samples, "\"box\" 1 1") + "Option \"sampling\" \"pattern\" \"" +
                                pattern + "\" \"seed\" " + std::to_string(seed) +
                                "\nWorldBegin\nSurface \"constant\"\nTranslate " + std::to_string(cx) + " " +
                                std::to_string(cy) + " 5\nDisk 0 " + std::to_string(radius) + " 360\nWorldEnd\n";
        DiagnosticSink sink;
        const FilmImage image = onlyFrame(renderRibText(rib, sink));
        ASSERT_EQ(sink.errorCount(), 0);
        for (int y = 0; y < h; ++y)
          for (int x = 0; x < w; ++x) {
            const double alpha = image.rgba[size_t(y * w + x) * 4 + 3];
            sumSquared += (alpha - truth[size_t(y * w + x)]) * (alpha - truth[size_t(y * w + x)]);
          }
      }
      rmse[std::string(pattern) + " " + samples] = std::sqrt(sumSquared / (w * h * kSeeds));
    }
  for (auto& [name, e] : rmse) EXPECT_LT(e, 0.04) << name;
  // On an edge, stratified error falls as N^-3/4 and random error as N^-1/2:
  // 16^(1/4) = 2x apart at 4x4 on average, so the test asks for 1.7x.
  for (const char* stratified : {"cmj", "jittered", "sobol"})
    EXPECT_LT(1.7 * rmse[std::string(stratified) + " 4 4"], rmse["random 4 4"]) << stratified;
  EXPECT_LT(rmse["cmj 4 4"], rmse["jittered 4 4"]) << "stratifying the fine axes too helps";
}

TEST(AnalyticImage, MatteSphereUnderAHeadOnDistantLightIsLambertian) {
  const int w = 96, h = 96;
  const double radius = 40;
  const std::string rib = pixelCamera(w, h, "4 4", "\"box\" 1 1") +
                          "WorldBegin\n"
                          "LightSource \"distantlight\" 1 \"from\" [0 0 0] \"to\" [0 0 1]\n"
                          "Surface \"matte\" \"Ka\" [0] \"Kd\" [1]\n"
                          "ShadingInterpolation \"smooth\"\n"
                          "Translate 0 0 100\n"
                          "Sphere " +
                          std::to_string(radius) + " " + std::to_string(-radius) + " " + std::to_string(radius) +
                          " 360\nWorldEnd\n";
  DiagnosticSink sink;
  const FilmImage image = onlyFrame(renderRibText(rib, sink));
  ASSERT_EQ(sink.errorCount(), 0);
  double sumSquared = 0, worst = 0;
  int count = 0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const double dx = x + 0.5 - w / 2, dy = y + 0.5 - h / 2;
      if (std::sqrt(dx * dx + dy * dy) > radius - 2) continue;  // away from the silhouette
      // The pixel's mean of sqrt(1 - r^2), by 16x16 point sampling.
      double truth = 0;
      for (int j = 0; j < 16; ++j)
        for (int i = 0; i < 16; ++i) {
          const double sx = x + (i + 0.5) / 16 - w / 2, sy = y + (j + 0.5) / 16 - h / 2;
          truth += std::sqrt(std::max(0.0, 1 - (sx * sx + sy * sy) / (radius * radius)));
        }
      truth /= 256;
      const double value = image.rgba[size_t(y * w + x) * 4];
      sumSquared += (value - truth) * (value - truth);
      worst = std::max(worst, std::abs(value - truth));
      ++count;
      EXPECT_NEAR(image.rgba[size_t(y * w + x) * 4 + 3], 1.0, 1e-6);
    }
  // Smooth shading interpolates the cosine linearly between vertices about a
  // pixel apart: the error is O(h^2 f''), small inside the silhouette and
  // largest near it, where sqrt(1 - r^2) bends fastest.
  EXPECT_LT(std::sqrt(sumSquared / count), 0.004);
  EXPECT_LT(worst, 0.03);
}

// The silhouette of a matte sphere lit head-on, orthographic, 8x8 samples:
// the exact pixel is the mean over its area of coverage x sqrt(1 - r^2). Near
// the rim that shade falls steeply, so a vertex shaded for one surface point
// and drawn at another shows at once. Split seams used to place vertices on
// chords of the surface that were short in raster space but bent far from it
// (seam.h): the rim came out 1-3% too dark, and the silhouette's RGB error
// twice what its coverage error alone gives. The colour given our own
// coverage (alpha x the exact mean shade of the covered area) is the floor
// that error measures against.
TEST(AnalyticImage, MatteSphereSilhouetteIsShadedForItsOwnPoints) {
  const int w = 100, h = 100;
  const double radius = 40;
  for (const char* interpolation : {"constant", "smooth"}) {
    SCOPED_TRACE(interpolation);
    const std::string rib = pixelCamera(w, h, "8 8", "\"box\" 1 1") +
                            "WorldBegin\n"
                            "LightSource \"distantlight\" 1 \"from\" [0 0 -1] \"to\" [0 0 0]\n"
                            "Surface \"matte\" \"Ka\" [0] \"Kd\" [1]\n"
                            "ShadingInterpolation \"" +
                            std::string(interpolation) + "\"\nTranslate 0 0 100\nSphere 40 -40 40 360\nWorldEnd\n";
    DiagnosticSink sink;
    const FilmImage image = onlyFrame(renderRibText(rib, sink));
    ASSERT_EQ(sink.errorCount(), 0);
    double rgbSquared = 0, floorSquared = 0, bias = 0;
    int count = 0;
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        const double cx = x + 0.5 - w / 2, cy = y + 0.5 - h / 2;
        const double r = std::sqrt(cx * cx + cy * cy);
        if (r < radius - 1 || r > radius + 1) continue;  // near the rim
        constexpr int n = 48;
        double shade = 0, covered = 0;
        for (int j = 0; j < n; ++j)
          for (int i = 0; i < n; ++i) {
            const double sx = x + (i + 0.5) / n - w / 2, sy = y + (j + 0.5) / n - h / 2;
            const double q = (sx * sx + sy * sy) / (radius * radius);
            if (q >= 1) continue;
            shade += std::sqrt(1 - q);
            covered += 1;
          }
        if (covered == 0 || covered == n * n) continue;  // the pixels the rim runs through
        const double truth = shade / (n * n), meanShade = shade / covered;
        const double red = image.rgba[size_t(y * w + x) * 4], alpha = image.rgba[size_t(y * w + x) * 4 + 3];
        rgbSquared += (red - truth) * (red - truth);
        floorSquared += (alpha * meanShade - truth) * (alpha * meanShade - truth);
        if (alpha > 0.05) bias += red / alpha - meanShade;
        ++count;
      }
    ASSERT_GT(count, 200);
    const double rgb = std::sqrt(rgbSquared / count), floor = std::sqrt(floorSquared / count);
    // Measured: 0.81 (constant) and 1.11 (smooth) times the floor, mean colour
    // errors +0.0004 and -0.0018; with vertices on the chords 2.3 and 2.7
    // times, -0.0013 and -0.0035.
    EXPECT_LT(rgb, 1.25 * floor) << "RGB " << rgb << ", coverage floor " << floor;
    EXPECT_LT(std::abs(bias / count), 0.0025) << "mean colour error of covered samples";
  }
}

// Overlapping constant disks at distinct depths: where one disk's rim crosses
// another, the pixel mixes their colours by exact areas. Split pieces' seams
// used to follow the rim by chords up to two pixels long, a coverage error
// that more samples never reduce: the RGB error at the rims stopped falling
// from 8x8 to 16x16 samples (0.0097, 0.0086). It falls now as sampling
// error does (0.0052, 0.0033).
TEST(AnalyticImage, OverlappingDiskRimsConvergeWithTheSamples) {
  const int w = 96, h = 96, disks = 120;
  struct Disk {
    double x, y, r, z;
    float colour[3];
  };
  std::vector<Disk> d;
  uint32_t state = 12345;
  auto next = [&] {
    state = state * 1664525u + 1013904223u;
    return double(state >> 8) / double(1 << 24);
  };
  std::string world = "WorldBegin\nSurface \"constant\"\n";
  for (int k = 0; k < disks; ++k) {
    Disk c{next() * w, next() * h, 3 + 9 * next(), 10 + 90 * next(), {float(next()), float(next()), float(next())}};
    d.push_back(c);
    world += "AttributeBegin\nColor [" + std::to_string(c.colour[0]) + " " + std::to_string(c.colour[1]) + " " +
             std::to_string(c.colour[2]) + "]\nTranslate " + std::to_string(c.x - w / 2) + " " +
             std::to_string(h / 2 - c.y) + " " + std::to_string(c.z) + "\nDisk 0 " + std::to_string(c.r) +
             " 360\nAttributeEnd\n";
  }
  world += "WorldEnd\n";
  // Pixels a rim runs through, and their exact colour (red) by 64x64 points.
  std::vector<std::pair<int, int>> rim;
  std::vector<double> truth;
  for (int y = 0; y < h; y += 1)
    for (int x = 0; x < w; x += 1) {
      bool crossed = false;
      for (const Disk& c : d)
        crossed |= std::abs(std::hypot(x + 0.5 - c.x, y + 0.5 - c.y) - c.r) < 0.7;
      if (!crossed || (x * 7 + y * 3) % 4 != 0) continue;  // a quarter of them
      constexpr int n = 64;
      double red = 0;
      for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
          const double sx = x + (i + 0.5) / n, sy = y + (j + 0.5) / n;
          double nearest = INFINITY;
          float colour = 0;
          for (const Disk& c : d)
            if (c.z < nearest && (sx - c.x) * (sx - c.x) + (sy - c.y) * (sy - c.y) < c.r * c.r)
              nearest = c.z, colour = c.colour[0];
          red += colour;
        }
      rim.push_back({x, y});
      truth.push_back(red / (n * n));
    }
  ASSERT_GT(rim.size(), 300u);
  auto rimError = [&](const char* samples) {
    DiagnosticSink sink;
    const FilmImage image = onlyFrame(renderRibText(pixelCamera(w, h, samples, "\"box\" 1 1") + world, sink));
    double sum = 0;
    for (size_t k = 0; k < rim.size(); ++k) {
      const double e = image.rgba[size_t(rim[k].second * w + rim[k].first) * 4] - truth[k];
      sum += e * e;
    }
    return std::sqrt(sum / double(rim.size()));
  };
  const double at8 = rimError("8 8"), at16 = rimError("16 16");
  EXPECT_LT(at16, 0.7 * at8) << "8x8 " << at8 << ", 16x16 " << at16;
  EXPECT_LT(at16, 0.004);
}

TEST(AnalyticImage, HalfTransparentLayersCompositeExactly) {
  const int w = 16, h = 16;
  // Three full-frame layers in front of an opaque blue one.
  std::string rib = pixelCamera(w, h, "2 2", "\"box\" 1 1") + "WorldBegin\nSurface \"constant\"\n";
  const char* layers[] = {"Color [1 0 0] Opacity [0.5 0.5 0.5]", "Color [0 1 0] Opacity [0.25 0.25 0.25]",
                          "Color [1 1 1] Opacity [0.5 0.5 0.5]", "Color [0 0 1] Opacity [1 1 1]"};
  for (int k = 0; k < 4; ++k)
    rib += std::string("AttributeBegin\n") + layers[k] + "\nPolygon \"P\" [-20 -20 " + std::to_string(10 + k) +
           "  -20 20 " + std::to_string(10 + k) + "  20 20 " + std::to_string(10 + k) + "  20 -20 " +
           std::to_string(10 + k) + "]\nAttributeEnd\n";
  rib += "WorldEnd\n";
  DiagnosticSink sink;
  const FilmImage image = onlyFrame(renderRibText(rib, sink));
  ASSERT_EQ(sink.errorCount(), 0);
  // Front to back: C = sum T_k * Os_k * Cs_k, T_k = prod_{j<k} (1 - Os_j).
  const double t1 = 0.5, t2 = t1 * 0.75, t3 = t2 * 0.5;
  const double r = 0.5 * 1 + t2 * 0.5 * 1, g = t1 * 0.25 + t2 * 0.5, b = t2 * 0.5 + t3 * 1;
  for (int p = 0; p < w * h; ++p) {
    EXPECT_NEAR(image.rgba[size_t(p) * 4 + 0], r, 1e-6);
    EXPECT_NEAR(image.rgba[size_t(p) * 4 + 1], g, 1e-6);
    EXPECT_NEAR(image.rgba[size_t(p) * 4 + 2], b, 1e-6);
    EXPECT_NEAR(image.rgba[size_t(p) * 4 + 3], 1.0, 1e-6);
  }
}

TEST(AnalyticImage, MatteObjectsCutHolesInAlpha) {
  const int w = 16, h = 16;
  const std::string rib = pixelCamera(w, h, "2 2", "\"box\" 1 1") +
                          "WorldBegin\nSurface \"constant\"\n"
                          "AttributeBegin Matte 1 Polygon \"P\" [-20 -20 5  -20 20 5  0 20 5  0 -20 5] AttributeEnd\n"
                          "Polygon \"P\" [-20 -20 10  -20 20 10  20 20 10  20 -20 10]\nWorldEnd\n";
  DiagnosticSink sink;
  const FilmImage image = onlyFrame(renderRibText(rib, sink));
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const float alpha = image.rgba[size_t(y * w + x) * 4 + 3];
      EXPECT_FLOAT_EQ(alpha, x < w / 2 ? 0.0f : 1.0f) << x << "," << y;
    }
}

TEST(AnalyticImage, OneSidedSurfacesFacingAwayAreCulled) {
  const int w = 16, h = 16;
  // Clockwise on screen (lh): faces the camera. Its reverse faces away.
  const std::string facing = "Polygon \"P\" [-20 -20 5  -20 20 5  20 20 5  20 -20 5]\n";
  const std::string away = "Polygon \"P\" [20 -20 5  20 20 5  -20 20 5  -20 -20 5]\n";
  for (auto [geometry, expected] : {std::pair{facing, 1.0f}, std::pair{away, 0.0f}}) {
    DiagnosticSink sink;
    const std::string rib = pixelCamera(w, h, "2 2", "\"box\" 1 1") + "WorldBegin\nSides 1\nSurface \"constant\"\n" +
                            geometry + "WorldEnd\n";
    const FilmImage image = onlyFrame(renderRibText(rib, sink));
    EXPECT_FLOAT_EQ(image.rgba[size_t(8 * w + 8) * 4 + 3], expected);
  }
}

}  // namespace
}  // namespace reyes

namespace reyes {
namespace {

// Pieces split from one surface are diced at different rates on either side
// of their seams; the seams must still close: every pixel inside the
// silhouette is fully covered, for several sizes and shading rates.
TEST(AnalyticImage, SplitSeamsLeaveNoPinholes) {
  const int w = 128, h = 128;
  int total = 0;
  for (const char* rate : {"0.5", "1", "3"})
    for (const char* rotation : {"0 1 0 0", "10 0 0 1", "30 1 0.5 0", "75 0.2 1 0.3"})
      for (const char* shape : {"Sphere 50 -50 50 360", "Torus 35 15 0 360 360", "Cone 60 50 360"}) {
        const std::string rib = pixelCamera(w, h, "8 8", "\"box\" 1 1") + "Option \"limits\" \"gridsize\" [64]\n" +
                                "WorldBegin\nShadingRate " + rate +
                                "\nSurface \"constant\"\nTranslate 0.3 0.2 200\nRotate " + rotation + "\n" + shape +
                                "\nWorldEnd\n";
        DiagnosticSink sink;
        const RibRenderResult r = renderRibText(rib, sink);
        ASSERT_EQ(r.frames.size(), 1u);
        const FilmImage& image = r.frames[0].image;
        // A pixel whose 3x3 neighbourhood is covered at all is inside the
        // silhouette; it must then be covered completely.
        int holes = 0;
        for (int y = 1; y + 1 < h; ++y)
          for (int x = 1; x + 1 < w; ++x) {
            bool interior = true;
            for (int dy = -1; dy <= 1; ++dy)
              for (int dx = -1; dx <= 1; ++dx)
                interior = interior && image.rgba[size_t((y + dy) * w + x + dx) * 4 + 3] > 0.5f;
            if (interior && image.rgba[size_t(y * w + x) * 4 + 3] < 1.0f) {
              ++holes;
              std::string around;
              for (int dy = -1; dy <= 1; ++dy)
                for (int dx = -1; dx <= 1; ++dx)
                  around += std::to_string(image.rgba[size_t((y + dy) * w + x + dx) * 4 + 3]) + " ";
              ADD_FAILURE() << "pinhole at " << x << "," << y << ": " << around;
            }
          }
        EXPECT_EQ(holes, 0) << shape << " rotated " << rotation << " at shading rate " << rate;
        total += holes;
      }
  EXPECT_EQ(total, 0);
}

}  // namespace
}  // namespace reyes

namespace reyes {
namespace {

// The far side of an opaque whole sphere is skipped (it is hidden behind the
// near side): the image is the image of two open hemispheres, which are not
// skipped, and an eye inside the sphere still sees its inside.
TEST(AnalyticImage, HiddenFarSidesOfClosedSpheresAreSkippedInvisibly) {
  auto render = [](const std::string& world, RenderStats* stats) {
    const std::string rib =
        "Format 96 96 1\nPixelSamples 4 4\nProjection \"perspective\" \"fov\" [50]\n"
        "WorldBegin\nLightSource \"distantlight\" 1 \"from\" [1 1 -1] \"to\" [0 0 0]\n"
        "Surface \"plastic\"\n" +
        world + "WorldEnd\n";
    DiagnosticSink sink;
    RibRenderResult r = renderRibText(rib, sink, 1);
    EXPECT_EQ(sink.errorCount(), 0);
    EXPECT_EQ(r.frames.size(), 1u);
    if (stats) *stats = r.frames.at(0).stats;
    return r.frames.at(0).image;
  };
  RenderStats whole, halves;
  const FilmImage a = render("Translate 0.3 0 4 Rotate 40 1 1 0 Sphere 1 -1 1 360\n", &whole);
  const FilmImage b = render("Translate 0.3 0 4 Rotate 40 1 1 0 Sphere 1 -1 0 360 Sphere 1 0 1 360\n", &halves);
  double sum = 0, worst = 0;
  for (size_t k = 0; k < a.rgba.size(); ++k) {
    sum += std::abs(a.rgba[k] - b.rgba[k]);
    worst = std::max(worst, double(std::abs(a.rgba[k] - b.rgba[k])));
  }
  EXPECT_LT(sum / double(a.rgba.size()), 1e-3);
  EXPECT_LT(worst, 0.1);  // the hemispheres' own seam dices a little differently
  EXPECT_LT(whole.micropolygons, halves.micropolygons) << "the far side was not diced";

  // From inside, the sphere covers the whole frame.
  const FilmImage inside = render("Sphere 3 -3 3 360\n", nullptr);
  for (size_t p = 3; p < inside.rgba.size(); p += 4) ASSERT_NEAR(inside.rgba[p], 1.0f, 1e-6f);
}

}  // namespace
}  // namespace reyes

namespace reyes {
namespace {

// Tiny micropolygons far from the raster origin: their winding must come from
// coordinate differences, or the sign is lost to cancellation and they drop
// out. A disk at raster (6000.37, 3000.21) of an 8192x4096 frame, cropped to
// the 48x48 pixels around it, diced into micropolygons of 0.05 pixel area.
TEST(AnalyticImage, TinyMicropolygonsFarFromTheOriginStillCover) {
  const double cx = 6000.37, cy = 3000.21, radius = 20.3;
  const std::string rib =
      "Format 8192 4096 1\nPixelSamples 4 4\nPixelFilter \"box\" 1 1\nProjection \"orthographic\"\n"
      "ScreenWindow 0 8192 -4096 0\nCropWindow " +
      std::to_string(5976.0 / 8192) + " " + std::to_string(6024.0 / 8192) + " " + std::to_string(2976.0 / 4096) + " " +
      std::to_string(3024.0 / 4096) + "\nWorldBegin\nShadingRate 0.05\nSurface \"constant\"\nTranslate " +
      std::to_string(cx) + " " + std::to_string(-cy) + " 5\nDisk 0 " + std::to_string(radius) + " 360\nWorldEnd\n";
  DiagnosticSink sink;
  const FilmImage image = onlyFrame(renderRibText(rib, sink));
  ASSERT_EQ(sink.errorCount(), 0);
  ASSERT_GE(image.crop.width(), 48);
  ASSERT_GE(image.crop.height(), 48);
  double sumSquared = 0;
  int holes = 0;
  for (int y = 0; y < image.crop.height(); ++y)
    for (int x = 0; x < image.crop.width(); ++x) {
      const int px = image.crop.x0 + x, py = image.crop.y0 + y;
      const double truth = diskCoverage(px, py, cx, cy, radius);
      const double alpha = image.rgba[size_t(y * image.crop.width() + x) * 4 + 3];
      sumSquared += (alpha - truth) * (alpha - truth);
      if (truth == 1 && alpha < 1) ++holes;
    }
  EXPECT_EQ(holes, 0);
  EXPECT_LT(std::sqrt(sumSquared / (image.crop.width() * image.crop.height())), 0.02);
}

}  // namespace
}  // namespace reyes
