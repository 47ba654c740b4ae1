// The direct writers (OpenEXR, libtiff, libpng) write the image OpenImageIO
// wrote: read back through OpenImageIO, the same windows, channels, storage
// types and pixel values, for every format and type image_writer_test.cpp
// covers and more.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iterator>
#include <random>

#include "core/io/image_file_module.h"
#include "core/io/image_writer.h"
#include "core/io/io_test_util.h"
#include "core/io/quantize.h"

namespace reyes {
namespace {

using namespace reyes::testing;

const QuantizeSpec kFloat{0, 0, 0, 0};
const QuantizeSpec k8{255, 0, 255, 0.5f};
const QuantizeSpec k16{65535, 0, 65535, 0.5f};

struct Case {
  Case(std::string name, std::vector<std::string> channels, QuantizeSpec colour, QuantizeSpec depth = kFloat,
       std::string exrPixelType = "float", std::string compression = "", bool crop = false)
      : name(std::move(name)),
        channels(std::move(channels)),
        colour(colour),
        depth(depth),
        exrPixelType(std::move(exrPixelType)),
        compression(std::move(compression)),
        crop(crop) {}
  std::string name;  // the file name: its extension picks the format
  std::vector<std::string> channels;
  QuantizeSpec colour, depth;
  std::string exrPixelType, compression;
  bool crop;  // a data window inside a larger display window
};
// Names the case in test output.
void PrintTo(const Case& c, std::ostream* os) { *os << c.name; }

// Premultiplied colour under alpha in [0, 1] (some pixels transparent, some
// opaque), values beyond [0, 1], beyond half's range and below its normal
// range, and a large depth: every code path of the quantizers, of half
// rounding and of PNG's division by alpha.
ImageBuffer testImage(const Case& c) {
  ImageBuffer img(37, 41, c.channels);  // more than one strip (32 rows) and zip block (16)
  if (c.crop) {
    img.x = 5;
    img.y = 3;
    img.fullWidth = 50;
    img.fullHeight = 60;
  }
  std::mt19937 random(7);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  const int a = img.channelIndex("A");
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) {
      const float alpha = x % 5 == 0 ? 0.0f : x % 5 == 1 ? 1.0f : unit(random);
      const float scale = y % 7 == 3 ? 1e5f : y % 7 == 4 ? 1e-6f : y % 7 == 5 ? -3.0f : 1.0f;
      for (size_t k = 0; k < img.channelCount(); ++k) {
        float v = (unit(random) * 1.2f - 0.1f) * scale * (a >= 0 ? alpha : 1.0f);
        if (img.channels[k] == "A") v = alpha;
        if (img.channels[k] == "Z") v = 1.0f + 1000.0f * unit(random);
        img.at(x, y, int(k)) = v;
      }
    }
  return img;
}

// Written in bands, as the film streams rows.
void write(const std::string& path, const Case& c, const ImageBuffer& img, const char* module) {
  ImageWriteOptions options;
  options.halfFloat = c.exrPixelType == "half";
  options.compression = c.compression;
  options.writerModule = module;
  const ImageFormat format = imageFormatFor("file", path);
  ImageStream stream(path, format, img, quantizeForChannels(img.channels, c.colour, c.depth), options);
  for (int y0 = 0; y0 < img.height; y0 += 13) {
    const int y1 = std::min(img.height, y0 + 13);
    ImageBuffer rows(img.width, y1 - y0, img.channels);
    rows.x = img.x;
    rows.y = img.y + y0;
    rows.fullWidth = img.fullWidth;
    rows.fullHeight = img.fullHeight;
    std::copy(img.pixels.begin() + std::ptrdiff_t(size_t(y0) * size_t(img.width) * img.channelCount()),
              img.pixels.begin() + std::ptrdiff_t(size_t(y1) * size_t(img.width) * img.channelCount()),
              rows.pixels.begin());
    stream.write(rows);
  }
  stream.commit();
}

void expectSameImage(const std::string& direct, const std::string& oiio, bool png) {
  const ReadImage a = readImage(direct, png), b = readImage(oiio, png);
  const OIIO::ImageSpec &s = a.spec, &t = b.spec;
  EXPECT_EQ(s.width, t.width);
  EXPECT_EQ(s.height, t.height);
  EXPECT_EQ(s.x, t.x);
  EXPECT_EQ(s.y, t.y);
  EXPECT_EQ(s.full_x, t.full_x);
  EXPECT_EQ(s.full_y, t.full_y);
  EXPECT_EQ(s.full_width, t.full_width);
  EXPECT_EQ(s.full_height, t.full_height);
  EXPECT_EQ(s.nchannels, t.nchannels);
  EXPECT_EQ(s.channelnames, t.channelnames);
  EXPECT_EQ(s.alpha_channel, t.alpha_channel);
  EXPECT_EQ(s.z_channel, t.z_channel);
  EXPECT_EQ(s.format, t.format);
  EXPECT_EQ(s.channelformats, t.channelformats);
  EXPECT_EQ(s.get_string_attribute("compression"), t.get_string_attribute("compression"));
  EXPECT_EQ(s.get_string_attribute("Software"), t.get_string_attribute("Software"));
  ASSERT_EQ(a.floats.size(), b.floats.size());
  size_t differ = 0;
  for (size_t i = 0; i < a.floats.size(); ++i) differ += std::memcmp(&a.floats[i], &b.floats[i], sizeof(float)) != 0;
  EXPECT_EQ(differ, 0u) << "of " << a.floats.size() << " values";
  EXPECT_TRUE(a.native == b.native);
}

class DirectWriter : public ::testing::TestWithParam<Case> {};

TEST_P(DirectWriter, WritesTheImageOpenImageIoWrote) {
  const Case& c = GetParam();
  const std::string ext = c.name.substr(c.name.find('.'));
  const ImageFormat format = imageFormatFor("file", c.name);
  const std::string module = imageFileModuleFor(format, c.compression);
  ASSERT_NE(module, "libreyes_oiio.so") << c.name << " has a direct writer";
  ScratchDir dir;
  const ImageBuffer img = testImage(c);
  write(dir / ("direct" + ext), c, img, nullptr);
  write(dir / ("oiio" + ext), c, img, "libreyes_oiio.so");
  expectSameImage(dir / ("direct" + ext), dir / ("oiio" + ext), format == ImageFormat::PNG);
}

const std::vector<std::string> kRGBA{"R", "G", "B", "A"}, kRGBAZ{"R", "G", "B", "A", "Z"}, kRGB{"R", "G", "B"};

INSTANTIATE_TEST_SUITE_P(
    AllFormats, DirectWriter,
    ::testing::Values(
        // OpenEXR: floats, half, quantized (code / scale floats), crops, every compression.
        Case{"float.exr", kRGBAZ, kFloat}, Case{"half.exr", kRGBAZ, kFloat, kFloat, "half"},
        Case{"half-z16.exr", kRGBAZ, kFloat, k16, "half"}, Case{"quantized.exr", kRGBA, k8},
        Case{"crop.exr", kRGBA, kFloat, kFloat, "float", "", true}, Case{"a.exr", {"A"}, kFloat},
        Case{"z.exr", {"Z"}, kFloat}, Case{"none.exr", kRGBA, kFloat, kFloat, "float", "none"},
        Case{"rle.exr", kRGBA, kFloat, kFloat, "float", "rle"},
        Case{"zips.exr", kRGBA, kFloat, kFloat, "float", "zips"},
        Case{"zip2.exr", kRGBA, kFloat, kFloat, "float", "zip:2"},
        Case{"zip9.exr", kRGBA, kFloat, kFloat, "float", "zip:9"},
        Case{"piz.exr", kRGBA, kFloat, kFloat, "half", "piz"},
        Case{"pxr24.exr", kRGBAZ, kFloat, kFloat, "float", "pxr24"},
        Case{"b44.exr", kRGBA, kFloat, kFloat, "half", "b44"}, Case{"b44a.exr", kRGBA, kFloat, kFloat, "half", "b44a"},
        Case{"unknown.exr", kRGBA, kFloat, kFloat, "float", "bogus"},
        // TIFF: 8, 16, 32-bit and signed integers, floats, mixed types as float,
        // every channel layout a Display mode makes, crops, compressions.
        Case{"rgba8.tif", kRGBA, k8}, Case{"rgb8.tif", kRGB, {255, 0, 255, 0}}, Case{"rgba16.tif", kRGBA, k16},
        Case{"rgb32.tif", kRGB, {1e6f, 0, 1e6f, 0.5f}}, Case{"int8.tif", kRGB, {100, -128, 127, 0.5f}},
        Case{"int16.tif", kRGB, {1000, -1000, 1000, 0.5f}}, Case{"int32.tif", kRGB, {1e6f, -1e6f, 1e6f, 0.5f}},
        Case{"float.tif", kRGBA, kFloat}, Case{"mixed.tif", kRGBAZ, k8}, Case{"a.tif", {"A"}, k8},
        Case{"az.tif", {"A", "Z"}, k8}, Case{"z.tif", {"Z"}, kFloat}, Case{"rgbz.tif", {"R", "G", "B", "Z"}, kFloat},
        Case{"crop.tif", kRGBA, k8, kFloat, "float", "", true}, Case{"none.tif", kRGBA, k8, kFloat, "float", "none"},
        Case{"lzw.tif", kRGBA, k16, kFloat, "float", "lzw"}, Case{"lzwf.tif", kRGBA, kFloat, kFloat, "float", "lzw"},
        Case{"packbits.tif", kRGBA, k8, kFloat, "float", "packbits"},
        Case{"zip9.tif", kRGBA, k8, kFloat, "float", "zip:9"}, Case{"unknown.tif", kRGBA, k8, kFloat, "float", "bogus"},
        // PNG: 8 and 16 bits, unassociated alpha, grey, crops (oFFs), compressions.
        Case{"rgba8.png", kRGBA, k8}, Case{"rgba16.png", kRGBA, k16}, Case{"rgb8.png", kRGB, k8},
        Case{"a.png", {"A"}, k8}, Case{"crop.png", kRGBA, k16, kFloat, "float", "", true},
        Case{"none.png", kRGBA, k8, kFloat, "float", "none"}, Case{"rle.png", kRGBA, k8, kFloat, "float", "rle"}),
    [](const ::testing::TestParamInfo<Case>& info) {
      std::string name = info.param.name;
      for (char& ch : name)
        if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
      return name;
    });

TEST(DirectWriter, OpenImageIoWritesOnlyWhatHasNoDirectWriter) {
  EXPECT_STREQ(imageFileModuleFor(ImageFormat::OpenEXR, "zip:1"), "libreyes_exr.so");
  EXPECT_STREQ(imageFileModuleFor(ImageFormat::TIFF, "zip"), "libreyes_tiff.so");
  EXPECT_STREQ(imageFileModuleFor(ImageFormat::PNG, ""), "libreyes_png.so");
  EXPECT_STREQ(imageFileModuleFor(ImageFormat::JPEG, "jpeg:98"), "libreyes_oiio.so");
  EXPECT_STREQ(imageFileModuleFor(ImageFormat::TIFF, "jpeg:90"), "libreyes_oiio.so");
  EXPECT_STREQ(imageFileModuleFor(ImageFormat::TIFF, "ccittrle"), "libreyes_oiio.so");
  EXPECT_STREQ(imageFileModuleFor(ImageFormat::OpenEXR, "dwaa:45"), "libreyes_oiio.so");
  EXPECT_STREQ(imageFileModuleFor(ImageFormat::OpenEXR, "DWAB"), "libreyes_oiio.so");
}

std::string readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

TEST(DirectWriter, OpenExrFilesAreTheSameOnAnyNumberOfEncodeThreads) {
  // 300 rows of 256 pixels: 19 zip chunks, 1.2 MB, compressed on up to 3 threads at once.
  ScratchDir dir;
  const Case c("threads.exr", kRGBA, kFloat);
  ImageBuffer img(256, 300, kRGBA);
  for (size_t i = 0; i < img.pixels.size(); ++i) img.pixels[i] = float(i % 977) / 977.0f;
  std::vector<std::string> files;
  for (int threads : {3, 1}) {
    setImageEncodeThreads(threads);
    const std::string path = dir / (std::to_string(threads) + c.name);
    write(path, c, img, nullptr);
    files.push_back(readFile(path));
  }
  EXPECT_EQ(files[0], files[1]);
  EXPECT_GT(files[0].size(), 1000u);
}

TEST(DirectWriter, DwaCompressedOpenExrGoesThroughOpenImageIo) {
  ScratchDir dir;
  ImageBuffer img(40, 40, kRGBA);
  for (float& v : img.pixels) v = 0.25f;
  for (const char* compression : {"dwaa:45", "dwab"}) {
    ImageWriteOptions options;
    options.compression = compression;
    options.halfFloat = true;
    writeImage(dir / "d.exr", "openexr", img, std::vector<QuantizeSpec>(4, kFloat), options);
    const ReadImage r = readImage(dir / "d.exr");
    EXPECT_EQ(r.spec.get_string_attribute("compression"), std::string(compression).substr(0, 4)) << compression;
    EXPECT_NEAR(r.floats[0], 0.25f, 0.01f);
  }
}

TEST(DirectWriter, JpegCompressedTiffGoesThroughOpenImageIo) {
  ScratchDir dir;
  ImageBuffer img(16, 16, {"R", "G", "B"});
  for (float& v : img.pixels) v = 0.5f;
  ImageWriteOptions options;
  options.compression = "jpeg";
  writeImage(dir / "j.tif", "tiff", img, std::vector<QuantizeSpec>(3, {255, 0, 255, 0}), options);
  const ReadImage r = readImage(dir / "j.tif");
  EXPECT_EQ(r.spec.get_string_attribute("compression"), "jpeg");
  EXPECT_NEAR(r.floats[0], 0.5f, 0.02f);
}

}  // namespace
}  // namespace reyes
