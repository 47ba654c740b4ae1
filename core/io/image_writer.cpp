#include "core/io/image_writer.h"

#include <algorithm>
#include <atomic>
#include <cctype>
#include <cstring>
#include <stdexcept>

#include "core/io/atomic_file.h"
#include "core/io/image_file_module.h"
#include "core/io/quantize.h"
#include "core/util/default_init_allocator.h"
#include "core/util/diagnostics.h"
#include "core/util/quote.h"

namespace reyes {

namespace {

PixelStorage storageOf(SampleType t) {
  switch (t) {
    case SampleType::UInt8: return PixelStorage::UInt8;
    case SampleType::UInt16: return PixelStorage::UInt16;
    case SampleType::UInt32: return PixelStorage::UInt32;
    case SampleType::Int8: return PixelStorage::Int8;
    case SampleType::Int16: return PixelStorage::Int16;
    case SampleType::Int32: return PixelStorage::Int32;
    case SampleType::Float: return PixelStorage::Float;
  }
  return PixelStorage::Float;
}

size_t bytesOf(SampleType t) {
  switch (t) {
    case SampleType::UInt8:
    case SampleType::Int8: return 1;
    case SampleType::UInt16:
    case SampleType::Int16: return 2;
    default: return 4;
  }
}

template <typename T>
void store(unsigned char* dst, double v) {
  const T x = T(v);
  std::memcpy(dst, &x, sizeof(T));
}

void storeAs(SampleType t, unsigned char* dst, double v) {
  switch (t) {
    case SampleType::UInt8: store<uint8_t>(dst, v); break;
    case SampleType::UInt16: store<uint16_t>(dst, v); break;
    case SampleType::UInt32: store<uint32_t>(dst, v); break;
    case SampleType::Int8: store<int8_t>(dst, v); break;
    case SampleType::Int16: store<int16_t>(dst, v); break;
    case SampleType::Int32: store<int32_t>(dst, v); break;
    case SampleType::Float: store<float>(dst, v); break;
  }
}

// The pixels to hand to the file's writer: interleaved file channels, all of `type`.
struct Encoded {
  SampleType type = SampleType::Float;
  UninitializedVector<unsigned char> data;  // the converted samples, when they had to be converted
  const void* samples = nullptr;            // what to write: data's bytes, or the image's own floats
};

// How each channel is stored in this format, and the buffer's single type.
struct Layout {
  std::vector<int> source;  // image channel of each file channel
  std::vector<SampleType> channelType;
  SampleType bufferType = SampleType::Float;  // all channels in memory
  bool normalise = false;                     // integer codes as code / scale floats
  std::vector<PixelStorage> fileFormats;      // per file channel
};

Layout plan(ImageFormat format, const ImageBuffer& image, const std::vector<QuantizeSpec>& quantize,
            const ImageWriteOptions& options, const std::string& path) {
  auto fail = [&](const std::string& why) -> void { throw std::runtime_error("cannot write " + path + ": " + why); };
  Layout L;
  for (size_t c = 0; c < image.channels.size(); ++c) {
    if (format == ImageFormat::JPEG && image.channels[c] == "A" && image.channels.size() > 1) continue;
    L.source.push_back(int(c));
    L.channelType.push_back(sampleTypeFor(quantize[c]));
  }
  const size_t n = L.source.size();
  const std::string formatLabel = format == ImageFormat::PNG ? "PNG" : format == ImageFormat::JPEG ? "JPEG" : "";
  if (format == ImageFormat::PNG || format == ImageFormat::JPEG) {
    for (size_t k = 0; k < n; ++k) {
      const std::string& name = image.channels[size_t(L.source[k])];
      if (name == "Z") fail(formatLabel + " cannot store a depth (Z) channel; use OpenEXR or TIFF");
      const SampleType t = L.channelType[k];
      const bool ok = format == ImageFormat::PNG ? (t == SampleType::UInt8 || t == SampleType::UInt16)
                                                 : t == SampleType::UInt8;
      if (!ok)
        fail(formatLabel + " cannot store " + sampleTypeName(t) + " values (channel " + name + "); " +
             (format == ImageFormat::PNG ? "quantize to 8 or 16 bits" : "quantize to 8 bits") +
             " (Quantize \"rgba\" 255 0 255 0.5) or use OpenEXR or TIFF");
    }
    if (format == ImageFormat::PNG && n > 4) fail("PNG stores at most 4 channels, the image has " + std::to_string(n));
    if (format == ImageFormat::JPEG && n != 1 && n != 3)
      fail("JPEG stores 1 or 3 channels, the image has " + std::to_string(n) + " (without alpha)");
  }
  const bool allSame = std::all_of(L.channelType.begin(), L.channelType.end(),
                                   [&](SampleType t) { return t == L.channelType[0]; });
  if (format == ImageFormat::OpenEXR) {
    // Floats throughout; per-channel half or float in the file.
    L.bufferType = SampleType::Float;
    L.normalise = true;
    for (SampleType t : L.channelType)
      L.fileFormats.push_back(t == SampleType::Float && options.halfFloat ? PixelStorage::Half : PixelStorage::Float);
  } else if (allSame) {
    L.bufferType = L.channelType[0];
    L.fileFormats.assign(n, storageOf(L.bufferType));
  } else {
    L.bufferType = SampleType::Float;
    L.normalise = true;
    L.fileFormats.assign(n, PixelStorage::Float);
  }
  return L;
}

Encoded encode(ImageFormat format, const ImageBuffer& image, const std::vector<QuantizeSpec>& quantize,
               const Layout& L) {
  const size_t nch = image.channels.size(), n = L.source.size();
  const size_t bytes = bytesOf(L.bufferType);
  Encoded e;
  e.type = L.bufferType;
  const int alpha = image.channelIndex("A");
  const bool unpremultiply = format == ImageFormat::PNG && alpha >= 0;
  const bool floats = L.bufferType == SampleType::Float &&
                      std::all_of(L.channelType.begin(), L.channelType.end(),
                                  [](SampleType t) { return t == SampleType::Float; });
  bool inOrder = n == nch;
  for (size_t k = 0; k < n && inOrder; ++k) inOrder = L.source[k] == int(k);
  if (floats && !unpremultiply && inOrder) {
    // The image's floats are already what the file holds, in its order.
    e.samples = image.pixels.data();
    return e;
  }
  e.data.resize(size_t(image.width) * size_t(image.height) * n * bytes);
  e.samples = e.data.data();
  if (floats && !unpremultiply) {
    // Float files (OpenEXR's, float TIFF): the values as they are, in the file's channel order.
    float* out = reinterpret_cast<float*>(e.data.data());
    const size_t pixels = size_t(image.width) * size_t(image.height);
    for (size_t p = 0; p < pixels; ++p, out += n) {
      const float* pixel = &image.pixels[p * nch];
      for (size_t k = 0; k < n; ++k) out[k] = pixel[L.source[k]];
    }
    return e;
  }
  unsigned char* dst = e.data.data();
  for (int py = 0; py < image.height; ++py)
    for (int px = 0; px < image.width; ++px) {
      const float* pixel = &image.pixels[(size_t(py) * size_t(image.width) + size_t(px)) * nch];
      for (size_t k = 0; k < n; ++k, dst += bytes) {
        const int c = L.source[k];
        float v = pixel[c];
        if (unpremultiply && c != alpha && image.channels[size_t(c)] != "Z" && pixel[alpha] > 0.0f)
          v /= pixel[alpha];
        const QuantizeSpec& q = quantize[size_t(c)];
        const SampleType t = L.channelType[k];
        double out;
        if (t == SampleType::Float) {
          out = v;
        } else {
          out = quantizeValue(v, q, ditherNoise(image.x + px, image.y + py, c));
          if (L.normalise) out /= normalisingScale(t);
        }
        storeAs(L.bufferType, dst, out);
      }
    }
  return e;
}

}  // namespace

namespace {
// Applied when a stream opens its file: setting it must not wait for the
// module to load.
std::atomic<int> encodeThreads{0};  // 0: one per core
std::atomic<bool> syncImages{false};

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return s;
}
}  // namespace

