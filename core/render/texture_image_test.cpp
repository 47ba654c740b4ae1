// Textures and shadow maps in rendered images, against what geometry and
// the texture say: a quad at 1:1 reproduces its texture, a minified checker
// converges to its mean, a square's shadow lands where the light's
// projection puts it with the penumbra its blur asks for, and a sphere does
// not shadow itself.
#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <filesystem>
#include <random>
#include <string>

#include "core/util/scratch_directory.h"
#include "core/io/display_output.h"
#include "core/render/frame_renderer.h"
#include "core/render/render_rib.h"
#include "core/ri/context.h"
#include "core/rib/filesystem.h"
#include "core/rib/parser.h"

namespace reyes {
namespace {

// A scratch directory for one test.
class Scratch : public testing::ScratchDirectory {
 public:
  Scratch() : ScratchDirectory("netreyes-texture-image") {}
};

// Renders every frame, writing its displays (depth passes need theirs).
std::vector<FilmImage> render(const std::string& rib, std::vector<std::string>* errors = nullptr) {
  std::vector<FilmImage> images;
  DiagnosticSink sink([errors](const Diagnostic& d) {
    if (d.severity >= Severity::Warning && errors) errors->push_back(d.format());
  });
  RiContext ri(sink, [&](Scene& scene) {
    FrameContext frame(scene.options, scene.frameNumber, sink);
    RenderSettings settings;
    settings.threads = 2;
    RenderStats stats;
    FilmImage image = renderFrame(scene, frame, settings, stats);
    if (!scene.options.displays.empty()) writeDisplays(image, scene.options, scene.frameNumber, "", sink);
    images.push_back(std::move(image));
  });
  LocalFileSystem files;
  parseRibString(rib, "<test>", ri, sink, files);
  return images;
}

float channel(const FilmImage& im, int x, int y, int c) {
  return im.rgba[(size_t(y - im.crop.y0) * size_t(im.crop.width()) + size_t(x - im.crop.x0)) * 4 + size_t(c)];
}

void writeImage(const std::string& path, int w, int h, int channels, const std::vector<float>& pixels) {
  auto out = OIIO::ImageOutput::create(path);
  ASSERT_TRUE(out);
  ASSERT_TRUE(out->open(path, OIIO::ImageSpec(w, h, channels, OIIO::TypeFloat)));
  ASSERT_TRUE(out->write_image(OIIO::TypeFloat, pixels.data()));
  out->close();
}

// paintedplastic under an ambient light of 1: Ci is the texture.
std::string texturedQuadScene(const std::string& dir, const std::string& texture, int res, const std::string& st) {
  return "Option \"searchpath\" \"texture\" [\"" + dir + "\"]\n"
         "Format " + std::to_string(res) + " " + std::to_string(res) + " 1\n"
         "Projection \"orthographic\"\nScreenWindow -1 1 -1 1\nPixelSamples 4 4\nPixelFilter \"box\" 1 1\n"
         "WorldBegin\nLightSource \"ambientlight\" 1 \"intensity\" 1\n"
         "Surface \"paintedplastic\" \"Ka\" 1 \"Kd\" 0 \"Ks\" 0 \"texturename\" \"" + texture + "\"\n"
         "ShadingRate 0.25\nTranslate 0 0 5\n"
         "Patch \"bilinear\" \"P\" [-1 1 0  1 1 0  -1 -1 0  1 -1 0]" + st + "\nWorldEnd\n";
}

TEST(TextureImage, AQuadAtOneToOneReproducesItsTexture) {
  Scratch dir;
  // 8x8-texel blocks of random colours, 64x64 texels.
  const int n = 64;
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> U(0.0f, 1.0f);
  std::vector<float> block(8 * 8 * 3);
  for (float& v : block) v = U(rng);
  std::vector<float> px(size_t(n * n * 3));
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x)
      for (int c = 0; c < 3; ++c) px[size_t((y * n + x) * 3 + c)] = block[size_t(((y / 8) * 8 + x / 8) * 3 + c)];
  writeImage(dir / "blocks.exr", n, n, 3, px);
  std::vector<std::string> errors;
  auto images = render("MakeTexture \"" + (dir / "blocks.exr") + "\" \"" + (dir / "blocks.tx") +
                           "\" \"clamp\" \"clamp\" \"box\" 1 1\n" + texturedQuadScene(dir.str(), "blocks.tx", n, ""),
                       &errors);
  ASSERT_EQ(images.size(), 1u);
  EXPECT_TRUE(errors.empty()) << errors.front();
  // Inside each block, two texels from its edges (beyond the reach of the
  // bicubic filter OpenImageIO magnifies with), the texture is flat: exact.
  double worst = 0;
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x) {
      if (x % 8 < 2 || x % 8 > 5 || y % 8 < 2 || y % 8 > 5) continue;
      for (int c = 0; c < 3; ++c)
        worst = std::max(worst, double(std::abs(channel(images[0], x, y, c) - px[size_t((y * n + x) * 3 + c)])));
    }
  EXPECT_LT(worst, 2e-3);
  // Each block's left edge pixels (away from its corners) are a blend of
  // the two neighbours (the
  // bicubic filter OpenImageIO magnifies with overshoots a step by up to
  // 15% of its height).
  for (int y = 0; y < n; ++y)
    for (int x = 8; x < n; x += 8) {
      if (y % 8 == 0 || y % 8 == 7) continue;
      const float a = px[size_t((y * n + x - 1) * 3)], b = px[size_t((y * n + x) * 3)];
      const float got = channel(images[0], x, y, 0), slack = 0.15f * std::abs(a - b) + 0.01f;
      EXPECT_GE(got, std::min(a, b) - slack);
      EXPECT_LE(got, std::max(a, b) + slack);
    }
}

