// Motion blur and depth of field against truth: the analytic ramp of a
// square moving at constant speed, equivalences between the ways a scene
// can say the same movement, the thin-lens circle of confusion, and the
// cases that must stay bit-identical to a still pinhole frame.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "core/render/hider.h"
#include "core/render/render_rib.h"

namespace reyes {
namespace {

// An orthographic frame in which one world unit is one pixel and the image
// centre is the origin: raster x = X + W/2, raster y = H/2 - Y.
std::string pixelCamera(int w, int h, const std::string& samples) {
  return "Format " + std::to_string(w) + " " + std::to_string(h) + " 1\nPixelSamples " + samples +
         "\nPixelFilter \"box\" 1 1\nProjection \"orthographic\"\nScreenWindow " + std::to_string(-w / 2) + " " +
         std::to_string(w / 2) + " " + std::to_string(-h / 2) + " " + std::to_string(h / 2) + "\n";
}

FilmImage render(const std::string& rib) {
  DiagnosticSink sink;
  const RibRenderResult r = renderRibText(rib, sink);
  EXPECT_EQ(sink.errorCount(), 0);
  EXPECT_EQ(r.frames.size(), 1u);
  return r.frames.empty() ? FilmImage{} : r.frames[0].image;
}

float alphaAt(const FilmImage& image, int x, int y) {
  return image.rgba[size_t(y * image.crop.width() + x) * 4 + 3];
}

// A white square [-10, 10] in x covering the frame's height, 5 units away.
const char* kSquare = "Polygon \"P\" [-10 -20 0  10 -20 0  10 20 0  -10 20 0]\n";
const char* kSquareMoved = "Polygon \"P\" [6 -20 0  26 -20 0  26 20 0  6 20 0]\n";  // 16 units right

// The fraction of the shutter during which the square [a + D t, b + D t]
// covers pixel column [x, x + 1], averaged over the pixel: integrated
// numerically, independently of the renderer.
double rampTruth(int x, double a, double b, double distance) {
  constexpr int kSteps = 20000;
  double sum = 0;
  for (int k = 0; k < kSteps; ++k) {
    const double t = (k + 0.5) / kSteps;
    const double lo = std::max(double(x), a + distance * t), hi = std::min(double(x + 1), b + distance * t);
    sum += std::max(0.0, hi - lo);
  }
  return sum / kSteps;
}

TEST(MotionBlur, AConstantSpeedSquareGivesTheAnalyticRamp) {
  const int w = 64, h = 16;
  const FilmImage image = render(pixelCamera(w, h, "8 8") +
                                 "Shutter 0 1\nWorldBegin\nSurface \"constant\"\n"
                                 "MotionBegin [0 1]\nTranslate 0 0 5\nTranslate 16 0 5\nMotionEnd\n" +
                                 kSquare + "WorldEnd\n");
  double worst = 0, sumSquared = 0;
  for (int x = 0; x < w; ++x) {
    // Raster: the square runs from x = 22 to 42 at open, 38 to 58 at close.
    const double truth = rampTruth(x, 22, 42, 16);
    double mean = 0;
    for (int y = 0; y < h; ++y) {
      const double a = alphaAt(image, x, y);
      sumSquared += (a - truth) * (a - truth);
      mean += a / h;
    }
    worst = std::max(worst, std::abs(mean - truth));
    if (truth == 0 || truth == 1) {
      for (int y = 0; y < h; ++y) EXPECT_NEAR(alphaAt(image, x, y), truth, 1e-6) << x << "," << y;
    }
  }
  // 64 samples a pixel, stratified in time: a pixel's estimate of its ramp
  // value is within a few 1/64 steps, and the mean over 16 rows within 1/64.
  EXPECT_LT(std::sqrt(sumSquared / (w * h)), 0.03);
  EXPECT_LT(worst, 1.0 / 64);
}

// A square behind a larger one moving the same way is hidden at every
// sample's time, though over the whole shutter its path reaches pixels the
// front square leaves: it is culled before dicing (occlusion in time), and
// the image is the front square's alone, to the bit. Moving more slowly it
// shows, and is diced.
TEST(MotionBlur, WhatAMovingOccluderHidesAtEveryTimeIsNotDiced) {
  const std::string frame = pixelCamera(64, 16, "4 4") + "Shutter 0 1\nWorldBegin\nSurface \"constant\"\n";
  const std::string front =
      "AttributeBegin\nMotionBegin [0 1]\nTranslate 0 0 5\nTranslate 16 0 5\nMotionEnd\n" + std::string(kSquare) +
      "AttributeEnd\n";
  auto behind = [](int distance) {
    return "AttributeBegin\nColor [1 0 0]\nMotionBegin [0 1]\nTranslate 0 0 9\nTranslate " + std::to_string(distance) +
           " 0 9\nMotionEnd\nPolygon \"P\" [-4 -4 0  4 -4 0  4 4 0  -4 4 0]\nAttributeEnd\n";
  };
  DiagnosticSink sink;
  const RibRenderResult alone = renderRibText(frame + front + "WorldEnd\n", sink);
  const RibRenderResult hidden = renderRibText(frame + front + behind(16) + "WorldEnd\n", sink);
  const RibRenderResult peeking = renderRibText(frame + front + behind(0) + "WorldEnd\n", sink);
  ASSERT_EQ(sink.errorCount(), 0);
  const RenderStats &a = alone.frames.at(0).stats, &h = hidden.frames.at(0).stats, &p = peeking.frames.at(0).stats;
  EXPECT_EQ(h.diced, a.diced);
  EXPECT_GT(h.occlusionCulled, a.occlusionCulled);
  EXPECT_EQ(hidden.frames.at(0).image.rgba, alone.frames.at(0).image.rgba);
  // Still, the square behind spans raster x 28 to 36; the front square leaves
  // x 22 to 38 during the shutter, so red shows there.
  EXPECT_GT(p.diced, a.diced);
  EXPECT_NE(peeking.frames.at(0).image.rgba, alone.frames.at(0).image.rgba);
}

TEST(MotionBlur, TransformAndDeformationMotionOfOneMovementAgree) {
  const std::string frame = pixelCamera(64, 16, "4 4") + "Shutter 0 1\nWorldBegin\nSurface \"constant\"\n";
  const FilmImage moved = render(frame + "MotionBegin [0 1]\nTranslate 0 0 5\nTranslate 16 0 5\nMotionEnd\n" +
                                 kSquare + "WorldEnd\n");
  const FilmImage deformed = render(frame + "Translate 0 0 5\nMotionBegin [0 1]\n" + kSquare + kSquareMoved +
                                    "MotionEnd\nWorldEnd\n");
  EXPECT_EQ(moved.rgba, deformed.rgba);
}

// The moving hider's eight-lane path (AVX2) and its four-lane path give the
// same image bit for bit, on motion that turns micropolygons over (concave
// at some times), back faces culled and not, opaque and translucent grids.
TEST(MotionBlur, EightLanesAndFourLanesGiveTheSameImage) {
  allowWideLanes(true);
  if (!wideLanesInUse()) GTEST_SKIP() << "this processor has no AVX2: only the four-lane path runs";
  const std::string scene =
      "Format 96 64 1\nPixelSamples 4 4\nShutter 0 1\nProjection \"perspective\" \"fov\" [40]\n"
      "WorldBegin\nLightSource \"distantlight\" 1\nSurface \"plastic\"\n"
      "AttributeBegin\nMotionBegin [0 1]\nTranslate -1 0 6\nTranslate 1 0.3 6\nMotionEnd\n"
      "Sphere 1 -1 1 360\nAttributeEnd\n"
      "AttributeBegin\nSides 1\nOpacity [0.5 0.5 0.5]\nMotionBegin [0 1]\nTranslate 0.5 -0.5 5\n"
      "Translate -0.5 -0.3 5\nMotionEnd\nSphere 0.8 -0.8 0.8 360\nAttributeEnd\n"
      "AttributeBegin\nTranslate 0 0 7\nMotionBegin [0 1]\nRotate 0 0 1 0\nRotate 80 0 1 0\nMotionEnd\n"
      "Patch \"bilinear\" \"P\" [-2 -1.5 0  2 -1.5 0  -2 1.5 0  2 1.5 0]\nAttributeEnd\nWorldEnd\n";
  const FilmImage wide = render(scene);
  allowWideLanes(false);
  const FilmImage narrow = render(scene);
  allowWideLanes(true);
  EXPECT_EQ(wide.rgba, narrow.rgba);
  double coverage = 0;
  for (size_t k = 3; k < wide.rgba.size(); k += 4) coverage += wide.rgba[k];
  EXPECT_GT(coverage, 0.2 * double(wide.rgba.size() / 4)) << "the scene is seen";
}

TEST(MotionBlur, CameraMotionEqualsTheOppositeObjectMotion) {
  const std::string frame = pixelCamera(64, 16, "4 4") + "Shutter 0 1\n";
  const FilmImage camera = render(frame + "MotionBegin [0 1]\nTranslate 0 0 0\nTranslate -16 0 0\nMotionEnd\n" +
                                  "WorldBegin\nSurface \"constant\"\nTranslate 0 0 5\n" + kSquare + "WorldEnd\n");
  const FilmImage object = render(frame + "WorldBegin\nSurface \"constant\"\n" +
                                  "MotionBegin [0 1]\nTranslate 0 0 5\nTranslate -16 0 5\nMotionEnd\n" + kSquare +
                                  "WorldEnd\n");
  EXPECT_EQ(camera.rgba, object.rgba);
  // And it moved: the square's left edge is blurred.
  EXPECT_GT(alphaAt(object, 10, 8), 0.1f);
  EXPECT_LT(alphaAt(object, 10, 8), 0.9f);
}

TEST(MotionBlur, MoreTimeSamplesFollowThePath) {
  // Right 16 in the first half of the shutter, back in the second: the
  // square spends a quarter of the shutter around each point of the path.
  const std::string frame = pixelCamera(64, 16, "8 8") + "Shutter 0 1\nWorldBegin\nSurface \"constant\"\n";
  const FilmImage image = render(frame + "MotionBegin [0 0.5 1]\nTranslate 0 0 5\nTranslate 16 0 5\n" +
                                 "Translate 0 0 5\nMotionEnd\n" + kSquare + "WorldEnd\n");
  // There and back at the same speed: each point of the ramp is covered as
  // long as with a one-way move.
  for (int x = 0; x < 64; ++x) {
    const double truth = rampTruth(x, 22, 42, 16);
    double mean = 0;
    for (int y = 0; y < 16; ++y) mean += alphaAt(image, x, y) / 16;
    EXPECT_NEAR(mean, truth, 1.0 / 32) << x;
  }
}

TEST(MotionBlur, AStillSceneIsUnchangedByAnOpenShutter) {
  const std::string world = "WorldBegin\nSurface \"constant\"\nTranslate 0.3 0.1 5\n" + std::string(kSquare) +
                            "Sphere 6 -6 6 360\nWorldEnd\n";
  const FilmImage closed = render(pixelCamera(64, 16, "3 3") + world);
  const FilmImage open = render(pixelCamera(64, 16, "3 3") + "Shutter 0 1\n" + world);
  EXPECT_EQ(closed.rgba, open.rgba) << "no motion blocks: no time samples";
  // A motion block with one time sample does not move.
  const FilmImage one = render(pixelCamera(64, 16, "3 3") + "Shutter 0 1\nWorldBegin\nSurface \"constant\"\n" +
                               "MotionBegin [0]\nTranslate 0.3 0.1 5\nMotionEnd\n" + kSquare +
                               "Sphere 6 -6 6 360\nWorldEnd\n");
  EXPECT_EQ(closed.rgba, one.rgba);
}

TEST(MotionBlur, AClosedShutterShowsTheOpeningPosition) {
  // Shutter 0.5 0.5: no blur, the square where the motion puts it at 0.5.
  const FilmImage image = render(pixelCamera(64, 16, "2 2") + "Shutter 0.5 0.5\nWorldBegin\nSurface \"constant\"\n" +
                                 "MotionBegin [0 1]\nTranslate 0 0 5\nTranslate 16 0 5\nMotionEnd\n" + kSquare +
                                 "WorldEnd\n");
  for (int x = 0; x < 64; ++x) EXPECT_EQ(alphaAt(image, x, 8), x >= 30 && x < 50 ? 1.0f : 0.0f) << x;
}

// --- Depth of field ---------------------------------------------------------

// A perspective frame of 64x64 pixels, 90 degrees: 32 pixels per unit of x/z.
std::string lensCamera(const std::string& samples, const std::string& dof) {
  return "Format 64 64 1\nPixelSamples " + samples + "\nPixelFilter \"box\" 1 1\n" +
         "Projection \"perspective\" \"fov\" 90\n" + dof + "WorldBegin\nSurface \"constant\"\n";
}

struct Moments {
  double total = 0, cx = 0, cy = 0, r2 = 0;  // sum of alpha, centroid, mean squared radius
};

Moments momentsOf(const FilmImage& image) {
  Moments m;
  const int w = image.crop.width(), h = image.crop.height();
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const double a = alphaAt(image, x, y);
      m.total += a, m.cx += a * (x + 0.5), m.cy += a * (y + 0.5);
    }
  m.cx /= m.total, m.cy /= m.total;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const double dx = x + 0.5 - m.cx, dy = y + 0.5 - m.cy;
      m.r2 += alphaAt(image, x, y) * (dx * dx + dy * dy);
    }
  m.r2 /= m.total;
  return m;
}

