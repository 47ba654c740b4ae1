#include "core/io/image_writer.h"

#include <cmath>
#include <cstring>
#include <filesystem>

#include <gtest/gtest.h>

#include "core/io/io_test_util.h"
#include "core/io/quantize.h"
#include "core/util/diagnostics.h"

namespace reyes {
namespace {

using namespace reyes::testing;

const QuantizeSpec kFloat{0, 0, 0, 0};
const QuantizeSpec k8NoDither{255, 0, 255, 0};
const QuantizeSpec k8{255, 0, 255, 0.5f};
const QuantizeSpec k16NoDither{65535, 0, 65535, 0};

// A deterministic test pattern, including values outside [0, 1].
ImageBuffer pattern(int w, int h, std::vector<std::string> channels) {
  ImageBuffer img(w, h, std::move(channels));
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      for (size_t c = 0; c < img.channelCount(); ++c) {
        float v = float(std::sin(0.37 * x + 1.3 * y + 2.1 * double(c))) * 0.6f + 0.5f;  // [-0.1, 1.1]
        if (img.channels[c] == "Z") v = 1.0f + float(x) * 10.5f + float(y) * 0.001f;
        if (img.channels[c] == "A") v = 1.0f;
        img.at(x, y, int(c)) = v;
      }
  return img;
}

std::vector<QuantizeSpec> all(const QuantizeSpec& q, size_t n) { return std::vector<QuantizeSpec>(n, q); }

TEST(ImageWriter, OpenExrFloatRoundTripIsExact) {
  ScratchDir dir;
  ImageBuffer img = pattern(7, 5, {"R", "G", "B", "A", "Z"});
  img.at(2, 3, 0) = -12345.678f;
  img.at(3, 1, 1) = 1e-20f;
  writeImage(dir / "out.exr", "openexr", img, all(kFloat, 5));
  const ReadImage r = readImage(dir / "out.exr");
  ASSERT_EQ(r.spec.width, 7);
  ASSERT_EQ(r.spec.height, 5);
  ASSERT_EQ(r.spec.nchannels, 5);
  EXPECT_EQ(r.spec.channelnames, (std::vector<std::string>{"R", "G", "B", "A", "Z"}));
  EXPECT_EQ(r.spec.alpha_channel, 3);
  EXPECT_EQ(r.spec.z_channel, 4);
  EXPECT_EQ(r.spec.format, OIIO::TypeDesc::FLOAT);
  ASSERT_EQ(r.floats.size(), img.pixels.size());
  for (size_t i = 0; i < img.pixels.size(); ++i) ASSERT_EQ(r.floats[i], img.pixels[i]) << i;
}

// Rows [y0, y1) of an image, as the film streams them.
ImageBuffer rowsOf(const ImageBuffer& img, int y0, int y1) {
  ImageBuffer rows(img.width, y1 - y0, img.channels);
  rows.x = img.x;
  rows.y = img.y + y0;
  rows.fullWidth = img.fullWidth;
  rows.fullHeight = img.fullHeight;
  std::copy(img.pixels.begin() + std::ptrdiff_t(size_t(y0) * size_t(img.width) * img.channelCount()),
            img.pixels.begin() + std::ptrdiff_t(size_t(y1) * size_t(img.width) * img.channelCount()),
            rows.pixels.begin());
  return rows;
}

TEST(ImageStream, BandsOfRowsWriteTheSameFileAsTheWholeImage) {
  // Dithered 8-bit TIFF and float EXR, in bands of uneven height.
  ScratchDir dir;
  const ImageBuffer img = pattern(9, 11, {"R", "G", "B", "A"});
  for (const char* name : {"out.tif", "out.exr"}) {
    const bool exr = std::string(name) == "out.exr";
    const auto q = all(exr ? kFloat : k8, 4);
    writeImage(dir / (std::string("whole-") + name), exr ? "openexr" : "tiff", img, q);
    ImageStream stream(dir / name, exr ? ImageFormat::OpenEXR : ImageFormat::TIFF, img, q);
    for (auto [y0, y1] : {std::pair{0, 4}, {4, 5}, {5, 11}}) stream.write(rowsOf(img, y0, y1));
    // Nothing is visible before commit().
    EXPECT_FALSE(std::filesystem::exists(dir / name));
    stream.commit();
    const ReadImage a = readImage(dir / (std::string("whole-") + name)), b = readImage(dir / name);
    EXPECT_TRUE(a.native == b.native) << name;
    EXPECT_TRUE(a.floats == b.floats) << name;
  }
}

TEST(ImageStream, RefusesRowsOutOfOrderAndLeavesNothingWhenAbandoned) {
  ScratchDir dir;
  const ImageBuffer img = pattern(6, 6, {"R", "G", "B"});
  {
    ImageStream stream(dir / "a.exr", ImageFormat::OpenEXR, img, all(kFloat, 3));
    stream.write(rowsOf(img, 0, 2));
    EXPECT_THROW(stream.write(rowsOf(img, 3, 4)), std::runtime_error);  // row 2 skipped
    EXPECT_THROW(stream.commit(), std::runtime_error);                  // rows missing
  }
  {
    ImageStream stream(dir / "b.exr", ImageFormat::OpenEXR, img, all(kFloat, 3));
    stream.write(rowsOf(img, 0, 3));
  }  // destroyed without commit()
  EXPECT_TRUE(dir.entries().empty());  // neither the targets nor temporaries
}

TEST(ImageWriter, OpenExrHalfAndQuantizedChannels) {
  ScratchDir dir;
  ImageBuffer img(4, 2, {"R", "G", "B", "A", "Z"});
  for (size_t i = 0; i < img.pixels.size(); ++i) img.pixels[i] = float(i % 8) * 0.125f;  // exact in half
  ImageWriteOptions opts;
  opts.halfFloat = true;
  // Colour floats (stored half), depth quantized to 16 bits (stored as float code / 65535).
  std::vector<QuantizeSpec> q = all(kFloat, 5);
  q[4] = k16NoDither;
  writeImage(dir / "half.exr", "file", img, q, opts);
  const ReadImage r = readImage(dir / "half.exr");
  ASSERT_EQ(r.spec.channelformats.size(), 5u);
  EXPECT_EQ(r.spec.channelformats[0], OIIO::TypeDesc::HALF);
  EXPECT_EQ(r.spec.channelformats[4], OIIO::TypeDesc::FLOAT);
  for (int p = 0; p < 8; ++p) {
    for (int c = 0; c < 4; ++c) EXPECT_EQ(r.floats[size_t(p * 5 + c)], img.pixels[size_t(p * 5 + c)]);
    const double code = std::floor(65535.0 * img.pixels[size_t(p * 5 + 4)] + 0.5);
    EXPECT_FLOAT_EQ(r.floats[size_t(p * 5 + 4)], float(code / 65535.0));
  }
}

TEST(ImageWriter, OpenExrCropDataWindow) {
  ScratchDir dir;
  ImageBuffer img = pattern(5, 3, {"R", "G", "B", "A"});
  img.x = 2;
  img.y = 4;
  img.fullWidth = 16;
  img.fullHeight = 12;
  writeImage(dir / "crop.exr", "openexr", img, all(kFloat, 4));
  const ReadImage r = readImage(dir / "crop.exr");
  EXPECT_EQ(r.spec.x, 2);
  EXPECT_EQ(r.spec.y, 4);
  EXPECT_EQ(r.spec.width, 5);
  EXPECT_EQ(r.spec.height, 3);
  EXPECT_EQ(r.spec.full_x, 0);
  EXPECT_EQ(r.spec.full_y, 0);
  EXPECT_EQ(r.spec.full_width, 16);
  EXPECT_EQ(r.spec.full_height, 12);
  for (size_t i = 0; i < img.pixels.size(); ++i) ASSERT_EQ(r.floats[i], img.pixels[i]) << i;
}

TEST(ImageWriter, DitherUsesFullImagePositions) {
  // The same pixel quantizes the same in a crop window as in the whole image.
  ScratchDir dir;
  ImageBuffer full = pattern(8, 6, {"R", "G", "B"});
  ImageBuffer crop(3, 2, {"R", "G", "B"});
  crop.x = 4;
  crop.y = 3;
  crop.fullWidth = 8;
  crop.fullHeight = 6;
  for (int y = 0; y < 2; ++y)
    for (int x = 0; x < 3; ++x)
      for (int c = 0; c < 3; ++c) crop.at(x, y, c) = full.at(x + 4, y + 3, c);
  writeImage(dir / "full.tif", "tiff", full, all(k8, 3));
  writeImage(dir / "crop.tif", "tiff", crop, all(k8, 3));
  const ReadImage a = readImage(dir / "full.tif"), b = readImage(dir / "crop.tif");
  ASSERT_EQ(b.spec.x, 4);
  for (int y = 0; y < 2; ++y)
    for (int x = 0; x < 3; ++x)
      for (int c = 0; c < 3; ++c)
        EXPECT_EQ(b.native[size_t((y * 3 + x) * 3 + c)], a.native[size_t(((y + 3) * 8 + x + 4) * 3 + c)]);
}

TEST(ImageWriter, TiffEightBitExactValues) {
  ScratchDir dir;
  const ImageBuffer img = pattern(9, 4, {"R", "G", "B", "A"});
  writeImage(dir / "a.tif", "tiff", img, all(k8NoDither, 4));
  const ReadImage r = readImage(dir / "a.tif");
  ASSERT_EQ(r.spec.format, OIIO::TypeDesc::UINT8);
  ASSERT_EQ(r.native.size(), img.pixels.size());
  EXPECT_EQ(r.spec.alpha_channel, 3);
  for (size_t i = 0; i < img.pixels.size(); ++i) {
    const double want = std::clamp(std::floor(255.0 * img.pixels[i] + 0.5), 0.0, 255.0);
    ASSERT_EQ(r.native[i], uint8_t(want)) << i << " value " << img.pixels[i];
  }
}

TEST(ImageWriter, TiffDitherStaysWithinOneCodeAndIsReproducible) {
  ScratchDir dir;
  const ImageBuffer img = pattern(32, 16, {"R", "G", "B"});
  writeImage(dir / "d1.tif", "tiff", img, all(k8, 3));
  writeImage(dir / "d2.tif", "tiff", img, all(k8, 3));
  const ReadImage r = readImage(dir / "d1.tif");
  int differsFromPlainRounding = 0;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x)
      for (int c = 0; c < 3; ++c) {
        const size_t i = (size_t(y) * size_t(img.width) + size_t(x)) * 3 + size_t(c);
        const double exact = std::clamp(255.0 * img.pixels[i], 0.0, 255.0);
        EXPECT_LE(std::abs(double(r.native[i]) - exact), 1.0) << i;
        EXPECT_EQ(r.native[i], quantizeValue(img.pixels[i], k8, ditherNoise(x, y, c)));
        differsFromPlainRounding += r.native[i] != uint8_t(std::floor(exact + 0.5));
      }
  EXPECT_GT(differsFromPlainRounding, 0);  // the dither does something
  EXPECT_EQ(fileContents(dir / "d1.tif"), fileContents(dir / "d2.tif"));
}

TEST(ImageWriter, TiffSixteenBitAndFloat) {
  ScratchDir dir;
  const ImageBuffer img = pattern(5, 5, {"R", "G", "B"});
  writeImage(dir / "16.tif", "tiff", img, all(k16NoDither, 3));
  const ReadImage r16 = readImage(dir / "16.tif");
  ASSERT_EQ(r16.spec.format, OIIO::TypeDesc::UINT16);
  for (size_t i = 0; i < img.pixels.size(); ++i) {
    uint16_t got;
    std::memcpy(&got, &r16.native[i * 2], 2);
    EXPECT_EQ(got, uint16_t(std::clamp(std::floor(65535.0 * img.pixels[i] + 0.5), 0.0, 65535.0))) << i;
  }
  writeImage(dir / "f.tif", "tiff", img, all(kFloat, 3));
  const ReadImage rf = readImage(dir / "f.tif");
  ASSERT_EQ(rf.spec.format, OIIO::TypeDesc::FLOAT);
  for (size_t i = 0; i < img.pixels.size(); ++i) ASSERT_EQ(rf.floats[i], img.pixels[i]);
}

TEST(ImageWriter, TiffMixedTypesBecomeFloat) {
  ScratchDir dir;
  const ImageBuffer img = pattern(4, 3, {"R", "G", "B", "A", "Z"});
  writeImage(dir / "rgbaz.tif", "file", img, quantizeForChannels(img.channels, k8NoDither, kFloat));
  const ReadImage r = readImage(dir / "rgbaz.tif");
  ASSERT_EQ(r.spec.format, OIIO::TypeDesc::FLOAT);
  ASSERT_EQ(r.spec.nchannels, 5);  // TIFF keeps no channel names: Z comes back as "channel4"
  EXPECT_EQ(r.spec.alpha_channel, 3);
  for (size_t p = 0; p < 12; ++p) {
    for (size_t c = 0; c < 4; ++c) {
      const double code = std::clamp(std::floor(255.0 * img.pixels[p * 5 + c] + 0.5), 0.0, 255.0);
      EXPECT_FLOAT_EQ(r.floats[p * 5 + c], float(code / 255.0));
    }
    EXPECT_EQ(r.floats[p * 5 + 4], img.pixels[p * 5 + 4]);
  }
}

TEST(ImageWriter, PngEightAndSixteenBit) {
  ScratchDir dir;
  const ImageBuffer img = pattern(6, 4, {"R", "G", "B", "A"});  // alpha 1: nothing to unpremultiply
  writeImage(dir / "a.png", "png", img, all(k8NoDither, 4));
  const ReadImage r = readImage(dir / "a.png", true);
  ASSERT_EQ(r.spec.format, OIIO::TypeDesc::UINT8);
  ASSERT_EQ(r.spec.nchannels, 4);
  for (size_t i = 0; i < img.pixels.size(); ++i)
    ASSERT_EQ(r.native[i], uint8_t(std::clamp(std::floor(255.0 * img.pixels[i] + 0.5), 0.0, 255.0))) << i;

  writeImage(dir / "b.png", "file", img, all(k16NoDither, 4));
  const ReadImage r16 = readImage(dir / "b.png", true);
  ASSERT_EQ(r16.spec.format, OIIO::TypeDesc::UINT16);
  for (size_t i = 0; i < img.pixels.size(); ++i) {
    uint16_t got;
    std::memcpy(&got, &r16.native[i * 2], 2);
    ASSERT_EQ(got, uint16_t(std::clamp(std::floor(65535.0 * img.pixels[i] + 0.5), 0.0, 65535.0))) << i;
  }
}

TEST(ImageWriter, PngStoresUnassociatedAlpha) {
  ScratchDir dir;
  ImageBuffer img(2, 1, {"R", "G", "B", "A"});
  // Premultiplied: colour (0.5, 0.25, 0) at alpha 0.5; a fully transparent pixel.
  const float px[] = {0.25f, 0.125f, 0.0f, 0.5f, 0.0f, 0.0f, 0.0f, 0.0f};
  img.pixels.assign(std::begin(px), std::end(px));
  writeImage(dir / "alpha.png", "png", img, all(k8NoDither, 4));
  const ReadImage r = readImage(dir / "alpha.png", true);
  const uint8_t want[] = {128, 64, 0, 128, 0, 0, 0, 0};
  for (size_t i = 0; i < 8; ++i) EXPECT_EQ(r.native[i], want[i]) << i;
}

TEST(ImageWriter, PngRefusesFloatsAndDepth) {
  ScratchDir dir;
  const ImageBuffer rgb = pattern(2, 2, {"R", "G", "B"});
  EXPECT_THROW(writeImage(dir / "f.png", "png", rgb, all(kFloat, 3)), std::runtime_error);
  const ImageBuffer rgbz = pattern(2, 2, {"R", "G", "B", "Z"});
  try {
    writeImage(dir / "z.png", "png", rgbz, all(k8, 4));
    ADD_FAILURE() << "wrote Z to a PNG";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("z.png"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("depth"), std::string::npos) << e.what();
  }
  EXPECT_TRUE(dir.entries().empty());
}

TEST(ImageWriter, JpegDropsAlpha) {
  ScratchDir dir;
  ImageBuffer img(8, 8, {"R", "G", "B", "A"});
  for (int y = 0; y < 8; ++y)
    for (int x = 0; x < 8; ++x) {
      img.at(x, y, 0) = 0.5f;
      img.at(x, y, 1) = 0.25f;
      img.at(x, y, 2) = 0.75f;
      img.at(x, y, 3) = 1.0f;
    }
  writeImage(dir / "a.jpg", "file", img, all(k8NoDither, 4));
  const ReadImage r = readImage(dir / "a.jpg");
  ASSERT_EQ(r.spec.nchannels, 3);
  EXPECT_NEAR(r.floats[0], 0.5f, 0.02f);
  EXPECT_NEAR(r.floats[1], 0.25f, 0.02f);
  EXPECT_NEAR(r.floats[2], 0.75f, 0.02f);
}

TEST(ImageWriter, CreatesMissingParentDirectories) {
  ScratchDir dir;
  const ImageBuffer img = pattern(3, 3, {"R", "G", "B", "A"});
  writeImage(dir / "out/sub/demo.png", "file", img, all(k8, 4));
  EXPECT_TRUE(std::filesystem::is_regular_file(dir / "out/sub/demo.png"));
  // Nothing but the image (no temporaries) is left.
  EXPECT_EQ(dir.entries(), (std::vector<std::string>{"out", "out/sub", "out/sub/demo.png"}));
}

TEST(ImageWriter, BadInputThrowsBeforeTouchingTheFileSystem) {
  ScratchDir dir;
  ImageBuffer img = pattern(3, 3, {"R", "G", "B"});
  EXPECT_THROW(writeImage(dir / "a.tif", "tiff", img, all(k8, 2)), std::runtime_error);  // wrong count
  EXPECT_THROW(writeImage(dir / "b.tif", "tiff", img, all({255, 10, 0, 0}, 3)), std::runtime_error);
  ImageBuffer short_ = img;
  short_.pixels.pop_back();
  EXPECT_THROW(writeImage(dir / "c.tif", "tiff", short_, all(k8, 3)), std::runtime_error);
  ImageBuffer outside = img;
  outside.x = 1;
  outside.fullWidth = 3;
  outside.fullHeight = 3;
  EXPECT_THROW(writeImage(dir / "d.exr", "openexr", outside, all(kFloat, 3)), std::runtime_error);
  EXPECT_THROW(writeImage(dir / "e.tif", "tiff", ImageBuffer(0, 3, {"R"}), all(k8, 1)), std::runtime_error);
  EXPECT_TRUE(dir.entries().empty());
}

TEST(ImageWriter, OptionsFromDisplayParameters) {
  ParamList params;
  Param p;
  p.name = "exrpixeltype";
  p.decl.type = ParamType::String;
  p.strings = {"half"};
  params.add(p);
  EXPECT_TRUE(imageWriteOptionsFrom(params).halfFloat);
  EXPECT_TRUE(params.params()[0].used);
  params.params()[0].strings = {"double"};
  EXPECT_THROW(imageWriteOptionsFrom(params), RibError);
  EXPECT_FALSE(imageWriteOptionsFrom(ParamList{}).halfFloat);
}

}  // namespace
}  // namespace reyes