void setImageEncodeThreads(int threads) { encodeThreads = std::max(1, threads); }
void setImageSync(bool sync) { syncImages = sync; }

ImageWriteOptions imageWriteOptionsFrom(const ParamList& displayParams) {
  ImageWriteOptions o;
  const std::string pixelType = displayParams.getString("exrpixeltype", "float");
  if (pixelType == "half") {
    o.halfFloat = true;
  } else if (pixelType != "float") {
    const Param* p = displayParams.find("exrpixeltype");
    throw RibError(p ? p->loc : FileLoc{}, "Display",
                   "parameter \"exrpixeltype\" must be \"half\" or \"float\", got " + quote(pixelType));
  }
  o.compression = displayParams.getString("compression", "");
  return o;
}

void writeImage(const std::string& path, const std::string& displayType, const ImageBuffer& image,
                const std::vector<QuantizeSpec>& quantizePerChannel, const ImageWriteOptions& options) {
  writeImage(path, imageFormatFor(displayType, path), image, quantizePerChannel, options);
}

struct ImageStream::State {
  std::string path;
  ImageFormat format;
  ImageBuffer header;  // geometry and channels; no pixels
  std::vector<QuantizeSpec> quantize;
  ImageWriteOptions options;
  Layout layout;
  ImageFileSpec spec;
  const char* module = nullptr;          // the file of the module that writes it
  std::unique_ptr<ImageFileWriter> out;  // made by the first write or commit
  std::unique_ptr<AtomicFile> file;
  int nextRow = 0;
  bool open = false;