TEST(TextureImage, TheStatsSayWhatTheTextureCacheHeld) {
  Scratch dir;
  const int n = 64;
  writeImage(dir / "grey.exr", n, n, 3, std::vector<float>(size_t(n * n * 3), 0.5f));
  DiagnosticSink sink;
  RibRenderResult r = renderRibText("MakeTexture \"" + (dir / "grey.exr") + "\" \"" + (dir / "grey.tx") +
                                        "\" \"clamp\" \"clamp\" \"box\" 1 1\n" +
                                        texturedQuadScene(dir.str(), "grey.tx", 32, ""),
                                    sink);
  ASSERT_EQ(r.frames.size(), 1u);
  EXPECT_EQ(sink.errorCount(), 0);
  const RenderStats& stats = r.frames[0].stats;
  // At least the level the lookups read (32x32 texels of 3 channels, a
  // byte each at the least); at most the cache's limit (256 MiB by default).
  EXPECT_GE(stats.textureCachePeakBytes, 32u * 32u * 3u);
  EXPECT_LE(stats.textureCachePeakBytes, 256u << 20);
  EXPECT_LE(stats.textureCacheBytes, stats.textureCachePeakBytes);
  EXPECT_NE(stats.toJson(0).find("\"texture_cache_peak_bytes\": " + std::to_string(stats.textureCachePeakBytes)),
            std::string::npos);
  RibRenderResult plain = renderRibText("WorldBegin\nSphere 1 -1 1 360\nWorldEnd\n", sink);
  ASSERT_EQ(plain.frames.size(), 1u);
  EXPECT_EQ(plain.frames[0].stats.textureCachePeakBytes, 0u);
}

