#include "farm/crc32.h"

#include <gtest/gtest.h>

#include <string>

namespace reyes::farm {
namespace {

// The bitwise definition, to check the table-driven one against.
uint32_t slowCrc32(const std::string& s) {
  uint32_t c = 0xFFFFFFFFu;
  for (unsigned char byte : s) {
    c ^= byte;
    for (int k = 0; k < 8; ++k) c = (c & 1) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
  }
  return c ^ 0xFFFFFFFFu;
}

TEST(Crc32, MatchesTheStandardCheckValue) { EXPECT_EQ(crc32("123456789", 9), 0xCBF43926u); }

TEST(Crc32, MatchesTheBitwiseDefinitionAtEveryLength) {
  std::string s;
  for (int n = 0; n < 100; ++n) {
    EXPECT_EQ(crc32(s.data(), s.size()), slowCrc32(s)) << "length " << n;
    s += char(n * 37 + 11);
  }
}

}  // namespace
}  // namespace reyes::farm
