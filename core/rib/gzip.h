#pragma once
// gzip-compressed RIB: recognised by its magic bytes (1f 8b) and inflated
// through zlib before the lexer sees it, for the main file and every archive.
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

namespace reyes {

// Whether `bytes` start with the gzip magic number.
bool isGzip(std::string_view bytes);

struct InflateResult {
  std::string text;   // the decompressed bytes, when `error` is empty
  std::string error;  // "corrupt gzip data at byte 17 of 120 (invalid block type)"
};

// Inflates every gzip member in `compressed` (concatenated members are one
// stream, as gunzip reads them). More than `maxBytes` of output is an error:
// a few kilobytes can inflate to gigabytes.
InflateResult inflateGzip(std::string_view compressed, size_t maxBytes);

}  // namespace reyes
