// libreyes_tiff.so: TIFF files through libtiff (see image_file_module.h),
// with the tags OpenImageIO wrote, so that a reader (OpenImageIO's among
// them) sees the same image: strips of 32 rows, contiguous channels, one
// sample type, the predictor with lzw and zip, alpha as associated alpha in
// ExtraSamples, the data window as XPosition/YPosition and the display
// window as Pixar's full-size tags.
#include <tiffio.h>

#include <algorithm>
#include <cstdarg>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "core/io/image_file_module.h"

namespace reyes {
namespace {

struct SampleLayout {
  int bits, format;
};

SampleLayout layoutOf(PixelStorage s) {
  switch (s) {
    case PixelStorage::UInt8:
      return {8, SAMPLEFORMAT_UINT};
    case PixelStorage::UInt16:
      return {16, SAMPLEFORMAT_UINT};
    case PixelStorage::UInt32:
      return {32, SAMPLEFORMAT_UINT};
    case PixelStorage::Int8:
      return {8, SAMPLEFORMAT_INT};
    case PixelStorage::Int16:
      return {16, SAMPLEFORMAT_INT};
    case PixelStorage::Int32:
      return {32, SAMPLEFORMAT_INT};
    case PixelStorage::Half:  // OpenImageIO writes half as float too (few readers take 16-bit floats)
    case PixelStorage::Float:
      return {32, SAMPLEFORMAT_IEEEFP};
  }
  return {32, SAMPLEFORMAT_IEEEFP};
}

// OpenImageIO's names; jpeg and ccittrle go to OpenImageIO (imageFileModuleFor),
// anything else unknown is zip, as there.
void setCompression(TIFF* tif, const std::string& compression, const SampleLayout& sample) {
  const size_t colon = compression.find(':');
  const std::string method = compression.substr(0, colon);
  int code = COMPRESSION_ADOBE_DEFLATE;
  if (method == "none")
    code = COMPRESSION_NONE;
  else if (method == "lzw")
    code = COMPRESSION_LZW;
  else if (method == "packbits")
    code = COMPRESSION_PACKBITS;
  TIFFSetField(tif, TIFFTAG_COMPRESSION, code);
  if (code != COMPRESSION_LZW && code != COMPRESSION_ADOBE_DEFLATE) return;
  if (sample.format == SAMPLEFORMAT_IEEEFP)
    TIFFSetField(tif, TIFFTAG_PREDICTOR, PREDICTOR_FLOATINGPOINT);
  else if (sample.bits == 8 || sample.bits == 16)
    TIFFSetField(tif, TIFFTAG_PREDICTOR, PREDICTOR_HORIZONTAL);
  if (code == COMPRESSION_ADOBE_DEFLATE) {
    const int level = colon == std::string::npos ? 6 : std::atoi(compression.c_str() + colon + 1);
    TIFFSetField(tif, TIFFTAG_ZIPQUALITY, std::clamp(level, 1, 9));
  }
}

class Writer final : public ImageFileWriter {
 public:
  explicit Writer(const ImageFileSpec& s) : spec_(s), sample_(layoutOf(s.channelStorage.at(0))) {}
  ~Writer() override {
    if (tif_) TIFFClose(tif_);
  }

