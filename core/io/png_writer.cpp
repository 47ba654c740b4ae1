// libreyes_png.so: PNG files through libpng (see image_file_module.h), with
// the chunks OpenImageIO wrote: the data window's origin as oFFs, Software as
// tEXt, no colour-space chunk. 8 or 16 bits, grey, grey + alpha, RGB or RGBA.
#include <png.h>
#include <zlib.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "core/io/image_file_module.h"

namespace reyes {
namespace {

// libpng reports an error by calling this, which must not return: it keeps
// the message and jumps back to the setjmp of the call that failed.
void onError(png_structp png, png_const_charp message) {
  auto* error = static_cast<std::string*>(png_get_error_ptr(png));
  if (error->empty()) *error = std::string("libpng: ") + message;
  png_longjmp(png, 1);
}
void onWarning(png_structp, png_const_charp) {}  // not the user's concern

// OpenImageIO's names: zlib strategies at level 6, "none" and "pngfast".
void setCompression(png_structp png, const std::string& compression) {
  int level = 6, strategy = Z_DEFAULT_STRATEGY;
  if (compression == "filtered")
    strategy = Z_FILTERED;
  else if (compression == "huffman")
    strategy = Z_HUFFMAN_ONLY;
  else if (compression == "rle")
    strategy = Z_RLE;
  else if (compression == "fixed")
    strategy = Z_FIXED;
  else if (compression == "none")
    level = 0;
  else if (compression == "pngfast")
    level = Z_BEST_SPEED;
  png_set_compression_level(png, level);
  png_set_compression_strategy(png, strategy);
}

class Writer final : public ImageFileWriter {
 public:
  explicit Writer(const ImageFileSpec& s) : spec_(s) {}
  ~Writer() override { release(); }

  bool open(const std::string& path) {
    file_ = std::fopen(path.c_str(), "wb");
    if (!file_) return fail("cannot open " + path + ": " + std::strerror(errno));
    png_ = png_create_write_struct(PNG_LIBPNG_VER_STRING, &error_, onError, onWarning);
    info_ = png_ ? png_create_info_struct(png_) : nullptr;
    if (!info_) return fail("libpng: out of memory");
    const int channels = int(spec_.channelNames.size());
    const int colourType = channels == 1   ? PNG_COLOR_TYPE_GRAY
                           : channels == 2 ? PNG_COLOR_TYPE_GRAY_ALPHA
                           : channels == 3 ? PNG_COLOR_TYPE_RGB
                                           : PNG_COLOR_TYPE_RGBA;
    const int bits = spec_.channelStorage.at(0) == PixelStorage::UInt16 ? 16 : 8;
    rowBytes_ = size_t(spec_.width) * size_t(channels) * size_t(bits / 8);
    return guarded([&] {
      png_init_io(png_, file_);
      setCompression(png_, spec_.compression);
      png_set_filter(png_, PNG_FILTER_TYPE_BASE, PNG_FILTER_NONE);
      png_set_IHDR(png_, info_, png_uint_32(spec_.width), png_uint_32(spec_.height), bits, colourType,
                   PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
      png_set_oFFs(png_, info_, spec_.x, spec_.y, PNG_OFFSET_PIXEL);
      if (!spec_.software.empty()) {
        png_text text{};
        text.compression = PNG_TEXT_COMPRESSION_NONE;
        text.key = const_cast<char*>("Software");
        text.text = const_cast<char*>(spec_.software.c_str());
        png_set_text(png_, info_, &text, 1);
      }
      png_write_info(png_, info_);
      if (bits == 16) png_set_swap(png_);  // PNG is big-endian
    });
  }

  bool writeScanlines(int y0, int y1, PixelStorage type, const void* data) override {
    if (type != spec_.channelStorage.at(0)) return fail("the PNG writer takes pixels of the file's type");
    return guarded([&] {
      const auto* row = static_cast<const unsigned char*>(data);
      for (int y = y0; y < y1; ++y, row += rowBytes_) png_write_row(png_, row);
    });
  }

  bool close() override {
    if (!png_) return error_.empty();
    if (error_.empty()) guarded([&] { png_write_end(png_, info_); });
    release();
    return error_.empty();
  }

  std::string error() const override { return error_; }

 private:
  // Runs libpng calls; false when one failed (error_ says why). libpng's
  // error handler jumps back here, out of `calls`, which must therefore
  // hold no object with a destructor.
  template <typename Calls>
  bool guarded(Calls&& calls) {
    if (setjmp(png_jmpbuf(png_))) return false;
    calls();
    return true;
  }
  void release() {
    if (png_) png_destroy_write_struct(&png_, info_ ? &info_ : nullptr);
    png_ = nullptr;
    info_ = nullptr;
    if (file_ && std::fclose(file_) != 0) fail(std::string("cannot write the file: ") + std::strerror(errno));
    file_ = nullptr;
  }
  bool fail(const std::string& why) {
    if (error_.empty()) error_ = why;
    return false;
  }

  ImageFileSpec spec_;
  std::FILE* file_ = nullptr;
  png_structp png_ = nullptr;
  png_infop info_ = nullptr;
  size_t rowBytes_ = 0;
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