  [[noreturn]] void fail(const std::string& why) const { throw std::runtime_error("cannot write " + path + ": " + why); }
  [[noreturn]] void failWriter(std::string why) const {
    fail(why.empty() ? std::string(module) + " failed without saying why" : why);
  }
  // Opens the temporary file through the format's module. Done on first use,
  // on the thread that writes: the constructor runs before the render, and
  // must not wait for the module to load.
  ImageFileWriter& writer() {
    if (out) return *out;
    ImageFileModule& writers = imageFileModule(module);
    if (const int threads = encodeThreads; threads > 0) writers.setEncodeThreads(threads);
    std::string error;
    out = writers.open(format, file->tempPath(), spec, &error);
    if (!out) {
      open = false;
      failWriter(error);
    }
    return *out;
  }
};

ImageStream::ImageStream(const std::string& path, ImageFormat format, const ImageBuffer& header,
                         const std::vector<QuantizeSpec>& quantize, const ImageWriteOptions& options)
    : state_(std::make_unique<State>()) {
  State& st = *state_;
  st.path = path;
  st.format = format;
  st.header = header;
  st.header.pixels.clear();
  st.quantize = quantize;
  st.options = options;
  const ImageBuffer& image = st.header;
  // Everything that can be checked is checked before the file system is touched.
  if (image.width <= 0 || image.height <= 0)
    st.fail("the image is empty (" + std::to_string(image.width) + " x " + std::to_string(image.height) + ")");
  if (image.channels.empty()) st.fail("the image has no channels");
  if (quantize.size() != image.channels.size())
    st.fail("got " + std::to_string(quantize.size()) + " quantize settings for " +
            std::to_string(image.channels.size()) + " channels");
  if (image.x < 0 || image.y < 0 || image.x + image.width > image.displayWidth() ||
      image.y + image.height > image.displayHeight())
    st.fail("the data window does not fit the display window");
  for (size_t c = 0; c < quantize.size(); ++c) {
    try {
      validateQuantize(quantize[c], image.channels[c]);
    } catch (const std::exception& e) {
      st.fail(e.what());
    }
  }

  st.layout = plan(format, image, quantize, options, path);
  const Layout& layout = st.layout;
  ImageFileSpec& spec = st.spec;
  spec.width = image.width;
  spec.height = image.height;
  spec.x = image.x;
  spec.y = image.y;
  spec.fullWidth = image.displayWidth();
  spec.fullHeight = image.displayHeight();
  for (int c : layout.source) spec.channelNames.push_back(image.channels[size_t(c)]);
  spec.channelStorage = layout.fileFormats;
  spec.software = "NetReyes";
  if (!options.compression.empty())
    spec.compression = lower(options.compression);
  else if (format == ImageFormat::OpenEXR)
    // Lossless zip at level 1 (igzip's): rendered float pixels are noisy and
    // barely compress, so levels 3 and up (libdeflate's) take 4x its time or
    // more for files 4-5% smaller.
    spec.compression = "zip:1";
  else if (format == ImageFormat::TIFF)
    spec.compression = "zip";
  else if (format == ImageFormat::JPEG)
    spec.compression = "jpeg:98";
  spec.unassociatedAlpha = format == ImageFormat::PNG;  // divided in encode()
  // Only the module this image needs must be there (OpenImageIO's only for
  // JPEG and the like); found missing now, not after the render.
  st.module = options.writerModule ? options.writerModule : imageFileModuleFor(format, spec.compression);
  try {
    checkImageFileModuleFound(st.module);
  } catch (const std::exception& e) {
    st.fail(e.what());
  }

  st.file = std::make_unique<AtomicFile>(path);
  st.open = true;
  st.nextRow = image.y;
}

