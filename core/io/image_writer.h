#pragma once
// Image output: OpenEXR, TIFF, PNG (and JPEG), quantized per channel as
// RiQuantize says, written atomically (see atomic_file.h). Each format is
// written by a module loaded on first use (image_file_module.h): OpenEXR,
// libtiff and libpng directly, JPEG through OpenImageIO.
//
// Storage per channel, from its QuantizeSpec:
//   one == 0          floats: OpenEXR float (half with ImageWriteOptions::halfFloat),
//                     TIFF 32-bit float; PNG and JPEG cannot store them (error).
//   one != 0          round(one * v + ditheramplitude * ditherNoise(x, y, c)) clamped
//                     to [min, max], stored as uint8 when 0 <= min, max <= 255,
//                     else uint16 (<= 65535), else uint32; int8/int16/int32 when
//                     min < 0. PNG takes uint8 and uint16 only, JPEG uint8 only.
//                     OpenEXR has no small integers: a quantized channel is stored
//                     as float code / 255 (/ 65535 ...), the value a reader of the
//                     TIFF would see.
// TIFF stores one type for all channels: if the channels' types differ (8-bit
// colour with float Z), every channel is stored as float, integers normalised
// the same way. Pixels are premultiplied by alpha, as rendered; PNG requires
// unassociated alpha, so for PNG colour is divided by alpha before quantizing.
// JPEG drops the alpha channel (premultiplied colour is the image over black).
// The dither position (x, y) is the pixel's position in the full image.
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/io/image_buffer.h"
#include "core/io/image_format.h"
#include "core/scene/params.h"
#include "core/scene/options.h"

namespace reyes {

struct ImageWriteOptions {
  bool halfFloat = false;   // OpenEXR: store float channels as half
  std::string compression;  // the format's compression name; empty: zip for OpenEXR and TIFF
  // Called when the temporary file is complete, before it is renamed over the
  // target; throwing abandons the write (the temporary is removed).
  std::function<void(const std::string& tempPath)> beforeCommit;
  // The module that writes the file (image_file_module.h); null: the
  // format's own. Tests write through OpenImageIO with it, to compare.
  const char* writerModule = nullptr;
};

// Display parameters this layer understands: "exrpixeltype" ("half" or
// "float") and "compression". Throws RibError at a parameter of the wrong type.
ImageWriteOptions imageWriteOptionsFrom(const ParamList& displayParams);

// Threads OpenEXR may compress with (its global thread count; the default
// is one per core), applied to the streams opened after it. Images are
// written while the frame renders, so a process should give the encoder the
// cores its render threads leave free (at least one), not make it compete
// with them.
void setImageEncodeThreads(int threads);

// Whether images committed after it are flushed to the disk before they
// replace their target (AtomicFile::Durability::Synced): on for the farm's
// dispatcher, whose resume journal says a frame's images are written; an
// option for `reyes` (--sync). Off, an image is still renamed into place
// whole, so nothing ever sees a partial file.
void setImageSync(bool sync);

// An image written a band of rows at a time, top first, as the renderer
// finishes them, to a temporary file that commit() renames over the target
// (destroyed without commit(), nothing is left behind). The constructor checks
// everything it can before touching the file system, then reserves the
// temporary file; the format's writer opens it on the first write (which
// may wait for its module to load). Every error throws std::runtime_error with the
// file name and the reason.
class ImageStream {
 public:
  // `header`: the whole image's size, window and channels (its pixels are not used).
  ImageStream(const std::string& path, ImageFormat format, const ImageBuffer& header,
              const std::vector<QuantizeSpec>& quantizePerChannel, const ImageWriteOptions& options = {});
  ~ImageStream();
  ImageStream(const ImageStream&) = delete;
  ImageStream& operator=(const ImageStream&) = delete;

  // The next rows: the header's width, x and channels; rows.y is the first
  // row's place in the display window.
  void write(const ImageBuffer& rows);
  // After the last row.
  void commit();

 private:
  struct State;
  std::unique_ptr<State> state_;
};

// quantizePerChannel: one entry per image channel (see quantizeForChannels()).
// The format comes from imageFormatFor(displayType, path). Throws
// std::runtime_error with the file name and the reason.
void writeImage(const std::string& path, const std::string& displayType, const ImageBuffer& image,
                const std::vector<QuantizeSpec>& quantizePerChannel, const ImageWriteOptions& options = {});
void writeImage(const std::string& path, ImageFormat format, const ImageBuffer& image,
                const std::vector<QuantizeSpec>& quantizePerChannel, const ImageWriteOptions& options = {});

}  // namespace reyes
