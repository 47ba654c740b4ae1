#include "core/io/zip_chunk_compressor.h"

#include <isa-l/igzip_lib.h>
#include <libdeflate.h>

#include <algorithm>

namespace reyes {

struct ZipChunkCompressor::LibDeflate {
  explicit LibDeflate(int level) : compressor(libdeflate_alloc_compressor(level)) {}
  ~LibDeflate() { libdeflate_free_compressor(compressor); }
  libdeflate_compressor* compressor;
};

namespace {
constexpr int kLastIgzipLevel = 2;
}

ZipChunkCompressor::ZipChunkCompressor(int level) : level_(std::clamp(level, 1, 12)) {
  if (level_ > kLastIgzipLevel)
    libdeflate_ = std::make_unique<LibDeflate>(level_);
  else
    igzipLevelBuffer_.resize(level_ == 1 ? ISAL_DEF_LVL1_DEFAULT : ISAL_DEF_LVL2_DEFAULT);
}

ZipChunkCompressor::~ZipChunkCompressor() = default;

void ZipChunkCompressor::compress(const std::vector<uint8_t>& raw, std::vector<uint8_t>& out) {
  const size_t n = raw.size(), pairs = n / 2;
  split_.resize(n);
  delta_.resize(n);
  // Plain loops over separate buffers, which the compiler vectorises.
  const uint8_t* in = raw.data();
  uint8_t* even = split_.data();
  uint8_t* odd = split_.data() + (n + 1) / 2;
  for (size_t j = 0; j < pairs; ++j) even[j] = in[2 * j];
  for (size_t j = 0; j < pairs; ++j) odd[j] = in[2 * j + 1];
  if (n % 2) even[pairs] = in[n - 1];
  const uint8_t* s = split_.data();
  uint8_t* d = delta_.data();
  if (n) d[0] = s[0];
  for (size_t i = 1; i < n; ++i) d[i] = uint8_t(s[i] - s[i - 1] + 128);

  size_t size = 0;
  if (libdeflate_) {
    out.resize(libdeflate_zlib_compress_bound(libdeflate_->compressor, n));
    size = libdeflate_zlib_compress(libdeflate_->compressor, d, n, out.data(), out.size());
  } else if (n > 0) {
    // Room for no more than the raw chunk: output that does not fit is not smaller.
    out.resize(n);
    isal_zstream z{};  // zeroed: igzip's init leaves some of its state to the caller
    isal_deflate_stateless_init(&z);
    z.level = uint32_t(level_);
    z.level_buf = igzipLevelBuffer_.data();
    z.level_buf_size = uint32_t(igzipLevelBuffer_.size());
    z.gzip_flag = IGZIP_ZLIB;
    z.end_of_stream = 1;
    z.flush = NO_FLUSH;
    z.next_in = d;
    z.avail_in = uint32_t(n);
    z.next_out = out.data();
    z.avail_out = uint32_t(out.size());
    if (isal_deflate_stateless(&z) == COMP_OK) size = z.total_out;
  }
  if (size == 0 || size >= n)
    out = raw;
  else
    out.resize(size);
}

}  // namespace reyes