TEST(TextureImage, ChannelSelectionReadsTheChannelAsked) {
  Scratch dir;
  std::vector<float> px(16 * 16 * 3);
  for (size_t p = 0; p < 256; ++p) px[p * 3] = 0.25f, px[p * 3 + 1] = 0.5f, px[p * 3 + 2] = 0.75f;
  writeImage(dir / "rgb.exr", 16, 16, 3, px);
  std::ofstream(dir / "pick.sl") << "surface pick(string map = \"\"; float k = 0;) {\n"
                                    "  float x = float texture(map[k], s, t);\n"
                                    "  float y = float texture(map[2], s, t, \"blur\", 0.01, \"fill\", 3);\n"
                                    "  Ci = color(x, y, float texture(map[5], s, t, \"fill\", 0.125));\n"
                                    "  Oi = 1;\n}\n";
  std::vector<std::string> errors;
  auto images = render("Option \"searchpath\" \"shader\" [\"" + dir.str() + ":@\"]\n"
                       "Option \"searchpath\" \"texture\" [\"" + dir.str() + "\"]\nFormat 8 8 1\n"
                       "Projection \"orthographic\"\nWorldBegin\nSurface \"pick\" \"string map\" \"rgb.exr\" \"float k\" 1\n"
                       "Translate 0 0 5\nPatch \"bilinear\" \"P\" [-2 2 0  2 2 0  -2 -2 0  2 -2 0]\nWorldEnd\n",
                       &errors);
  ASSERT_EQ(images.size(), 1u);
  EXPECT_TRUE(errors.empty()) << errors.front();
  EXPECT_NEAR(channel(images[0], 4, 4, 0), 0.5f, 1e-4);
  EXPECT_NEAR(channel(images[0], 4, 4, 1), 0.75f, 1e-4);
  EXPECT_NEAR(channel(images[0], 4, 4, 2), 0.125f, 1e-4);  // no channel 5: the fill
}

// A ground plane seen at a grazing angle, textured with stripes along the
// view (columns 32 texels wide, 2 units a period across; t repeats 64 times
// along), each lookup filtered as `filter` names: the contrast of image row
// 38 (10 units away, where a pixel's footprint is about 6 texels across the
// stripes and 700 along them).
float stripeContrast(const Scratch& dir, const std::string& filter, std::vector<std::string>& errors) {
  std::ofstream(dir / "filtered.sl") << "surface filtered(string map = \"\"; string f = \"gaussian\";) {\n"
                                        "  Ci = color texture(map, s, t, \"filter\", f);\n  Oi = 1;\n}\n";
  auto images = render("Option \"searchpath\" \"shader\" [\"" + dir.str() + ":@\"]\n"
                       "Option \"searchpath\" \"texture\" [\"" + dir.str() + "\"]\n"
                       "MakeTexture \"" + (dir / "stripes.exr") + "\" \"" + (dir / "stripes.tx") +
                       "\" \"periodic\" \"periodic\" \"box\" 1 1\n"
                       "Format 64 64 1\nProjection \"perspective\" \"fov\" 60\nPixelSamples 2 2\n"
                       "WorldBegin\nSurface \"filtered\" \"string map\" \"stripes.tx\" \"string f\" \"" + filter + "\"\n"
                       "Polygon \"P\" [-4 -1 1  4 -1 1  4 -1 41  -4 -1 41] \"st\" [0 0  1 0  1 64  0 64]\nWorldEnd\n",
                       &errors);
  if (images.size() != 1) return -1;
  float lo = 1, hi = 0;
  for (int x = 14; x < 50; ++x) {
    lo = std::min(lo, channel(images[0], x, 38, 0));
    hi = std::max(hi, channel(images[0], x, 38, 0));
  }
  return hi - lo;
}

TEST(TextureImage, TheFilterOptionPicksHowALookupFilters) {
  Scratch dir;
  std::vector<float> px(256 * 256);
  for (int y = 0; y < 256; ++y)
    for (int x = 0; x < 256; ++x) px[size_t(y * 256 + x)] = (x / 32) % 2 == 0 ? 1.0f : 0.0f;
  writeImage(dir / "stripes.exr", 256, 256, 1, px);
  std::vector<std::string> errors;
  // Along the footprint the stripes stay; box filters a square as wide as
  // the footprint is long, where they are grey.
  EXPECT_GT(stripeContrast(dir, "gaussian", errors), 0.8f);
  EXPECT_GT(stripeContrast(dir, "triangle", errors), 0.8f);
  EXPECT_LT(stripeContrast(dir, "box", errors), 0.2f);
  EXPECT_TRUE(errors.empty()) << errors.front();
  stripeContrast(dir, "lanczos", errors);
  ASSERT_FALSE(errors.empty());
  EXPECT_NE(errors.front().find("texture(): unknown filter \"lanczos\" (known: \"box\", \"triangle\""),
            std::string::npos)
      << errors.front();
}

