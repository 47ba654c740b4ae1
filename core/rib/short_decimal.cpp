#include "core/rib/short_decimal.h"

#include <cstdint>

namespace reyes {

size_t readShortDecimal(std::string_view text, double& out) {
  // Up to 15 digits the integer they spell is below 2^53, so it converts to a
  // double exactly, and so does every power of ten up to 1e15. One IEEE
  // division of the two is then correctly rounded (Clinger's fast path).
  static constexpr double kPowersOfTen[] = {1e0, 1e1, 1e2,  1e3,  1e4,  1e5,  1e6,  1e7,
                                            1e8, 1e9, 1e10, 1e11, 1e12, 1e13, 1e14, 1e15};
  constexpr ptrdiff_t kMaxDigits = 15;
  const char* p = text.data();
  const char* const end = p + text.size();
  const bool negative = p != end && *p == '-';
  if (negative) ++p;
  uint64_t mantissa = 0;  // may wrap with too many digits, which are refused below
  auto readDigits = [&] {
    const char* start = p;
    for (; p != end && *p >= '0' && *p <= '9'; ++p) mantissa = mantissa * 10 + uint64_t(*p - '0');
    return p - start;
  };
  ptrdiff_t digits = readDigits(), fractionDigits = 0;
  if (p != end && *p == '.') {
    ++p;
    fractionDigits = readDigits();
    digits += fractionDigits;
  }
  if (digits == 0 || digits > kMaxDigits) return 0;
  const double magnitude = double(mantissa) / kPowersOfTen[fractionDigits];
  out = negative ? -magnitude : magnitude;  // "-0" is -0.0, as from_chars has it
  return size_t(p - text.data());
}

}  // namespace reyes
