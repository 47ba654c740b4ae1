#include "core/util/quote.h"

#include <cstdio>

namespace reyes {

namespace {

// The length of the longest prefix of at most `maxBytes` bytes that does not
// end inside a UTF-8 character.
size_t prefixLength(std::string_view text, size_t maxBytes) {
  if (text.size() <= maxBytes) return text.size();
  size_t n = maxBytes;
  // Back off continuation bytes (10xxxxxx): at most three of them.
  for (int k = 0; k < 3 && n > 0 && (static_cast<unsigned char>(text[n]) & 0xC0) == 0x80; ++k) --n;
  return n;
}

std::string lengthNote(size_t bytes) { return " (" + std::to_string(bytes) + " bytes)"; }

}  // namespace

std::string clipped(std::string_view text, size_t maxBytes) {
  if (text.size() <= maxBytes) return std::string(text);
  std::string out(text.substr(0, prefixLength(text, maxBytes)));
  out += "...";
  out += lengthNote(text.size());
  return out;
}

std::string quote(std::string_view text, size_t maxBytes) {
  const size_t shown = prefixLength(text, maxBytes);
  std::string out = "\"";
  for (char c : text.substr(0, shown)) {
    const auto u = static_cast<unsigned char>(c);
    if (c == '\n') {
      out += "\\n";
    } else if (c == '\t') {
      out += "\\t";
    } else if (u < 0x20 || u == 0x7f) {
      char buffer[8];
      std::snprintf(buffer, sizeof buffer, "\\x%02x", unsigned(u));
      out += buffer;
    } else {
      out += c;
    }
  }
  if (shown < text.size()) return out + "...\"" + lengthNote(text.size());
  return out + "\"";
}

}  // namespace reyes
