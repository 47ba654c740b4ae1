// libreyes_exr.so: OpenEXR files through OpenEXR's C library (OpenEXRCore,
// see image_file_module.h), written as OpenImageIO wrote them: scanlines in
// increasing y, the data window inside a display window at the origin, the
// default screen window and pixel aspect, a Software attribute.
//
// ZIP and ZIPS chunks (the default, and what nearly every renderer writes)
// are packed and compressed here (core/io/zip_chunk_compressor.h: igzip or
// libdeflate), several chunks at once on the encode threads: OpenEXR's own
// ZIP codec (zlib) costs several times the CPU, and the farm's dispatcher
// spends most of its time there. Every other compression goes through
// OpenEXRCore's own codecs. The C library links only zlib: the module loads
// in a fraction of the C++ library's time.
#include <Imath/half.h>
#include <openexr.h>

#include <algorithm>
#include <cstring>
#include <memory>
#include <numeric>
#include <string>
#include <thread>
#include <vector>

#include "core/io/coalesced_file.h"
#include "core/io/image_file_module.h"
#include "core/io/zip_chunk_compressor.h"
#include "core/util/default_init_allocator.h"
#include "core/util/usable_cores.h"

namespace reyes {
namespace {

struct Compression {
  exr_compression_t type = EXR_COMPRESSION_ZIP;
  int level = 0;  // 0: the codec's default
};

// OpenImageIO's names ("zip", "zip:1", "dwaa:45", ...); anything else is zip, as there.
Compression parseCompression(const std::string& compression) {
  const size_t colon = compression.find(':');
  const std::string method = compression.substr(0, colon);
  Compression c;
  c.level = colon == std::string::npos ? 0 : std::atoi(compression.c_str() + colon + 1);
  if (method == "none") c.type = EXR_COMPRESSION_NONE;
  else if (method == "rle") c.type = EXR_COMPRESSION_RLE;
  else if (method == "zips") c.type = EXR_COMPRESSION_ZIPS;
  else if (method == "piz") c.type = EXR_COMPRESSION_PIZ;
  else if (method == "pxr24") c.type = EXR_COMPRESSION_PXR24;
  else if (method == "b44") c.type = EXR_COMPRESSION_B44;
  else if (method == "b44a") c.type = EXR_COMPRESSION_B44A;
  else if (method == "dwaa") c.type = EXR_COMPRESSION_DWAA;
  else if (method == "dwab") c.type = EXR_COMPRESSION_DWAB;
  return c;
}

bool compressedHere(exr_compression_t c) {
  return c == EXR_COMPRESSION_ZIP || c == EXR_COMPRESSION_ZIPS || c == EXR_COMPRESSION_NONE;
}

class Writer final : public ImageFileWriter {
 public:
  Writer(const std::string& path, const ImageFileSpec& s, int threads)
      : spec_(s), threads_(std::max(1, threads)), file_(path) {
    if (!file_.error().empty()) {
      fail(file_.error());
      return;
    }
    exr_context_initializer_t init = EXR_DEFAULT_CONTEXT_INITIALIZER;
    init.user_data = this;
    // The file is ours: its writes are gathered (core/io/coalesced_file.h).
    init.write_fn = [](exr_const_context_t ctxt, void* self, const void* buffer, uint64_t size, uint64_t offset,
                       exr_stream_error_func_ptr_t error) -> int64_t {
      CoalescedFile& file = static_cast<Writer*>(self)->file_;
      if (file.write(buffer, size, offset)) return int64_t(size);
      error(ctxt, EXR_ERR_WRITE_IO, "%s", file.error().c_str());
      return -1;
    };
    init.error_handler_fn = [](exr_const_context_t ctxt, exr_result_t code, const char* message) {
      void* self = nullptr;
      exr_get_user_data(ctxt, &self);
      static_cast<Writer*>(self)->fail(std::string(message ? message : exr_get_default_error_message(code)));
    };
    compression_ = parseCompression(s.compression);
    if (!check(exr_start_write(&ctxt_, path.c_str(), EXR_WRITE_FILE_DIRECTLY, &init))) return;
    exr_attr_box2i_t display{{0, 0}, {s.fullWidth - 1, s.fullHeight - 1}};
    exr_attr_box2i_t data{{s.x, s.y}, {s.x + s.width - 1, s.y + s.height - 1}};
    exr_attr_v2f_t centre{0, 0};
    if (!check(exr_add_part(ctxt_, "", EXR_STORAGE_SCANLINE, &part_)) ||
        !check(exr_initialize_required_attr(ctxt_, part_, &display, &data, 1.f, &centre, 1.f,
                                            EXR_LINEORDER_INCREASING_Y, compression_.type)))
      return;
    // A file's channels are in alphabetical order; the caller's are not.
    order_.resize(s.channelNames.size());
    std::iota(order_.begin(), order_.end(), size_t(0));
    std::sort(order_.begin(), order_.end(), [&](size_t a, size_t b) { return s.channelNames[a] < s.channelNames[b]; });
    for (size_t c : order_) {
      if (exr_add_channel(ctxt_, part_, s.channelNames[c].c_str(), fileType(s.channelStorage[c]),
                          EXR_PERCEPTUALLY_LOGARITHMIC, 1, 1) != EXR_ERR_SUCCESS) {
        fail("cannot add channel " + s.channelNames[c]);
        return;
      }
      lineBytes_ += size_t(s.width) * bytesOf(s.channelStorage[c]);
    }
    if (compression_.level > 0 && (compression_.type == EXR_COMPRESSION_ZIP || compression_.type == EXR_COMPRESSION_ZIPS))
      check(exr_set_zip_compression_level(ctxt_, part_, compression_.level));
    if (compression_.level > 0 && (compression_.type == EXR_COMPRESSION_DWAA || compression_.type == EXR_COMPRESSION_DWAB))
      check(exr_set_dwa_compression_level(ctxt_, part_, float(compression_.level)));
    if (!s.software.empty()) check(exr_attr_set_string(ctxt_, part_, "Software", s.software.c_str()));
    if (!error_.empty() || !check(exr_write_header(ctxt_))) return;
    check(exr_get_scanlines_per_chunk(ctxt_, part_, &linesPerChunk_));
    nextChunk_ = s.y;
  }