  bool open(const std::string& path) {
    const int channels = int(spec_.channelNames.size());
    rowBytes_ = size_t(spec_.width) * size_t(channels) * size_t(sample_.bits / 8);
    // Classic TIFF's offsets are 32-bit; OpenImageIO switches to BigTIFF at 4000 MiB too.
    const bool big = double(rowBytes_) * spec_.height > 4000.0 * 1024 * 1024;
    TIFFOpenOptions* options = TIFFOpenOptionsAlloc();
    TIFFOpenOptionsSetErrorHandlerExtR(options, &Writer::onError, this);
    TIFFOpenOptionsSetWarningHandlerExtR(options, &Writer::onWarning, this);
    tif_ = TIFFOpenExt(path.c_str(), big ? "w8" : "w", options);
    TIFFOpenOptionsFree(options);
    if (!tif_) return fail("cannot open " + path);

    TIFFSetField(tif_, TIFFTAG_IMAGEWIDTH, spec_.width);
    TIFFSetField(tif_, TIFFTAG_IMAGELENGTH, spec_.height);
    if (spec_.fullWidth != spec_.width || spec_.fullHeight != spec_.height) {
      TIFFSetField(tif_, TIFFTAG_PIXAR_IMAGEFULLWIDTH, spec_.fullWidth);
      TIFFSetField(tif_, TIFFTAG_PIXAR_IMAGEFULLLENGTH, spec_.fullHeight);
    }
    TIFFSetField(tif_, TIFFTAG_ROWSPERSTRIP, 32);
    TIFFSetField(tif_, TIFFTAG_SAMPLESPERPIXEL, channels);
    TIFFSetField(tif_, TIFFTAG_ORIENTATION, ORIENTATION_TOPLEFT);
    TIFFSetField(tif_, TIFFTAG_BITSPERSAMPLE, sample_.bits);
    TIFFSetField(tif_, TIFFTAG_SAMPLEFORMAT, sample_.format);
    setCompression(tif_, spec_.compression, sample_);
    const int colour = channels >= 3 ? 3 : 1;
    TIFFSetField(tif_, TIFFTAG_PHOTOMETRIC, colour == 3 ? PHOTOMETRIC_RGB : PHOTOMETRIC_MINISBLACK);
    // Channels past the colour ones; "A" there is alpha (as OpenImageIO decides: "A" alone is grey).
    std::vector<uint16_t> extra;
    for (int c = colour; c < channels; ++c)
      extra.push_back(spec_.channelNames[size_t(c)] != "A" ? EXTRASAMPLE_UNSPECIFIED
                      : spec_.unassociatedAlpha            ? EXTRASAMPLE_UNASSALPHA
                                                           : EXTRASAMPLE_ASSOCALPHA);
    if (!extra.empty()) TIFFSetField(tif_, TIFFTAG_EXTRASAMPLES, uint16_t(extra.size()), extra.data());
    TIFFSetField(tif_, TIFFTAG_PLANARCONFIG, PLANARCONFIG_CONTIG);
    if (!spec_.software.empty()) TIFFSetField(tif_, TIFFTAG_SOFTWARE, spec_.software.c_str());
    // In resolution units; with no resolution tag, pixels.
    if (spec_.x || spec_.y) {
      TIFFSetField(tif_, TIFFTAG_XPOSITION, float(spec_.x));
      TIFFSetField(tif_, TIFFTAG_YPOSITION, float(spec_.y));
    }
    row_.resize(rowBytes_);
    return error_.empty();
  }

  bool writeScanlines(int y0, int y1, PixelStorage type, const void* data) override {
    if (type != spec_.channelStorage.at(0)) return fail("the TIFF writer takes pixels of the file's type");
    const auto* bytes = static_cast<const unsigned char*>(data);
    for (int y = y0; y < y1; ++y, bytes += rowBytes_) {
      // A copy: the predictor works in place.
      std::memcpy(row_.data(), bytes, rowBytes_);
      if (TIFFWriteScanline(tif_, row_.data(), uint32_t(y - spec_.y), 0) < 0)
        return fail(error_.empty() ? "libtiff could not write row " + std::to_string(y) : error_);
    }
    return true;
  }

  bool close() override {
    if (tif_) {
      // Flushes the last strip and writes the directory; failures reach onError.
      TIFFClose(tif_);
      tif_ = nullptr;
    }
    return error_.empty();
  }

  std::string error() const override { return error_; }

 private:
  static int onError(TIFF*, void* self, const char* module, const char* format, va_list args) {
    char message[512];
    std::vsnprintf(message, sizeof message, format, args);
    static_cast<Writer*>(self)->fail(std::string(module ? module : "libtiff") + ": " + message);
    return 1;
  }
  static int onWarning(TIFF*, void*, const char*, const char*, va_list) { return 1; }  // not the user's concern

  bool fail(const std::string& why) {
    if (error_.empty()) error_ = why;
    return false;
  }

  ImageFileSpec spec_;
  SampleLayout sample_;
  TIFF* tif_ = nullptr;
  size_t rowBytes_ = 0;
  std::vector<unsigned char> row_;
  std::string error_;
};

class Module final : public ImageFileModule {
 public:
  void setEncodeThreads(int) override {}

  std::unique_ptr<ImageFileWriter> open(ImageFormat, const std::string& path, const ImageFileSpec& spec,
                                        std::string* error) override {
    auto writer = std::make_unique<Writer>(spec);
    if (writer->open(path)) return writer;
    *error = writer->error();
    return nullptr;
  }
};

}  // namespace
}  // namespace reyes

extern "C" __attribute__((visibility("default"))) reyes::ImageFileModule* reyesImageFileModule() {
  static reyes::Module module;
  return &module;
}
