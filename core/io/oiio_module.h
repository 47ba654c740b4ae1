#pragma once
// The OpenImageIO calls image output makes, behind an interface that the
// module libreyes_oiio.so implements. OpenImageIO as Debian builds it pulls in
// about 260 shared libraries, whose loading and relocation cost every process
// that links it 0.2 s of CPU before main(). Loaded with dlopen on first use
// instead, by the thread that writes an image's first rows, they load while
// the render goes on (on a core it leaves free), and the farm's dispatcher
// starts its servers at once.
//
// Not earlier, on a thread of its own: while dlopen runs it holds the
// dynamic loader's locks, and every thread the program creates meanwhile
// waits for them (tried: reyes waited 0.2 s to start its image writer).
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace reyes {

// How a channel is stored in the file, and the type of the pixels handed over.
enum class PixelStorage { UInt8, UInt16, UInt32, Int8, Int16, Int32, Half, Float };

struct OiioImageSpec {
  int width = 0, height = 0, x = 0, y = 0;  // data window
  int fullWidth = 0, fullHeight = 0;        // display window, at the origin
  std::vector<std::string> channelNames;
  std::vector<PixelStorage> channelStorage;                     // one per channel
  std::vector<std::pair<std::string, std::string>> attributes;  // "compression", "Software", ...
  bool unassociatedAlpha = false;                               // PNG: colour is not premultiplied
};

class OiioWriter {
 public:
  virtual ~OiioWriter() = default;
  // Rows [y0, y1) of interleaved channels, all of `type`. False on failure (see error()).
  virtual bool writeScanlines(int y0, int y1, PixelStorage type, const void* data) = 0;
  virtual bool close() = 0;
  virtual std::string error() const = 0;
};

class OiioModule {
 public:
  virtual ~OiioModule() = default;
  // OpenImageIO's "exr_threads".
  virtual void setEncodeThreads(int threads) = 0;
  // A writer of `formatName` ("openexr", "tiff", ...) with the file at `path`
  // open; null, with `error` set, when either fails.
  virtual std::unique_ptr<OiioWriter> open(const std::string& formatName, const std::string& path,
                                           const OiioImageSpec& spec, std::string* error) = 0;
};

// The module, loaded on first use. Throws std::runtime_error naming the
// files tried when it cannot be loaded (and tries again on the next call).
OiioModule& oiioModule();
// Throws what oiioModule() would if the module's file is not there at all:
// a cheap check (no dlopen) so a frame is not rendered for nothing.
void checkOiioModuleFound();

}  // namespace reyes

// The module's one exported symbol.
extern "C" reyes::OiioModule* reyesOiioModule();