  ~Writer() override {
    if (ctxt_) exr_finish(&ctxt_);
    file_.close();
  }

  bool writeScanlines(int y0, int y1, PixelStorage type, const void* data) override {
    if (type != PixelStorage::Float) return fail("the OpenEXR writer takes float pixels");
    if (!error_.empty()) return false;
    const float* rows = static_cast<const float*>(data);
    const size_t channels = spec_.channelNames.size();
    // Rows are packed as a chunk holds them: per line, each channel's run.
    for (int y = y0; y < y1; ++y, rows += size_t(spec_.width) * channels) {
      const size_t at = pending_.size();
      pending_.resize(at + lineBytes_);
      uint8_t* out = pending_.data() + at;
      for (size_t c : order_) {
        if (spec_.channelStorage[c] == PixelStorage::Half) {
          for (int x = 0; x < spec_.width; ++x, out += 2) {
            const uint16_t h = imath_float_to_half(rows[size_t(x) * channels + c]);
            std::memcpy(out, &h, 2);
          }
        } else {
          for (int x = 0; x < spec_.width; ++x, out += 4) std::memcpy(out, &rows[size_t(x) * channels + c], 4);
        }
      }
    }
    pendingLines_ += y1 - y0;
    return writeChunks(false);
  }

  bool close() override {
    if (!ctxt_) return error_.empty();
    writeChunks(true);
    const exr_result_t result = exr_finish(&ctxt_);
    ctxt_ = nullptr;
    if (!file_.close()) fail(file_.error());
    return check(result) && error_.empty();
  }

  std::string error() const override { return error_; }

 private:
  static exr_pixel_type_t fileType(PixelStorage s) { return s == PixelStorage::Half ? EXR_PIXEL_HALF : EXR_PIXEL_FLOAT; }
  static size_t bytesOf(PixelStorage s) { return s == PixelStorage::Half ? 2 : 4; }

  bool check(exr_result_t result) {
    if (result == EXR_ERR_SUCCESS) return true;
    return fail(exr_get_default_error_message(result));
  }
  bool fail(const std::string& why) {
    if (error_.empty()) error_ = why;
    return false;
  }

  // Writes every complete chunk of pending_ (and, at the end, what is left).
  bool writeChunks(bool last) {
    const int end = spec_.y + spec_.height;
    std::vector<int> starts;
    size_t offset = 0;
    while (nextChunk_ < end && pendingLines_ > 0) {
      const int lines = std::min(linesPerChunk_, end - nextChunk_);
      const int take = std::min(lines, pendingLines_);
      if (take < lines && !last) break;
      const size_t bytes = size_t(take) * lineBytes_;
      // Into a buffer kept from earlier chunks: a chunk is half a megabyte
      // or more, and fresh buffers would be fresh pages to fault in.
      if (chunks_.size() <= starts.size()) chunks_.emplace_back();
      chunks_[starts.size()].assign(pending_.begin() + std::ptrdiff_t(offset),
                                    pending_.begin() + std::ptrdiff_t(offset + bytes));
      starts.push_back(nextChunk_);
      offset += bytes;
      pendingLines_ -= take;
      nextChunk_ += linesPerChunk_;
    }
    pending_.erase(pending_.begin(), pending_.begin() + std::ptrdiff_t(offset));
    if (starts.empty()) return error_.empty();
    if (compressedHere(compression_.type)) return writeCompressedHere(starts);
    for (size_t k = 0; k < starts.size() && error_.empty(); ++k) encodeWithOpenExr(starts[k], chunks_[k]);
    return error_.empty();
  }

