// Level of detail in the image: two levels whose DetailRange transitions meet
// share every sample once, in the proportion of their importances.
#include <gtest/gtest.h>

#include <functional>

#include "core/render/detail_level.h"
#include "core/render/render_rib.h"
#include "core/ri/context.h"
#include "core/rib/filesystem.h"
#include "core/rib/parser.h"

namespace reyes {
namespace {

// An orthographic 64x64 frame, one unit per pixel. A square of side 40 at the
// centre, as two levels: red fading out and green fading in. The Detail bound
// is 40 x 40 pixels, a detail of 1600; red's range ends at [1000, 4000]
// (importance 0.8), green's starts there (0.2).
std::string levels(const std::string& redRange, const std::string& greenRange) {
  return "Format 64 64 1\nPixelSamples 4 4\nPixelFilter \"box\" 1 1\nProjection \"orthographic\"\n"
         "ScreenWindow -32 32 -32 32\nWorldBegin\nSurface \"constant\"\nTranslate 0 0 5\n"
         "Detail [-20 20 -20 20 0 0]\n"
         "AttributeBegin DetailRange " + redRange + " Color [1 0 0]\n"
         "Polygon \"P\" [-20 -20 0  -20 20 0  20 20 0  20 -20 0] AttributeEnd\n"
         "AttributeBegin DetailRange " + greenRange + " Color [0 1 0]\n"
         "Polygon \"P\" [-20 -20 0  -20 20 0  20 20 0  20 -20 0] AttributeEnd\n"
         "WorldEnd\n";
}

TEST(DetailLevel, ImportanceRampsThroughTheTransitions) {
  const std::array<float, 4> r{10, 20, 100, 200};
  EXPECT_EQ(detailLevel(5, r).importance, 0);
  EXPECT_FLOAT_EQ(detailLevel(15, r).importance, 0.5f);
  EXPECT_TRUE(detailLevel(15, r).fadingIn) << "the lower transition fades in";
  EXPECT_EQ(detailLevel(20, r).importance, 1);
  EXPECT_EQ(detailLevel(60, r).importance, 1);
  EXPECT_FALSE(detailLevel(60, r).fadingIn);
  EXPECT_FLOAT_EQ(detailLevel(175, r).importance, 0.25f);
  EXPECT_FALSE(detailLevel(175, r).fadingIn) << "the upper transition fades out";
  EXPECT_EQ(detailLevel(250, r).importance, 0);
  // Open ends, as scenes write them: [0 0 20 30] and [500 600 1e38 1e38].
  EXPECT_EQ(detailLevel(0.5, {0, 0, 20, 30}).importance, 1);
  EXPECT_EQ(detailLevel(1e9, {500, 600, 1e38f, 1e38f}).importance, 1);
}

// The options and the first primitive's attributes of a RIB world.
void withFirstPrimitive(const std::string& rib, const std::function<void(const Options&, const Attributes&)>& f) {
  DiagnosticSink sink;
  bool seen = false;
  RiContext ri(sink, [&](Scene& scene) {
    ASSERT_FALSE(scene.surfaces.empty());
    f(scene.options, scene.surfaces[0]->attributes());
    seen = true;
  });
  LocalFileSystem files;
  ASSERT_TRUE(parseRibString(rib, "<test>", ri, sink, files));
  EXPECT_EQ(sink.errorCount(), 0);
  EXPECT_TRUE(seen);
}

TEST(DetailLevel, TheDetailIsTheRasterAreaOfTheBoundTimesRelativeDetail) {
  // The bound [-1 1]^3 at z 5 under fov 90 on 200x200 (100 pixels per unit
  // of screen): its near face, at z 4, spans x/z in [-0.25, 0.25], 50 x 50
  // pixels: a detail of 2500; RelativeDetail 0.25 makes it 625.
  const std::string camera = "Format 200 200 1\nProjection \"perspective\" \"fov\" [90]\n";
  const std::string world = "WorldBegin\nTranslate 0 0 5\nDetail [-1 1 -1 1 -1 1]\nDetailRange [0 0 2000 4500]\n"
                            "Sphere 1 -1 1 360\nWorldEnd\n";
  withFirstPrimitive(camera + world, [](const Options& o, const Attributes& a) {
    const Camera cam(o);
    EXPECT_NEAR(rasterArea(cam, a.detailCorners), 2500.0, 0.01);
    EXPECT_NEAR(detailLevel(a, cam, o.relativeDetail).importance, 0.8f, 1e-5);
  });
  withFirstPrimitive(camera + "RelativeDetail 0.25\n" + world, [](const Options& o, const Attributes& a) {
    EXPECT_NEAR(detailLevel(a, Camera(o), o.relativeDetail).importance, 1.0f, 1e-6) << "625 is inside [0, 2000]";
  });
  withFirstPrimitive(camera + "WorldBegin\nTranslate 0 0 0.5\nDetail [-1 1 -1 1 -1 1]\nDetailRange [0 0 10 20]\n"
                              "Sphere 1 -1 1 360\nWorldEnd\n",
                     [](const Options& o, const Attributes& a) {
                       EXPECT_EQ(detailLevel(a, Camera(o), o.relativeDetail).importance, 0)
                           << "a bound around the eye has infinite detail";
                     });
}

TEST(DetailImage, MeetingTransitionsShareEverySampleOnceInProportion) {
  DiagnosticSink sink;
  const RibRenderResult r = renderRibText(levels("[0 0 1000 4000]", "[1000 4000 1e38 1e38]"), sink, 2);
  ASSERT_EQ(sink.errorCount(), 0);
  ASSERT_EQ(r.frames.size(), 1u);
  const std::vector<float>& rgba = r.frames[0].image.rgba;
  double red = 0, green = 0;
  int pixels = 0;
  for (int y = 13; y < 51; ++y)
    for (int x = 13; x < 51; ++x) {  // inside the square, one pixel clear of its edges
      const float* p = &rgba[size_t(y * 64 + x) * 4];
      // Each sample sees exactly one of the two: full coverage, colour in 16ths.
      ASSERT_EQ(p[3], 1.0f) << x << "," << y;
      ASSERT_FLOAT_EQ(p[0] + p[1], 1.0f) << x << "," << y;
      red += p[0], green += p[1], ++pixels;
    }
  // 1444 pixels x 16 samples, each red with probability 0.8: the mean's
  // standard deviation is sqrt(0.16 / 23104) = 0.0026.
  EXPECT_NEAR(red / pixels, 0.8, 0.015);
  EXPECT_NEAR(green / pixels, 0.2, 0.015);
}

TEST(DetailImage, OutsideItsRangeALevelIsNotDrawn) {
  DiagnosticSink sink;
  const RibRenderResult r = renderRibText(levels("[0 0 100 1000]", "[1000 1500 1e38 1e38]"), sink, 2);
  ASSERT_EQ(sink.errorCount(), 0);
  const std::vector<float>& rgba = r.frames.at(0).image.rgba;
  const float* centre = &rgba[size_t(32 * 64 + 32) * 4];
  EXPECT_EQ(centre[0], 0.0f) << "red ends at 1000";
  EXPECT_EQ(centre[1], 1.0f) << "green is whole past 1500";
  EXPECT_EQ(centre[3], 1.0f);
}

}  // namespace
}  // namespace reyes