TEST(TextureImage, TextureinfoAnswersWhatTheFileHolds) {
  Scratch dir;
  writeImage(dir / "wide.exr", 48, 16, 3, std::vector<float>(48 * 16 * 3, 0.5f));
  std::ofstream(dir / "info.sl") << "surface info(string map = \"\") {\n"
                                    "  uniform float res[2] = {0, 0}; uniform float ch = 0; uniform string kind = \"\";\n"
                                    "  float found = textureinfo(map, \"resolution\", res);\n"
                                    "  textureinfo(map, \"channels\", ch);\n"
                                    "  textureinfo(map, \"type\", kind);\n"
                                    "  float missing = textureinfo(\"nosuchfile\", \"channels\", ch);\n"
                                    "  Ci = color(res[0] + res[1] / 100, ch + (kind == \"texture\" ? 0.5 : 0), found - missing);\n"
                                    "  Oi = 1;\n}\n";
  std::vector<std::string> errors;
  auto images = render("Option \"searchpath\" \"shader\" [\"" + dir.str() + ":@\"]\n"
                       "Option \"searchpath\" \"texture\" [\"" + dir.str() + "\"]\nFormat 8 8 1\n"
                       "Projection \"orthographic\"\nWorldBegin\nSurface \"info\" \"string map\" \"wide.exr\"\n"
                       "Translate 0 0 5\nPatch \"bilinear\" \"P\" [-2 2 0  2 2 0  -2 -2 0  2 -2 0]\nWorldEnd\n",
                       &errors);
  ASSERT_EQ(images.size(), 1u);
  EXPECT_TRUE(errors.empty()) << errors.front();
  EXPECT_NEAR(channel(images[0], 4, 4, 0), 48.16f, 1e-4);
  EXPECT_NEAR(channel(images[0], 4, 4, 1), 3.5f, 1e-6);
  EXPECT_NEAR(channel(images[0], 4, 4, 2), 1.0f, 1e-6);
}

TEST(TextureImage, AMinifiedCheckerConvergesToGreyWithoutAliasingOrSeams) {
  Scratch dir;
  // A checker of 8x8-texel squares, 256 texels, tiled 256 times each way
  // on a ground plane 400 units deep seen at a grazing angle: squares 0.05
  // units wide, 10 to a pixel across in row 61 (110 units away) and 4.5 in
  // row 64 (37 units), hundreds down.
  const int n = 256;
  std::vector<float> px(size_t(n * n));
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x) px[size_t(y * n + x)] = ((x / 8 + y / 8) % 2) ? 1.0f : 0.0f;
  writeImage(dir / "checker.exr", n, n, 1, px);
  auto images = render(
      "MakeTexture \"" + (dir / "checker.exr") + "\" \"" + (dir / "checker.tx") +
      "\" \"periodic\" \"periodic\" \"box\" 1 1\n"
      "Option \"searchpath\" \"texture\" [\"" + dir.str() + "\"]\nFormat 160 120 1\n"
      "Projection \"perspective\" \"fov\" 40\nPixelSamples 3 3\n"
      "WorldBegin\nLightSource \"ambientlight\" 1 \"intensity\" 1\n"
      "Surface \"paintedplastic\" \"Ka\" 1 \"Kd\" 0 \"Ks\" 0 \"texturename\" \"checker.tx\"\n"
      "Translate 0 -1 0\n"
      "Patch \"bilinear\" \"P\" [-200 0 400  200 0 400  -200 0 1  200 0 1] \"st\" [0 0 256 0 0 256 256 256]\n"
      "WorldEnd\n");
  ASSERT_EQ(images.size(), 1u);
  const FilmImage& im = images[0];
  // The horizon is at row 60.
  double worstMean = 0, worstPixel = 0;
  for (int y = 61; y <= 64; ++y) {
    double mean = 0;
    for (int x = 0; x < 160; ++x) {
      const double v = channel(im, x, y, 0) / std::max(1e-6f, channel(im, x, y, 3));
      mean += v / 160;
      worstPixel = std::max(worstPixel, std::abs(v - 0.5));
    }
    worstMean = std::max(worstMean, std::abs(mean - 0.5));
  }
  EXPECT_LT(worstMean, 0.02);   // grey
  EXPECT_LT(worstPixel, 0.08);  // no moire: no pixel strays
  // No seams between MIP levels: down the image the row means change
  // smoothly (a seam is a step between neighbouring rows).
  for (int y = 61; y < 100; ++y) {
    double a = 0, b = 0;
    for (int x = 0; x < 160; ++x) a += channel(im, x, y, 0) / 160, b += channel(im, x, y + 1, 0) / 160;
    EXPECT_LT(std::abs(a - b), 0.03) << y;
  }
}

