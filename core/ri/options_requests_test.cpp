#include <gtest/gtest.h>

#include "core/ri/test_harness.h"

namespace reyes {
namespace {

using testing::RiRun;

TEST(OptionsRequests, Defaults) {
  RiRun run("");
  const Options& o = run.ri().options();
  EXPECT_EQ(o.xResolution, 640);
  EXPECT_EQ(o.yResolution, 480);
  EXPECT_EQ(o.projection, "orthographic");
  EXPECT_EQ(o.filter, "gaussian");
  EXPECT_TRUE(o.displays.empty());
}

TEST(OptionsRequests, Format) {
  RiRun run("Format 320 240 1.5\n");
  EXPECT_TRUE(run.errors().empty());
  EXPECT_EQ(run.ri().options().xResolution, 320);
  EXPECT_EQ(run.ri().options().yResolution, 240);
  EXPECT_EQ(run.ri().options().pixelAspectRatio, 1.5f);
  RiRun negativeAspect("Format 200 150 -1\n");  // the specification's "default"
  EXPECT_TRUE(negativeAspect.errors().empty());
  EXPECT_EQ(negativeAspect.ri().options().pixelAspectRatio, 1.0f);
}

TEST(OptionsRequests, ImpossibleFormatsAreRefusedAndTheOldOneKept) {
  RiRun run(
      "Format 320 240 1\nFormat 100000000 100000000 1\nFormat 0 10 1\nFormat 40000 10 1\nFormat 20000 20000 1\n"
      "Format 10.5 10 1\nFormat 10 10 0\nFormat 10 10\n");
  std::vector<std::string> expected = {
      "t.rib:2:1: error: Format: resolution 1e+08x1e+08 is too large (at most 32768 per side and 134217728 "
      "pixels); ignored",
      "t.rib:3:1: error: Format: resolution 0x10 is not positive; ignored",
      "t.rib:4:1: error: Format: resolution 40000x10 is too large (at most 32768 per side and 134217728 pixels); "
      "ignored",
      "t.rib:5:1: error: Format: resolution 20000x20000 is too large (at most 32768 per side and 134217728 "
      "pixels); ignored",
      "t.rib:6:1: error: Format: resolution 10.5 is not an integer; ignored",
      "t.rib:7:1: error: Format: pixel aspect ratio 0; ignored",
      "t.rib:8:1: error: Format: expected 3 numbers, got 2",
  };
  EXPECT_EQ(run.errors(), expected);
  EXPECT_EQ(run.ri().options().xResolution, 320);
  EXPECT_EQ(run.ri().options().yResolution, 240);
}

TEST(OptionsRequests, CameraAndImageOptions) {
  RiRun run(
      "FrameAspectRatio 1.5\nScreenWindow -2 2 -1 1\nCropWindow [0.25 0.75 -1 0.5]\nClipping 0.1 1000\n"
      "Shutter 0 0.5\nPixelSamples 3 4\nPixelFilter \"mitchell\" 4 3\nExposure 1.5 2.2\n"
      "Quantize \"rgba\" 65535 0 65535 0.5\nQuantize \"z\" 0 0 0 0\nRelativeDetail 0.5\n");
  EXPECT_TRUE(run.errors().empty()) << run.firstError();
  const Options& o = run.ri().options();
  EXPECT_EQ(o.frameAspectRatio, 1.5f);
  EXPECT_EQ(*o.screenWindow, (std::vector<float>{-2, 2, -1, 1}));
  EXPECT_EQ(o.cropWindow[0], 0.25f);
  EXPECT_EQ(o.cropWindow[1], 0.75f);
  EXPECT_EQ(o.cropWindow[2], 0.0f);  // clamped
  EXPECT_EQ(o.cropWindow[3], 0.5f);
  EXPECT_FLOAT_EQ(o.nearClip, 0.1f);
  EXPECT_EQ(o.farClip, 1000.0f);
  EXPECT_EQ(o.shutterClose, 0.5f);
  EXPECT_EQ(o.xSamples, 3);
  EXPECT_EQ(o.ySamples, 4);
  EXPECT_EQ(o.filter, "mitchell");
  EXPECT_EQ(o.filterXWidth, 4.0f);
  EXPECT_EQ(o.filterYWidth, 3.0f);
  EXPECT_EQ(o.exposureGain, 1.5f);
  EXPECT_FLOAT_EQ(o.exposureGamma, 2.2f);
  EXPECT_EQ(o.colorQuantize.one, 65535.0f);
  EXPECT_EQ(o.colorQuantize.max, 65535.0f);
  EXPECT_EQ(o.depthQuantize.one, 0.0f);
  EXPECT_EQ(o.relativeDetail, 0.5f);
}

TEST(OptionsRequests, EveryFilterName) {
  for (const char* name : {"box", "triangle", "catmull-rom", "separable-catmull-rom", "gaussian", "sinc", "mitchell"}) {
    RiRun run(std::string("PixelFilter \"") + name + "\" 3 2.5\n");
    EXPECT_TRUE(run.errors().empty()) << name << ": " << run.firstError();
    EXPECT_EQ(run.ri().options().filter, name);
    EXPECT_EQ(run.ri().options().filterYWidth, 2.5f);
  }
}

TEST(OptionsRequests, BadOptionValuesAreRefused) {
  RiRun run(
      "PixelFilter \"box\" 1 1\nPixelFilter \"lanczos\" 2 2\nPixelFilter \"box\" 0 1\nClipping 10 1\n"
      "Shutter 1 0\nPixelSamples 0 1\nQuantize \"rgb\" 255 0 255 0.5\nCropWindow 0.5 0.5 0 1\n"
      "ScreenWindow 1 1 0 1\nFrameAspectRatio -1\nExposure 1 0\n");
  std::vector<std::string> expected = {
      "t.rib:2:13: error: PixelFilter: unknown filter \"lanczos\" (expected \"box\", \"triangle\", \"catmull-rom\", "
      "\"separable-catmull-rom\", \"gaussian\", \"sinc\", \"mitchell\")",
      "t.rib:3:1: error: PixelFilter: filter widths must be in (0, 64], got 0",
      "t.rib:4:1: error: Clipping: expected 1e-10 <= near < far, got near 10 and far 1",
      "t.rib:5:1: error: Shutter: the shutter closes before it opens; ignored",
      "t.rib:6:1: error: PixelSamples: samples per pixel must be between 1 and 256, got 0",
      "t.rib:7:10: error: Quantize: unknown quantize type \"rgb\" (expected \"rgba\", \"z\")",
      "t.rib:8:1: error: CropWindow: the crop window is empty; ignored",
      "t.rib:9:1: error: ScreenWindow: the screen window is empty; ignored",
      "t.rib:10:1: error: FrameAspectRatio: the frame aspect ratio must be positive, got -1",
      "t.rib:11:1: error: Exposure: the exposure gamma must be positive",
  };
  EXPECT_EQ(run.errors(), expected);
  EXPECT_EQ(run.ri().options().filter, "box");
  EXPECT_EQ(run.ri().options().filterXWidth, 1.0f);
}

TEST(OptionsRequests, Projection) {
  RiRun run("Translate 1 2 3\nProjection \"perspective\" \"fov\" [45]\n");
  EXPECT_TRUE(run.errors().empty());
  EXPECT_EQ(run.ri().options().projection, "perspective");
  EXPECT_EQ(run.ri().options().fov, 45.0f);
  EXPECT_EQ(run.ri().cameraFromCurrent(), glm::dmat4(1.0)) << "Projection resets the transformation";
  EXPECT_EQ(run.firstWarning(),
            "t.rib:2:1: warning: Projection: the transformation given before Projection is dropped (write camera "
            "transformations after it)");
  RiRun bare("Projection \"perspective\"\n");
  EXPECT_EQ(bare.ri().options().fov, 90.0f);
  RiRun ortho("Projection \"perspective\" \"fov\" 30\nProjection \"orthographic\"\n");
  EXPECT_EQ(ortho.ri().options().projection, "orthographic");
}

TEST(OptionsRequests, ProjectionErrors) {
  RiRun run("Projection \"fisheye\"\nProjection \"perspective\" \"fov\" 180\nProjection \"perspective\" \"fov\" \"x\"\n");
  std::vector<std::string> expected = {
      "t.rib:1:12: error: Projection: unknown projection \"fisheye\" (expected \"perspective\", \"orthographic\")",
      "t.rib:2:1: error: Projection: fov must be between 0 and 180 degrees, got 180",
      "t.rib:3:26: error: Projection: parameter \"fov\" (uniform float) expects numbers, got a string",
  };
  EXPECT_EQ(run.errors(), expected);
  EXPECT_EQ(run.ri().options().projection, "orthographic");
}

TEST(OptionsRequests, DisplayReplacesOrAddsWithPlus) {
  RiRun run(
      "Display \"a.tif\" \"file\" \"rgba\"\nDisplay \"b.tif\" \"tiff\" \"rgb\" \"string compression\" \"lzw\" "
      "\"quality\" 90\nDisplay \"+b.exr\" \"openexr\" \"z\"\n");
  EXPECT_TRUE(run.errors().empty());
  EXPECT_TRUE(run.warnings().empty()) << "display parameters belong to the driver: " << run.firstWarning();
  const auto& displays = run.ri().options().displays;
  ASSERT_EQ(displays.size(), 2u);
  EXPECT_EQ(displays[0].name, "b.tif");
  EXPECT_EQ(displays[0].type, "tiff");
  EXPECT_EQ(displays[0].mode, "rgb");
  EXPECT_EQ(displays[0].params.getString("compression", ""), "lzw");
  EXPECT_EQ(displays[0].params.getFloat("quality", 0), 90);
  EXPECT_EQ(displays[1].name, "b.exr");
  EXPECT_EQ(displays[1].mode, "z");
}

TEST(OptionsRequests, Hider) {
  RiRun run("Hider \"hidden\" \"depthfilter\" [\"midpoint\"] \"jitter\" 1\n");
  EXPECT_TRUE(run.errors().empty());
  EXPECT_EQ(run.ri().options().hider, "hidden");
  EXPECT_EQ(run.ri().options().hiderParams.getString("depthfilter", ""), "midpoint");
}

TEST(OptionsRequests, OptionLimits) {
  RiRun run("Option \"limits\" \"bucketsize\" [32 24] \"gridsize\" [64] \"eyesplits\" 5\n");
  EXPECT_TRUE(run.errors().empty()) << run.firstError();
  EXPECT_TRUE(run.warnings().empty()) << run.firstWarning();
  EXPECT_EQ(run.ri().options().bucketWidth, 32);
  EXPECT_EQ(run.ri().options().bucketHeight, 24);
  EXPECT_EQ(run.ri().options().gridSize, 64);
  EXPECT_EQ(run.ri().options().eyeSplits, 5);
}

TEST(OptionsRequests, OptionErrorsAndWarnings) {
  RiRun run(
      "Option \"limits\" \"bucketsize\" [32]\nOption \"limits\" \"bucketsize\" [0 16]\nOption \"limits\" \"gridsize\" "
      "1.5\nOption \"frobnicate\" \"level\" 3\nOption \"limits\" \"colour\" 3\nOption \"limits\" \"texturememory\" "
      "100\n");
  std::vector<std::string> errors = {
      "t.rib:1:17: error: Option: parameter \"bucketsize\" (uniform integer[2]) needs a multiple of 2 values, got 1",
      "t.rib:2:17: error: Option: bucket sizes must be between 1 and 4096",
      "t.rib:3:17: error: Option: parameter \"gridsize\" (uniform integer) expects integers, got 1.5",
      "t.rib:6:17: error: Option: the texture memory must be between 1024 and 2^40 KiB",
  };
  EXPECT_EQ(run.errors(), errors);
  std::vector<std::string> warnings = {
      "t.rib:4:1: warning: Option: unknown option \"frobnicate\"; ignored",
      "t.rib:5:17: warning: Option: parameter \"colour\" is not used by Option \"limits\"; ignored",
  };
  EXPECT_EQ(run.warnings(), warnings);
  EXPECT_EQ(run.ri().options().bucketWidth, 16);
}

TEST(OptionsRequests, OptionSamplingChoosesThePatternAndSeed) {
  RiRun defaults("");
  EXPECT_EQ(defaults.ri().options().samplePattern, SampleKind::CorrelatedMultiJitter);
  EXPECT_EQ(defaults.ri().options().sampleSeed, 0u);
  for (auto& [name, kind] : sampleKindNames()) {
    RiRun run("Option \"sampling\" \"string pattern\" [\"" + std::string(name) + "\"] \"seed\" 12\n");
    EXPECT_TRUE(run.errors().empty()) << run.firstError();
    EXPECT_TRUE(run.warnings().empty()) << run.firstWarning();
    EXPECT_EQ(run.ri().options().samplePattern, kind);
    EXPECT_EQ(run.ri().options().sampleSeed, 12u);
  }
}

TEST(OptionsRequests, AnUnknownSamplePatternWarnsAndKeepsThePreviousOne) {
  RiRun run("Option \"sampling\" \"pattern\" \"sobol\"\nOption \"sampling\" \"pattern\" \"halton\"\n");
  EXPECT_TRUE(run.errors().empty()) << run.firstError();
  EXPECT_EQ(run.firstWarning(),
            "t.rib:2:19: warning: Option: unknown sample pattern \"halton\" (known: \"cmj\", \"jittered\", "
            "\"random\", \"sobol\"); keeping \"sobol\"");
  EXPECT_EQ(run.ri().options().samplePattern, SampleKind::SobolOwen);
}

TEST(OptionsRequests, ABadSamplingSeedIsRefused) {
  RiRun run("Option \"sampling\" \"seed\" -3 \"pattern\" \"random\"\nOption \"sampling\" \"seed\" 1.5\n");
  ASSERT_EQ(run.errors().size(), 2u);
  EXPECT_EQ(run.errors()[0], "t.rib:1:19: error: Option: the sampling seed must be between 0 and 4294967295");
  EXPECT_EQ(run.ri().options().samplePattern, SampleKind::CorrelatedMultiJitter) << "nothing changed";
  EXPECT_EQ(run.ri().options().sampleSeed, 0u);
}

TEST(OptionsRequests, OptionSamplingSetsThePatternCountOrRefusesABadOne) {
  EXPECT_EQ(RiRun("").ri().options().samplePatterns, 0u) << "0: the frame decides";
  RiRun run("Option \"sampling\" \"patterns\" 300\n");
  EXPECT_TRUE(run.errors().empty()) << run.firstError();
  EXPECT_EQ(run.ri().options().samplePatterns, 300u);
  RiRun bad("Option \"sampling\" \"patterns\" -1\nOption \"sampling\" \"patterns\" 20000\n");
  ASSERT_EQ(bad.errors().size(), 2u);
  EXPECT_EQ(bad.errors()[0],
            "t.rib:1:19: error: Option: the number of sample patterns must be between 0 (automatic) and 16384");
  EXPECT_EQ(bad.ri().options().samplePatterns, 0u) << "nothing changed";
}

TEST(OptionsRequests, OptionsCannotChangeInsideTheWorld) {
  RiRun run("WorldBegin\nFormat 10 10 1\nWorldEnd\n");
  EXPECT_EQ(run.firstError(), "t.rib:2:1: error: Format: options cannot change inside WorldBegin/WorldEnd; ignored");
  ASSERT_EQ(run.scenes.size(), 1u);
  EXPECT_EQ(run.scenes[0].options.xResolution, 640);
}

TEST(OptionsRequests, FrameEndRestoresTheOptions) {
  RiRun run("Format 100 100 1\nFrameBegin 1\nFormat 200 200 1\nWorldBegin\nWorldEnd\nFrameEnd\nWorldBegin\nWorldEnd\n");
  EXPECT_TRUE(run.errors().empty());
  ASSERT_EQ(run.scenes.size(), 2u);
  EXPECT_EQ(run.scenes[0].options.xResolution, 200);
  EXPECT_EQ(run.scenes[1].options.xResolution, 100);
}

}  // namespace
}  // namespace reyes
