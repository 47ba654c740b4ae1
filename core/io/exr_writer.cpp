// libreyes_exr.so: OpenEXR files through OpenEXR's own library (see
// image_file_module.h), written as OpenImageIO wrote them: scanlines in
// increasing y, the data window inside a display window at the origin, the
// default screen window and pixel aspect, a Software attribute.
#include <Iex.h>
#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfIO.h>
#include <ImfOutputFile.h>
#include <ImfStringAttribute.h>
#include <ImfThreading.h>
#include <half.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <string>
#include <thread>
#include <vector>

#include "core/io/image_file_module.h"

namespace reyes {
namespace {

// OpenImageIO's names ("zip", "zip:1", "dwaa:45", ...); anything else is zip, as there.
void setCompression(Imf::Header& header, const std::string& compression) {
  const size_t colon = compression.find(':');
  const std::string method = compression.substr(0, colon);
  const int level = colon == std::string::npos ? 0 : std::atoi(compression.c_str() + colon + 1);
  Imf::Compression c = Imf::ZIP_COMPRESSION;
  if (method == "none")
    c = Imf::NO_COMPRESSION;
  else if (method == "rle")
    c = Imf::RLE_COMPRESSION;
  else if (method == "zips")
    c = Imf::ZIPS_COMPRESSION;
  else if (method == "piz")
    c = Imf::PIZ_COMPRESSION;
  else if (method == "pxr24")
    c = Imf::PXR24_COMPRESSION;
  else if (method == "b44")
    c = Imf::B44_COMPRESSION;
  else if (method == "b44a")
    c = Imf::B44A_COMPRESSION;
  else if (method == "dwaa")
    c = Imf::DWAA_COMPRESSION;
  else if (method == "dwab")
    c = Imf::DWAB_COMPRESSION;
  header.compression() = c;
  if (level > 0 && (c == Imf::ZIP_COMPRESSION || c == Imf::ZIPS_COMPRESSION)) header.zipCompressionLevel() = level;
  if (level > 0 && (c == Imf::DWAA_COMPRESSION || c == Imf::DWAB_COMPRESSION))
    header.dwaCompressionLevel() = float(level);
}

// A file stream that remembers a failed write: OpenEXR writes the table of
// line offsets from OutputFile's destructor, which swallows errors.
class FileStream final : public Imf::OStream {
 public:
  explicit FileStream(const std::string& path) : Imf::OStream(path.c_str()), file_(std::fopen(path.c_str(), "wb")) {
    if (!file_) fail();
  }
  ~FileStream() override {
    if (file_) std::fclose(file_);
  }
  void write(const char c[], int n) override {
    if (std::fwrite(c, 1, size_t(n), file_) != size_t(n)) fail();
  }
  uint64_t tellp() override { return uint64_t(ftello(file_)); }
  void seekp(uint64_t pos) override {
    if (fseeko(file_, off_t(pos), SEEK_SET) != 0) fail();
  }
  // After the OutputFile is gone: every byte written and the file closed.
  bool close(std::string* error) {
    const bool closed = std::fclose(file_) == 0;
    file_ = nullptr;
    if (!closed && error_.empty()) error_ = std::strerror(errno);
    if (!error_.empty()) *error = fileName() + std::string(": ") + error_;
    return error_.empty();
  }

 private:
  [[noreturn]] void fail() {
    error_ = std::strerror(errno);
    throw Iex::IoExc(fileName() + std::string(": ") + error_);
  }
  std::FILE* file_;
  std::string error_;
};

// image_writer.cpp stores every OpenEXR channel as half or float.
Imf::PixelType exrType(PixelStorage s) { return s == PixelStorage::Half ? Imf::HALF : Imf::FLOAT; }

class Writer final : public ImageFileWriter {
 public:
  Writer(const std::string& path, const ImageFileSpec& s) : spec_(s), stream_(path) {
    const Imath::Box2i display({0, 0}, {s.fullWidth - 1, s.fullHeight - 1});
    const Imath::Box2i data({s.x, s.y}, {s.x + s.width - 1, s.y + s.height - 1});
    Imf::Header header(display, data);
    for (size_t c = 0; c < s.channelNames.size(); ++c)
      header.channels().insert(s.channelNames[c], Imf::Channel(exrType(s.channelStorage[c])));
    setCompression(header, s.compression);
    if (!s.software.empty()) header.insert("Software", Imf::StringAttribute(s.software));
    file_ = std::make_unique<Imf::OutputFile>(stream_, header);
  }

