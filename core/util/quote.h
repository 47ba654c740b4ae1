#pragma once
// User text in a diagnostic, bounded: a 50 MB shader name must not put 50 MB
// on stderr, and a string holding newlines must not forge log lines.
#include <cstddef>
#include <string>
#include <string_view>

namespace reyes {

// How much of one piece of user text a diagnostic shows.
inline constexpr size_t kQuotedBytes = 80;

// The text itself when it is short; else its first `maxBytes` bytes (cut at a
// UTF-8 character boundary), "..." and its full length: "abc... (5000 bytes)".
std::string clipped(std::string_view text, size_t maxBytes = kQuotedBytes);

// `text` in double quotes, clipped, with control characters escaped
// ("\n", "\x01"): "aaaa..." (50000000 bytes).
std::string quote(std::string_view text, size_t maxBytes = kQuotedBytes);

}  // namespace reyes