  // ZIP, ZIPS and no compression: the chunks (chunks_[k] for each of
  // `starts`) compressed on up to threads_ threads, written in order.
  bool writeCompressedHere(const std::vector<int>& starts) {
    const size_t count = starts.size();
    if (compression_.type != EXR_COMPRESSION_NONE) {
      const int level = compression_.level > 0 ? compression_.level : kDefaultLevel;
      // A thread per quarter megabyte at most: below that, starting one costs more than it saves.
      size_t bytes = 0;
      for (size_t k = 0; k < count; ++k) bytes += chunks_[k].size();
      const size_t workers = std::max<size_t>(1, std::min({count, size_t(threads_), bytes >> 18}));
      // A compressor (its tables, up to 1 MiB) and buffers per thread, kept for the file.
      while (encoders_.size() < workers) encoders_.push_back({std::make_unique<ZipChunkCompressor>(level), {}});
      auto work = [&](size_t first) {
        Encoder& e = encoders_[first];
        for (size_t k = first; k < count; k += workers) {
          e.compressor->compress(chunks_[k], e.out);
          chunks_[k].swap(e.out);
        }
      };
      std::vector<std::thread> helpers;
      for (size_t w = 1; w < workers; ++w) helpers.emplace_back(work, w);
      work(0);
      for (auto& t : helpers) t.join();
    }
    for (size_t k = 0; k < count && error_.empty(); ++k)
      check(exr_write_scanline_chunk(ctxt_, part_, starts[k], chunks_[k].data(), chunks_[k].size()));
    return error_.empty();
  }

  // Every other compression: OpenEXRCore's codec for the chunk at line y.
  void encodeWithOpenExr(int y, std::vector<uint8_t>& packed) {
    exr_chunk_info_t info;
    if (!check(exr_write_scanline_chunk_info(ctxt_, part_, y, &info))) return;
    exr_encode_pipeline_t encoder;
    if (!check(exr_encoding_initialize(ctxt_, part_, &info, &encoder))) return;
    size_t channelOffset = 0;
    for (int16_t c = 0; c < encoder.channel_count; ++c) {
      exr_coding_channel_info_t& ch = encoder.channels[c];
      const size_t bytes = size_t(ch.bytes_per_element);
      ch.encode_from_ptr = packed.data() + channelOffset;
      ch.user_pixel_stride = int32_t(bytes);
      ch.user_line_stride = int32_t(lineBytes_);
      ch.user_bytes_per_element = ch.bytes_per_element;
      ch.user_data_type = ch.data_type;
      channelOffset += size_t(spec_.width) * bytes;
    }
    if (check(exr_encoding_choose_default_routines(ctxt_, part_, &encoder))) check(exr_encoding_run(ctxt_, part_, &encoder));
    exr_encoding_destroy(ctxt_, &encoder);
  }

  // "zip" without a level: libdeflate's level 4, about zlib's ratio at a
  // third of its time (the renderer's own default is "zip:1").
  static constexpr int kDefaultLevel = 4;

  ImageFileSpec spec_;
  int threads_;
  CoalescedFile file_;
  struct Encoder {
    std::unique_ptr<ZipChunkCompressor> compressor;
    std::vector<uint8_t> out;
  };
  std::vector<Encoder> encoders_;             // one per compressing thread, kept for the file
  std::vector<std::vector<uint8_t>> chunks_;  // the chunks being written, buffers kept for the file
  Compression compression_;
  exr_context_t ctxt_ = nullptr;
  int part_ = 0;
  int32_t linesPerChunk_ = 1;
  std::vector<size_t> order_;    // the caller's channel index of each file channel
  size_t lineBytes_ = 0;         // one packed line, every channel
  UninitializedVector<uint8_t> pending_;  // packed lines not yet written (grown without zeroing)
  int pendingLines_ = 0;
  int nextChunk_ = 0;  // first line of the next chunk to write
  std::string error_;
};

class Module final : public ImageFileModule {
 public:
  void setEncodeThreads(int threads) override { threads_ = threads; }

  std::unique_ptr<ImageFileWriter> open(ImageFormat, const std::string& path, const ImageFileSpec& spec,
                                        std::string* error) override {
    // OpenImageIO's default too: one thread per core.
    const int threads = threads_ > 0 ? threads_ : usableCores();
    auto writer = std::make_unique<Writer>(path, spec, threads);
    if (!writer->error().empty()) {
      *error = path + ": " + writer->error();
      return nullptr;
    }
    return writer;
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
