// OpenEXR's ZIP chunk: the bytes split into two halves (even, odd), each
// byte replaced by its difference from the one before, then deflated in the
// zlib format. Levels 1 and 2 deflate with ISA-L's igzip, 3 to 12 with
// libdeflate: on a rendered 1920x1080 float RGBA frame, igzip's level 1
// takes a third of libdeflate's level 1 for a file 3.7% larger, its level 2
// under half for 2.1% larger (the README's EXR section has the figures).
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "core/util/default_init_allocator.h"

namespace reyes {

class ZipChunkCompressor {
 public:
  explicit ZipChunkCompressor(int level);  // 1 to 12 (clamped)
  ~ZipChunkCompressor();
  ZipChunkCompressor(const ZipChunkCompressor&) = delete;
  ZipChunkCompressor& operator=(const ZipChunkCompressor&) = delete;

  // The chunk's bytes as the file stores them: compressed, or `raw` itself
  // when compressing would not make it smaller (OpenEXR's rule).
  void compress(const std::vector<uint8_t>& raw, std::vector<uint8_t>& out);

 private:
  int level_;
  struct LibDeflate;
  std::unique_ptr<LibDeflate> libdeflate_;  // levels 3 to 12
  // Levels 1 and 2: igzip's hash table and tokens, not zeroed: igzip
  // clears the table itself and a small chunk touches few of the tokens.
  UninitializedVector<uint8_t> igzipLevelBuffer_;
  std::vector<uint8_t> split_, delta_;  // kept between chunks: no fresh pages per chunk
};

}  // namespace reyes
