#include "core/rib/gzip.h"

#include <zlib.h>

#include <algorithm>

namespace reyes {

bool isGzip(std::string_view bytes) {
  return bytes.size() >= 2 && static_cast<unsigned char>(bytes[0]) == 0x1f &&
         static_cast<unsigned char>(bytes[1]) == 0x8b;
}

namespace {

// Owns a zlib stream so every return path ends it.
struct InflateStream {
  z_stream z{};
  bool open = false;
  ~InflateStream() {
    if (open) inflateEnd(&z);
  }
};

std::string at(size_t offset, size_t size) {
  return "at byte " + std::to_string(offset) + " of " + std::to_string(size);
}

}  // namespace

InflateResult inflateGzip(std::string_view compressed, size_t maxBytes) {
  InflateResult result;
  InflateStream stream;
  // 16 + MAX_WBITS: a gzip header and trailer (CRC-32 and length checked).
  if (inflateInit2(&stream.z, 16 + MAX_WBITS) != Z_OK) {
    result.error = "cannot start zlib's inflate";
    return result;
  }
  stream.open = true;
  const size_t size = compressed.size();
  size_t consumed = 0;  // input bytes zlib has taken, across members
  stream.z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(compressed.data()));
  // zlib counts in uInt; a RIB over 4 GiB compressed is fed in pieces.
  auto feed = [&] {
    if (stream.z.avail_in == 0 && consumed < size) {
      stream.z.avail_in = uInt(std::min<size_t>(size - consumed, size_t(1) << 30));
    }
  };
  std::string& out = result.text;
  // Compressed RIB is typically 5-10x smaller; grow from there.
  out.resize(std::min(maxBytes + 1, std::max<size_t>(size * 4, 4096)));
  size_t produced = 0;
  while (true) {
    feed();
    if (produced > maxBytes) {
      result.text.clear();
      result.error = "gzip stream inflates to more than " + std::to_string(maxBytes) +
                     " bytes (the limit for one file); refused " + at(consumed, size);
      return result;
    }
    if (produced == out.size()) out.resize(std::min(maxBytes + 1, out.size() * 2));
    stream.z.next_out = reinterpret_cast<Bytef*>(out.data() + produced);
    stream.z.avail_out = uInt(std::min<size_t>(out.size() - produced, size_t(1) << 30));
    const uInt inBefore = stream.z.avail_in, outBefore = stream.z.avail_out;
    const int status = inflate(&stream.z, Z_NO_FLUSH);
    consumed += inBefore - stream.z.avail_in;
    produced += outBefore - stream.z.avail_out;
    if (status == Z_STREAM_END) {
      // Another member may follow; anything else after the trailer is garbage.
      if (consumed == size) break;
      if (!isGzip(compressed.substr(consumed))) {
        result.text.clear();
        result.error = "trailing bytes after the gzip stream " + at(consumed, size);
        return result;
      }
      inflateReset(&stream.z);
      continue;
    }
    if (status == Z_OK) continue;
    if (status == Z_BUF_ERROR && consumed == size && stream.z.avail_out > 0) {
      result.text.clear();
      result.error = "truncated gzip stream: it ends " + at(consumed, size) + " before its last block";
      return result;
    }
    if (status == Z_BUF_ERROR) continue;  // needs more output room
    result.text.clear();
    result.error = "corrupt gzip data " + at(consumed, size) + " (" +
                   (stream.z.msg ? stream.z.msg : "zlib error " + std::to_string(status)) + ")";
    return result;
  }
  out.resize(produced);
  return result;
}

}  // namespace reyes