// A square at z = 5 over a plane at z = 10, lit along +z by an orthographic
// light at the origin: the map's camera is the identity, its screen
// [-2, 2]^2. The beauty frame is seen from the same place, without the
// square: its shadow is the square's own outline, x in [-0.5, 0.5] and y
// in [0, 1] (columns 96 to 160, rows 64 to 128).
std::string shadowScene(const std::string& dir, const std::string& lookup) {
  const std::string map = dir + "/square.z", shd = dir + "/square.shd";
  const std::string camera = "Format 256 256 1\nProjection \"orthographic\"\nScreenWindow -2 2 -2 2\n";
  const std::string plane = "Patch \"bilinear\" \"P\" [-2 2 10  2 2 10  -2 -2 10  2 -2 10]\n";
  return "FrameBegin 1\n" + camera + "PixelSamples 1 1\nPixelFilter \"box\" 1 1\n"
         "Display \"" + map + "\" \"zfile\" \"z\"\nWorldBegin\n"
         "Patch \"bilinear\" \"P\" [-0.5 1 5  0.5 1 5  -0.5 0 5  0.5 0 5]\n" + plane +
         "WorldEnd\nFrameEnd\n"
         "MakeShadow \"" + map + "\" \"" + shd + "\"\n"
         "FrameBegin 2\n" + camera + "PixelSamples 4 4\nPixelFilter \"box\" 1 1\nWorldBegin\n"
         "LightSource \"shadowdistant\" 1 \"shadowname\" \"" + shd + "\" " + lookup + "\n"
         "Surface \"matte\" \"Ka\" 0 \"Kd\" 1\n" + plane + "WorldEnd\nFrameEnd\n";
}

// The mean over rows 72-119 (the square's middle) of column x's red.
double columnMean(const FilmImage& im, int x) {
  double m = 0;
  for (int y = 72; y < 120; ++y) m += channel(im, x, y, 0) / 48.0;
  return m;
}

TEST(ShadowImage, ASquaresShadowLandsWhereTheProjectionSays) {
  Scratch dir;
  std::vector<std::string> errors;
  auto images = render(shadowScene(dir.str(), ""), &errors);
  ASSERT_EQ(images.size(), 2u);
  EXPECT_TRUE(errors.empty()) << errors.front();
  const FilmImage& im = images[1];
  // x = -0.5 and 0.5 are columns 96 and 160: dark between, lit outside.
  EXPECT_NEAR(channel(im, 128, 96, 0), 0.0f, 1e-6);
  EXPECT_NEAR(channel(im, 20, 96, 0), 1.0f, 1e-4);
  EXPECT_NEAR(channel(im, 128, 200, 0), 1.0f, 1e-4);
  for (int x = 97; x <= 158; ++x) EXPECT_LT(columnMean(im, x), 0.02) << x;
  for (int x : {90, 94, 162, 166}) EXPECT_GT(columnMean(im, x), 0.98) << x;
  // Rows likewise: y = 1 and 0 are rows 64 and 128.
  auto rowMean = [&](int y) {
    double m = 0;
    for (int x = 100; x < 156; ++x) m += channel(im, x, y, 0) / 56;
    return m;
  };
  for (int y : {58, 62, 130, 134}) EXPECT_GT(rowMean(y), 0.98) << y;
  for (int y : {66, 96, 126}) EXPECT_LT(rowMean(y), 0.02) << y;
}

