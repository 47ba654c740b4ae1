// libreyes_oiio.so: image files through OpenImageIO (see image_file_module.h),
// for the formats and compressions the direct writers leave to it. The only
// code that includes OpenImageIO's writer headers.
#include <OpenImageIO/imageio.h>

#include <algorithm>

#include "core/io/image_file_module.h"

namespace reyes {
namespace {

OIIO::TypeDesc typeOf(PixelStorage s) {
  switch (s) {
    case PixelStorage::UInt8:
      return OIIO::TypeDesc::UINT8;
    case PixelStorage::UInt16:
      return OIIO::TypeDesc::UINT16;
    case PixelStorage::UInt32:
      return OIIO::TypeDesc::UINT32;
    case PixelStorage::Int8:
      return OIIO::TypeDesc::INT8;
    case PixelStorage::Int16:
      return OIIO::TypeDesc::INT16;
    case PixelStorage::Int32:
      return OIIO::TypeDesc::INT32;
    case PixelStorage::Half:
      return OIIO::TypeDesc::HALF;
    case PixelStorage::Float:
      return OIIO::TypeDesc::FLOAT;
  }
  return OIIO::TypeDesc::FLOAT;
}

class Writer final : public ImageFileWriter {
 public:
  explicit Writer(std::unique_ptr<OIIO::ImageOutput> out) : out_(std::move(out)) {}
  bool writeScanlines(int y0, int y1, PixelStorage type, const void* data) override {
    return out_->write_scanlines(y0, y1, 0, typeOf(type), data);
  }
  bool close() override { return out_->close(); }
  std::string error() const override { return out_->geterror(); }

 private:
  std::unique_ptr<OIIO::ImageOutput> out_;
};

class Module final : public ImageFileModule {
 public:
  void setEncodeThreads(int threads) override { OIIO::attribute("exr_threads", std::max(0, threads)); }

  std::unique_ptr<ImageFileWriter> open(ImageFormat format, const std::string& path, const ImageFileSpec& s,
                                        std::string* error) override {
    const std::string formatName = reyes::formatName(format);
    auto out = OIIO::ImageOutput::create(formatName);
    if (!out) {
      *error = "OpenImageIO has no " + formatName + " writer: " + OIIO::geterror();
      return nullptr;
    }
    const int nch = int(s.channelNames.size());
    OIIO::ImageSpec spec(s.width, s.height, nch, typeOf(s.channelStorage.at(0)));
    const bool perChannel = std::any_of(s.channelStorage.begin(), s.channelStorage.end(),
                                        [&](PixelStorage t) { return t != s.channelStorage[0]; });
    if (perChannel)
      for (PixelStorage t : s.channelStorage) spec.channelformats.push_back(typeOf(t));
    spec.channelnames = s.channelNames;
    spec.alpha_channel = -1;
    spec.z_channel = -1;
    for (int k = 0; k < nch; ++k) {
      if (s.channelNames[size_t(k)] == "A") spec.alpha_channel = k;
      if (s.channelNames[size_t(k)] == "Z") spec.z_channel = k;
    }
    spec.x = s.x;
    spec.y = s.y;
    spec.full_x = 0;
    spec.full_y = 0;
    spec.full_width = s.fullWidth;
    spec.full_height = s.fullHeight;
    if (!s.software.empty()) spec.attribute("Software", s.software);
    if (!s.compression.empty()) spec.attribute("compression", s.compression);
    if (s.unassociatedAlpha) spec.attribute("oiio:UnassociatedAlpha", 1);
    if (!out->open(path, spec)) {
      *error = out->geterror();
      if (error->empty()) *error = OIIO::geterror();
      return nullptr;
    }
    return std::make_unique<Writer>(std::move(out));
  }
};

}  // namespace
}  // namespace reyes

extern "C" __attribute__((visibility("default"))) reyes::ImageFileModule* reyesImageFileModule() {
  static reyes::Module module;
  return &module;
}
