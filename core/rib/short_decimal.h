#pragma once
// A fast, exact reading of the short decimals most RIB numbers are ("0.825",
// "-12", "360"), for the lexer to try before its general number syntax and
// std::from_chars.
#include <cstddef>
#include <string_view>

namespace reyes {

// Reads the [-]digits[.digits] that `text` starts with and returns its length,
// with its value in `out`: the correctly rounded double, the one from_chars
// gives. Returns 0, leaving `out` alone, when there is no digit or more than
// 15 of them. What follows is for the caller to check (an exponent, a
// delimiter).
size_t readShortDecimal(std::string_view text, double& out);

}  // namespace reyes