TEST(ShadowImage, BlurGivesThePenumbraItsWidth) {
  Scratch dir;
  // blur 0.05 of a 256-texel map: a box 12.8 texels wide, which the
  // straight edge turns into a linear ramp 12.8 pixels wide (the map and
  // the image share their pixels), centred on the edge.
  auto images = render(shadowScene(dir.str(), "\"uniform float blur\" 0.05 \"uniform float samples\" 64"));
  ASSERT_EQ(images.size(), 2u);
  const FilmImage& im = images[1];
  // Where the right edge's ramp crosses 10%, 50% and 90% of the light.
  auto crossing = [&](double level) {
    for (int x = 140; x < 190; ++x) {
      const double a = columnMean(im, x), b = columnMean(im, x + 1);
      if (a < level && b >= level) return x + 0.5 + (level - a) / (b - a);
    }
    return -1.0;
  };
  const double x10 = crossing(0.1), x50 = crossing(0.5), x90 = crossing(0.9);
  EXPECT_NEAR(x50, 160.0, 1.0);
  // A 12.8-pixel ramp spans 10.2 pixels from 10% to 90%; the texel of the
  // footprint and the pixel filter soften its ends by about one more.
  EXPECT_NEAR(x90 - x10, 10.24, 1.5);
}

TEST(ShadowImage, NoAcneOnASphereAtTheDefaultBias) {
  Scratch dir;
  // A spot light's map of a sphere, then the sphere lit by it from the
  // light's side, with and without the map: where the sphere faces the
  // light, the map must change nothing.
  const std::string map = dir / "sphere.z", shd = dir / "sphere.shd";
  const std::string light = "Projection \"perspective\" \"fov\" 40\nFormat 256 256 1\n"
                            "Translate 0 0 6\n";
  const std::string sphere = "Sphere 1.5 -1.5 1.5 360\n";
  std::vector<std::string> errors;
  auto beauty = [&](const std::string& shadowname) {
    return "FrameBegin 2\nFormat 128 128 1\nProjection \"perspective\" \"fov\" 40\nPixelSamples 3 3\n"
           "Rotate -25 0 1 0\nTranslate 0 0 6\nWorldBegin\n"
           "LightSource \"shadowspot\" 1 \"from\" [0 0 -6] \"to\" [0 0 0] \"coneangle\" 0.6 \"intensity\" 36 "
           "\"shadowname\" \"" + shadowname + "\"\n"
           "Surface \"matte\" \"Ka\" 0 \"Kd\" 1\n" + sphere + "WorldEnd\nFrameEnd\n";
  };
  auto images = render("FrameBegin 1\n" + light + "PixelSamples 1 1\nPixelFilter \"box\" 1 1\n"
                       "Display \"" + map + "\" \"zfile\" \"z\"\nWorldBegin\n" + sphere +
                       "WorldEnd\nFrameEnd\nMakeShadow \"" + map + "\" \"" + shd + "\"\n" + beauty(shd) +
                       beauty(""), &errors);
  ASSERT_EQ(images.size(), 3u);
  EXPECT_TRUE(errors.empty()) << errors.front();  // the map was made and read
  int lit = 0, acne = 0;
  for (int y = 0; y < 128; ++y)
    for (int x = 0; x < 128; ++x) {
      const float with = channel(images[1], x, y, 0), without = channel(images[2], x, y, 0);
      if (without < 0.2f) continue;  // the terminator and beyond: grazing light
      ++lit;
      if (with < without * 0.99f) ++acne;
    }
  EXPECT_GT(lit, 1500);
  EXPECT_EQ(acne, 0) << "of " << lit << " lit pixels";
}

}  // namespace
}  // namespace reyes