  bool writeScanlines(int y0, int y1, PixelStorage type, const void* data) override {
    if (type != PixelStorage::Float) return fail("the OpenEXR writer takes float pixels");
    try {
      const size_t xStride = toFileTypes(static_cast<const float*>(data), size_t(y1 - y0) * size_t(spec_.width));
      const size_t yStride = xStride * size_t(spec_.width);
      // OpenEXR addresses a slice by absolute pixel position.
      char* origin = pixels_.data() - ptrdiff_t(spec_.x) * ptrdiff_t(xStride) - ptrdiff_t(y0) * ptrdiff_t(yStride);
      Imf::FrameBuffer frame;
      for (size_t c = 0; c < offsets_.size(); ++c)
        frame.insert(spec_.channelNames[c],
                     Imf::Slice(exrType(spec_.channelStorage[c]), origin + offsets_[c], xStride, yStride));
      file_->setFrameBuffer(frame);
      file_->writePixels(y1 - y0);
      return true;
    } catch (const std::exception& e) {
      return fail(e.what());
    }
  }

  bool close() override {
    if (!file_) return error_.empty();
    file_.reset();  // writes the line offsets
    std::string error;
    return stream_.close(&error) ? true : fail(error);
  }

  std::string error() const override { return error_; }

 private:
  // OpenEXR writes a channel only from a slice of the channel's own type:
  // floats to half here, rounded to nearest even as OpenImageIO did. Returns
  // the bytes per pixel of pixels_.
  size_t toFileTypes(const float* data, size_t pixels) {
    const size_t channels = spec_.channelNames.size();
    offsets_.assign(channels, 0);
    size_t pixelBytes = 0;
    for (size_t c = 0; c < channels; ++c) {
      offsets_[c] = pixelBytes;
      pixelBytes += spec_.channelStorage[c] == PixelStorage::Half ? sizeof(half) : sizeof(float);
    }
    pixels_.resize(pixels * pixelBytes);
    char* out = pixels_.data();
    for (size_t p = 0; p < pixels; ++p, out += pixelBytes)
      for (size_t c = 0; c < channels; ++c) {
        const float v = data[p * channels + c];
        if (spec_.channelStorage[c] == PixelStorage::Half) {
          const half h(v);
          std::memcpy(out + offsets_[c], &h, sizeof h);
        } else {
          std::memcpy(out + offsets_[c], &v, sizeof v);
        }
      }
    return pixelBytes;
  }

  bool fail(const std::string& why) {
    if (error_.empty()) error_ = why;
    return false;
  }
  ImageFileSpec spec_;
  std::vector<size_t> offsets_;  // of each channel in a pixel of pixels_
  std::vector<char> pixels_;     // the rows being written, in the file's types
  FileStream stream_;
  std::unique_ptr<Imf::OutputFile> file_;
  std::string error_;
};

class Module final : public ImageFileModule {
 public:
  void setEncodeThreads(int threads) override { threads_ = threads; }

  std::unique_ptr<ImageFileWriter> open(ImageFormat, const std::string& path, const ImageFileSpec& spec,
                                        std::string* error) override {
    // OpenImageIO's default too: one thread per core.
    const int threads = threads_ > 0 ? threads_ : int(std::thread::hardware_concurrency());
    if (threads != Imf::globalThreadCount()) Imf::setGlobalThreadCount(threads);
    try {
      return std::make_unique<Writer>(path, spec);
    } catch (const std::exception& e) {
      *error = e.what();
      return nullptr;
    }
  }

 private:
  int threads_ = 0;
};

}  // namespace
}  // namespace reyes

extern "C" __attribute__((visibility("default"))) reyes::ImageFileModule* reyesImageFileModule() {
  static reyes::Module module;
  return &module;
}