TEST(DepthOfField, ASmallDiskBlursToTheThinLensCircleOfConfusion) {
  // Lens radius f / (2 N) = 0.5 / (2 * 0.25) = 1, focused at 2; a disk at
  // depth 4 spreads over radius 1 * |1/2 - 1/4| * 32 = 8 pixels.
  const double f = 0.5, N = 0.25, focus = 2, z = 4, pixelsPerUnit = 32, rho = 0.125;
  const double coc = f / (2 * N) * std::abs(1 / focus - 1 / z) * pixelsPerUnit;
  const std::string disk = "Translate 0 0 " + std::to_string(z) + "\nDisk 0 " + std::to_string(rho) + " 360\nWorldEnd\n";
  // Each pixel sees the blurred disk through about 4 of its 256 lens
  // samples, so its moments are estimates: they are measured over kSeeds
  // sampling seeds, sharp and blurred alike, and their means must lie
  // within 3 standard errors of the truth (and the errors be small).
  constexpr int kSeeds = 16;
  std::vector<Moments> sharp, blurred;
  std::vector<FilmImage> images;
  for (int seed = 1; seed <= kSeeds; ++seed) {
    const std::string option = "Option \"sampling\" \"seed\" [" + std::to_string(seed) + "]\n";
    sharp.push_back(momentsOf(render(lensCamera("16 16", option) + disk)));
    images.push_back(render(lensCamera("16 16", option + "DepthOfField 0.25 0.5 2\n") + disk));
    blurred.push_back(momentsOf(images.back()));
  }
  struct Estimate {
    double mean = 0, error = 0;  // the mean over the seeds and its standard error
  };
  auto estimate = [&](const std::vector<Moments>& runs, auto value) {
    Estimate e;
    for (const Moments& m : runs) e.mean += value(m) / kSeeds;
    for (const Moments& m : runs) e.error += (value(m) - e.mean) * (value(m) - e.mean);
    e.error = std::sqrt(e.error / (kSeeds - 1) / kSeeds);
    return e;
  };
  auto total = [](const Moments& m) { return m.total; };
  const Estimate sharpTotal = estimate(sharp, total), blurTotal = estimate(blurred, total);
  const Estimate cx = estimate(blurred, [](const Moments& m) { return m.cx; });
  const Estimate cy = estimate(blurred, [](const Moments& m) { return m.cy; });
  // A uniform disk of radius R has mean squared radius R^2 / 2; the sharp
  // image's own spread (the disk and the pixel box) adds to it.
  const double sharpR2 = estimate(sharp, [](const Moments& m) { return m.r2; }).mean;
  const Estimate radius = estimate(blurred, [&](const Moments& m) { return std::sqrt(2 * (m.r2 - sharpR2)); });
  // The blur spreads the disk's light without losing any (diced as if its
  // blur were its size, the disk would get 16 chords and lose 2.5%).
  EXPECT_NEAR(blurTotal.mean, sharpTotal.mean, 3 * std::hypot(blurTotal.error, sharpTotal.error))
      << "+- " << blurTotal.error << " and " << sharpTotal.error;
  EXPECT_LT(blurTotal.error, 0.01 * sharpTotal.mean);
  EXPECT_NEAR(cx.mean, 32, 3 * cx.error) << "+- " << cx.error;
  EXPECT_NEAR(cy.mean, 32, 3 * cy.error) << "+- " << cy.error;
  EXPECT_LT(std::max(cx.error, cy.error), 0.05);
  EXPECT_NEAR(radius.mean, coc, 3 * radius.error) << "thin lens: " << coc << " pixels, +- " << radius.error;
  EXPECT_LT(radius.error, 0.01 * coc);
  // Uniform inside: the pixels well within the circle hold the light of the
  // disk spread evenly (their mean over 64 pixels and the seeds within 10%).
  const double inside = sharpTotal.mean / (M_PI * coc * coc);
  double mean = 0;
  for (const FilmImage& image : images)
    for (int y = 28; y < 36; ++y)
      for (int x = 28; x < 36; ++x) mean += alphaAt(image, x, y) / (64 * kSeeds);
  EXPECT_NEAR(mean, inside, 0.10 * inside);
  for (const FilmImage& image : images) EXPECT_EQ(alphaAt(image, 32 + 10, 32), 0.0f) << "nothing beyond the circle";
}

