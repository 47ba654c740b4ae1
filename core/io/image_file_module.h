#pragma once
// The interface through which image output writes a file, and the modules
// that implement it, one shared library per writer:
//
//   libreyes_exr.so   OpenEXR's C library and libdeflate (.exr)
//   libreyes_tiff.so  libtiff (.tif)
//   libreyes_png.so   libpng (.png)
//   libreyes_oiio.so  OpenImageIO: JPEG, and what the others leave to it
//                     (TIFF with jpeg or ccittrle compression, EXR with dwaa
//                     or dwab)
//
// A module is loaded with dlopen when the first image of its format is
// written, by the thread that writes the image's first rows, so a frame
// loads only the libraries it writes with, and a program loads none before
// main(). OpenImageIO as Debian builds it pulls in about 260 shared
// libraries, whose loading and relocation cost 0.2-0.35 s of CPU; OpenEXR's
// C library with zlib and libdeflate, libtiff with its 8 and libpng cost
// milliseconds.
//
// Not loaded earlier, on a thread of its own: while dlopen runs it holds the
// dynamic loader's locks, and every thread the program creates meanwhile
// waits for them (tried: reyes waited 0.2 s to start its image writer).
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "core/io/image_format.h"

namespace reyes {

// How a channel is stored in the file, and the type of the pixels handed over.
enum class PixelStorage { UInt8, UInt16, UInt32, Int8, Int16, Int32, Half, Float };

struct ImageFileSpec {
  int width = 0, height = 0, x = 0, y = 0;  // data window
  int fullWidth = 0, fullHeight = 0;        // display window, at the origin
  std::vector<std::string> channelNames;
  std::vector<PixelStorage> channelStorage;  // one per channel
  std::string compression;                   // "zip", "zip:1", "none", ...; empty: the writer's default
  std::string software;                      // the file's Software tag
  bool unassociatedAlpha = false;            // PNG: colour is not premultiplied
};

// One open file. The writer of a module checks nothing the caller
// (image_writer.cpp) has checked: channel count and types fit the format.
class ImageFileWriter {
 public:
  virtual ~ImageFileWriter() = default;
  // Rows [y0, y1) of interleaved channels, all of `type`. False on failure (see error()).
  virtual bool writeScanlines(int y0, int y1, PixelStorage type, const void* data) = 0;
  virtual bool close() = 0;
  virtual std::string error() const = 0;
};

class ImageFileModule {
 public:
  virtual ~ImageFileModule() = default;
  // Threads OpenEXR compresses with (0: one per core); other writers ignore it.
  virtual void setEncodeThreads(int threads) = 0;
  // A writer of `format` with the file at `path` open; null, with `error`
  // set, when either fails.
  virtual std::unique_ptr<ImageFileWriter> open(ImageFormat format, const std::string& path, const ImageFileSpec& spec,
                                                std::string* error) = 0;
};

// The module's file name ("libreyes_exr.so") that writes `format` with
// `compression` (ImageFileSpec::compression).
const char* imageFileModuleFor(ImageFormat format, const std::string& compression);

// The module, loaded on first use. Throws std::runtime_error naming the
// files tried when it cannot be loaded (and tries again on the next call).
ImageFileModule& imageFileModule(const char* moduleFile);
// Throws what imageFileModule() would if the module's file is not there at
// all: a cheap check (no dlopen) so a frame is not rendered for nothing.
void checkImageFileModuleFound(const char* moduleFile);

}  // namespace reyes

// Each module's one exported symbol.
extern "C" reyes::ImageFileModule* reyesImageFileModule();