namespace reyes {
namespace {

std::string fileText(const std::string& path) {
  std::ifstream in(path);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

TEST(ShadowImage, ShadowPointTakesTheMapOfTheFaceItsRayLeavesBy) {
  Scratch dir;
  // A point light at the origin; its +z face's map (a 90-degree camera
  // looking along +z: the identity) sees a square at z = 2, x and y in
  // [-0.5, 0.5], whose shadow on the plane z = 4 is x and y in [-1, 1].
  const std::string map = dir / "pz.z", shd = dir / "pz.shd";
  const std::string plane = "Patch \"bilinear\" \"P\" [-2 2 4  2 2 4  -2 -2 4  2 -2 4]\n";
  auto beauty = [&](const std::string& face) {
    return "FrameBegin 2\nFormat 128 128 1\nProjection \"orthographic\"\nScreenWindow -2 2 -2 2\nPixelSamples 2 2\n"
           "WorldBegin\nLightSource \"shadowpoint\" 1 \"intensity\" 16 \"" + face + "\" \"" + shd + "\"\n"
           "Surface \"matte\" \"Ka\" 0 \"Kd\" 1\n" + plane + "WorldEnd\nFrameEnd\n";
  };
  std::vector<std::string> errors;
  auto images = render("FrameBegin 1\nFormat 128 128 1\nProjection \"perspective\" \"fov\" 90\nPixelSamples 1 1\n"
                       "PixelFilter \"box\" 1 1\nDisplay \"" + map + "\" \"zfile\" \"z\"\nWorldBegin\n"
                       "Patch \"bilinear\" \"P\" [-0.5 0.5 2  0.5 0.5 2  -0.5 -0.5 2  0.5 -0.5 2]\n" + plane +
                       "WorldEnd\nFrameEnd\nMakeShadow \"" + map + "\" \"" + shd + "\"\n" +
                       beauty("string sfpz") + beauty("string sfnz"), &errors);
  ASSERT_EQ(images.size(), 3u);
  EXPECT_TRUE(errors.empty()) << errors.front();
  // World x (and y) to columns (rows): (x + 2) * 32.
  const FilmImage &pz = images[1], &nz = images[2];
  for (int x : {40, 64, 88}) EXPECT_LT(channel(pz, x, 64, 0), 0.01f) << x;  // |x| < 0.75: in shadow
  for (int x : {8, 28, 100, 120}) {                                         // |x| > 1.1: lit, as with no map
    EXPECT_GT(channel(pz, x, 64, 0), 0.3f) << x;
    EXPECT_NEAR(channel(pz, x, 64, 0), channel(nz, x, 64, 0), 1e-6) << x;
  }
  // The -z face's map is never looked up for rays along +z.
  EXPECT_GT(channel(nz, 64, 64, 0), 0.9f);
}

TEST(ShadowImage, TheVaseRendersItsShadowPassesThenItsBeautyFrame) {
  const std::string path = std::string(NETREYES_SHARED_SCENES) + "/aqsis/testing/regression/RIBs/Scenes/vase.rib";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " is not there";
  Scratch dir;
  std::filesystem::current_path(dir.str());  // its displays and maps are written here
  std::string rib = fileText(path);
  // Read as text, not from its folder: its relative shader path ("dented"
  // for the teapot) is made absolute.
  const std::string shaderPath = "\"../../shaders:&\"";
  ASSERT_NE(rib.find(shaderPath), std::string::npos);
  // Appended, not "\"" + string: GCC 12 warns falsely (-Wrestrict) on that.
  std::string absolute = "\"";
  absolute += (std::filesystem::path(path).parent_path() / "../../shaders").string();
  absolute += ":&\"";
  rib.replace(rib.find(shaderPath), shaderPath.size(), absolute);
  std::vector<std::string> messages;
  auto images = render(rib, &messages);
  ASSERT_EQ(images.size(), 3u);
  for (const std::string& m : messages) EXPECT_EQ(m.find("error"), std::string::npos) << m;
  for (const char* f : {"shad1.map", "shad2.map", "vase.tif"}) EXPECT_TRUE(std::filesystem::exists(dir / f)) << f;
  // The same frame without its maps: the shadows are what darkens it.
  for (const char* map : {"\"shadowname\" [\"shad1.map\"]", "\"shadowname\" [\"shad2.map\"]"})
    rib.replace(rib.find(map), std::string(map).size(), "");
  auto unshadowed = render(rib);
  ASSERT_EQ(unshadowed.size(), 3u);
  const FilmImage &a = images[2], &b = unshadowed[2];
  int darker = 0, lighter = 0;
  for (size_t p = 0; p < a.rgba.size() / 4; ++p) {
    const float with = a.rgba[p * 4] + a.rgba[p * 4 + 1] + a.rgba[p * 4 + 2];
    const float without = b.rgba[p * 4] + b.rgba[p * 4 + 1] + b.rgba[p * 4 + 2];
    darker += with < 0.8f * without;
    lighter += with > without + 1e-5f;
  }
  EXPECT_GT(darker, int(a.rgba.size() / 4 / 50));  // over 2% of the picture is in shadow
  EXPECT_EQ(lighter, 0);                           // a shadow only takes light away
}

}  // namespace
}  // namespace reyes