TEST(DepthOfField, APointInTheFocalPlaneStaysSharp) {
  const std::string disk = "Translate 0.1 0.05 2\nDisk 0 0.3 360\nWorldEnd\n";
  const FilmImage pinhole = render(lensCamera("4 4", "") + disk);
  const FilmImage focused = render(lensCamera("4 4", "DepthOfField 0.25 0.5 2\n") + disk);
  EXPECT_EQ(pinhole.rgba, focused.rgba);
}

TEST(DepthOfField, NoArgumentsIsAPinhole) {
  const std::string world = "Translate 0.1 0.05 3\nSphere 1 -1 1 360\nWorldEnd\n";
  const FilmImage none = render(lensCamera("3 3", "") + world);
  const FilmImage pinhole = render(lensCamera("3 3", "DepthOfField 0.25 0.5 2\nDepthOfField\n") + world);
  EXPECT_EQ(none.rgba, pinhole.rgba);
}

TEST(DepthOfField, BlurAndMotionTogether) {
  // A defocused moving disk: its light is conserved and its centroid is the
  // middle of its path.
  const std::string moving = "MotionBegin [0 1]\nTranslate -0.5 0 4\nTranslate 0.5 0 4\nMotionEnd\n"
                             "Disk 0 0.125 360\nWorldEnd\n";
  const FilmImage still = render(lensCamera("16 16", "") + "Translate 0 0 4\nDisk 0 0.125 360\nWorldEnd\n");
  const FilmImage both = render(lensCamera("16 16", "Shutter 0 1\nDepthOfField 0.25 0.5 2\n") + moving);
  const Moments s = momentsOf(still), b = momentsOf(both);
  // About 800 samples see the disk: 3.6% standard deviation were they
  // independent.
  EXPECT_NEAR(b.total, s.total, 0.08 * s.total);
  // They spread over some 6 pixels (standard deviation) each way: the
  // centroid is good to a few tenths of a pixel.
  EXPECT_NEAR(b.cx, 32, 0.3);
  EXPECT_NEAR(b.cy, 32, 0.3);
  // The circle of confusion (radius 8 pixels, as above) adds 8^2 / 2, the
  // path (from -4 to 4 pixels, uniform in time) 8^2 / 12 in x.
  const double r2 = s.r2 + 8.0 * 8.0 / 2 + 8.0 * 8.0 / 12;
  EXPECT_NEAR(b.r2, r2, 0.05 * r2);
}

TEST(MotionFactor, BlurredPrimitivesAreDicedMoreCoarsely) {
  const std::string frame = pixelCamera(64, 16, "4 4") + "Shutter 0 1\nWorldBegin\nSurface \"constant\"\n";
  const std::string moving = "MotionBegin [0 1]\nTranslate 0 0 5\nTranslate 32 0 5\nMotionEnd\n" + std::string(kSquare) +
                             "WorldEnd\n";
  DiagnosticSink sink;
  const RibRenderResult plain = renderRibText(frame + moving, sink);
  const RibRenderResult coarse = renderRibText(frame + "GeometricApproximation \"motionfactor\" 4\n" + moving, sink);
  ASSERT_EQ(sink.errorCount(), 0);
  // 32 pixels of blur: the shading rate times 1 + 4 * 32/16 = 9, edges 3
  // times as long: a ninth of the micropolygons, give or take the
  // power-of-two dicing rates.
  const double ratio = double(coarse.frames.at(0).stats.micropolygons) / double(plain.frames.at(0).stats.micropolygons);
  EXPECT_LT(ratio, 0.3);
  EXPECT_GT(ratio, 0.05);
}

}  // namespace
}  // namespace reyes