ImageStream::~ImageStream() {
  // Not committed: close the file; the AtomicFile removes the temporary.
  if (state_ && state_->open && state_->out) state_->out->close();
}

void ImageStream::write(const ImageBuffer& rows) {
  State& st = *state_;
  if (!st.open) st.fail("the image is already complete");
  if (rows.width != st.header.width || rows.x != st.header.x || rows.channels != st.header.channels ||
      rows.y != st.nextRow || rows.height <= 0 || rows.y + rows.height > st.header.y + st.header.height ||
      rows.pixels.size() != size_t(rows.width) * size_t(rows.height) * rows.channels.size())
    st.fail("rows " + std::to_string(rows.y) + " to " + std::to_string(rows.y + rows.height) +
            " do not continue the image (next row " + std::to_string(st.nextRow) + ")");
  const Encoded encoded = encode(st.format, rows, st.quantize, st.layout);
  if (!st.writer().writeScanlines(rows.y, rows.y + rows.height, storageOf(encoded.type), encoded.samples)) {
    const std::string why = st.out->error();
    st.out->close();
    st.open = false;
    st.failWriter(why);
  }
  st.nextRow = rows.y + rows.height;
}

void ImageStream::commit() {
  State& st = *state_;
  if (!st.open) st.fail("the image was abandoned");
  if (st.nextRow != st.header.y + st.header.height)
    st.fail("only rows up to " + std::to_string(st.nextRow) + " of " +
            std::to_string(st.header.y + st.header.height) + " were written");
  ImageFileWriter& writer = st.writer();
  st.open = false;
  if (!writer.close()) st.failWriter(writer.error());
  st.out.reset();
  if (st.options.beforeCommit) st.options.beforeCommit(st.file->tempPath());
  st.file->commit(syncImages ? AtomicFile::Durability::Synced : AtomicFile::Durability::Renamed);
}

void writeImage(const std::string& path, ImageFormat format, const ImageBuffer& image,
                const std::vector<QuantizeSpec>& quantize, const ImageWriteOptions& options) {
  if (image.pixels.size() != size_t(std::max(0, image.width)) * size_t(std::max(0, image.height)) * image.channels.size())
    throw std::runtime_error("cannot write " + path + ": the pixel array holds " + std::to_string(image.pixels.size()) +
                             " floats, expected " +
                             std::to_string(size_t(std::max(0, image.width)) * size_t(std::max(0, image.height)) *
                                            image.channels.size()));
  ImageStream stream(path, format, image, quantize, options);
  stream.write(image);
  stream.commit();
}

}  // namespace reyes
