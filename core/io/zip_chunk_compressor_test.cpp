#include "core/io/zip_chunk_compressor.h"

#include <gtest/gtest.h>
#include <libdeflate.h>

#include <cstring>
#include <random>

namespace reyes {
namespace {

// OpenEXR's ZIP decoding: inflate, undo the byte differences, interleave the halves.
std::vector<uint8_t> decode(const std::vector<uint8_t>& stored, size_t rawSize) {
  if (stored.size() == rawSize) return stored;  // stored as it was
  std::vector<uint8_t> delta(rawSize);
  libdeflate_decompressor* d = libdeflate_alloc_decompressor();
  size_t got = 0;
  const libdeflate_result r = libdeflate_zlib_decompress(d, stored.data(), stored.size(), delta.data(), rawSize, &got);
  libdeflate_free_decompressor(d);
  EXPECT_EQ(r, LIBDEFLATE_SUCCESS);
  EXPECT_EQ(got, rawSize);
  for (size_t i = 1; i < rawSize; ++i) delta[i] = uint8_t(delta[i - 1] + delta[i] - 128);
  std::vector<uint8_t> raw(rawSize);
  const size_t half = (rawSize + 1) / 2;
  for (size_t i = 0; i < rawSize; ++i) raw[i] = i % 2 ? delta[half + i / 2] : delta[i / 2];
  return raw;
}

// A chunk of float pixels as a renderer makes them: smooth values with a little noise.
std::vector<uint8_t> floatChunk(size_t floats, float noise) {
  std::mt19937 random(3);
  std::uniform_real_distribution<float> jitter(-noise, noise);
  std::vector<uint8_t> bytes(floats * 4);
  for (size_t i = 0; i < floats; ++i) {
    const float v = 0.5f + 0.25f * float(i % 640) / 640.0f + jitter(random);
    std::memcpy(&bytes[i * 4], &v, 4);
  }
  return bytes;
}

TEST(ZipChunkCompressor, EveryLevelDecodesToTheChunk) {
  // igzip's levels (1, 2), libdeflate's (3 to 12), odd and even sizes, a
  // chunk larger than igzip's token buffer holds at once.
  for (int level : {1, 2, 3, 4, 12})
    for (size_t floats : {size_t(1), size_t(1001), size_t(16 * 1920 * 4)}) {
      ZipChunkCompressor compressor(level);
      for (size_t extra : {size_t(0), size_t(1)}) {
        std::vector<uint8_t> raw = floatChunk(floats, 1e-3f);
        raw.resize(raw.size() + extra, 7);
        std::vector<uint8_t> stored;
        compressor.compress(raw, stored);
        EXPECT_LE(stored.size(), raw.size());
        EXPECT_EQ(decode(stored, raw.size()), raw) << "level " << level << ", " << raw.size() << " bytes";
      }
    }
}

TEST(ZipChunkCompressor, CompressesWhatCompresses) {
  const std::vector<uint8_t> raw = floatChunk(16 * 1920 * 4, 0);
  for (int level : {1, 2, 4}) {
    ZipChunkCompressor compressor(level);
    std::vector<uint8_t> stored;
    compressor.compress(raw, stored);
    EXPECT_LT(stored.size(), raw.size() / 10) << "level " << level;
  }
}

TEST(ZipChunkCompressor, StoresWhatDoesNotCompress) {
  std::mt19937 random(5);
  std::vector<uint8_t> raw(100000);
  for (uint8_t& b : raw) b = uint8_t(random());
  for (int level : {1, 2, 4}) {
    ZipChunkCompressor compressor(level);
    std::vector<uint8_t> stored;
    compressor.compress(raw, stored);
    EXPECT_EQ(stored, raw) << "level " << level;
  }
}

TEST(ZipChunkCompressor, TheSameChunkGivesTheSameBytesWhateverCameBefore) {
  // A compressor reused across chunks (one per encode thread) must not carry
  // state from one chunk into the next: the farm's image is the single process's.
  const std::vector<uint8_t> a = floatChunk(16 * 1920 * 4, 1e-2f), b = floatChunk(5000, 0);
  for (int level : {1, 2, 4}) {
    ZipChunkCompressor fresh(level), used(level);
    std::vector<uint8_t> once, again;
    fresh.compress(a, once);
    used.compress(b, again);
    used.compress(a, again);
    EXPECT_EQ(once, again) << "level " << level;
  }
}

}  // namespace
}  // namespace reyes
