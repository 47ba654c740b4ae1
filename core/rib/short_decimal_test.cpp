#include "core/rib/short_decimal.h"

#include <gtest/gtest.h>

#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <random>
#include <string>

namespace reyes {
namespace {

double viaFromChars(std::string_view text) {
  double value = 0;
  std::from_chars(text.data(), text.data() + text.size(), value);
  return value;
}

TEST(ShortDecimal, ReadsPlainDecimals) {
  for (std::string_view text : {"0", "1", "-1", "360", "0.825", "-0.696", ".5", "5.", "-.25", "007", "123456789012345",
                                "0.00000000000001", "9.99999999999999"}) {
    double value = 42;
    ASSERT_EQ(readShortDecimal(text, value), text.size()) << text;
    EXPECT_EQ(value, viaFromChars(text)) << text;
  }
}

TEST(ShortDecimal, StopsWhereTheDecimalEnds) {
  double value = 0;
  EXPECT_EQ(readShortDecimal("1.5e3", value), 3u);
  EXPECT_EQ(value, 1.5);
  EXPECT_EQ(readShortDecimal("-2]", value), 2u);
  EXPECT_EQ(value, -2);
  EXPECT_EQ(readShortDecimal("1.2.3", value), 3u);
}

TEST(ShortDecimal, MinusZeroKeepsItsSign) {
  double value = 1;
  ASSERT_EQ(readShortDecimal("-0", value), 2u);
  EXPECT_EQ(value, 0.0);
  EXPECT_TRUE(std::signbit(value));
}

TEST(ShortDecimal, RefusesNoDigitsAndTooManyDigits) {
  for (const char* text : {"", "-", ".", "-.", "+1", "--1", "nan", " 1", "1234567890123456", "0.1234567890123456"}) {
    double value = 42;
    EXPECT_EQ(readShortDecimal(text, value), 0u) << text;
    EXPECT_EQ(value, 42) << text;
  }
}

TEST(ShortDecimal, MatchesFromCharsBitForBit) {
  std::mt19937_64 random(7);
  char buffer[64];
  for (int n = 0; n < 200000; ++n) {
    const int decimals = int(random() % 10);
    const double magnitude = std::ldexp(double(random() % (uint64_t(1) << 40)), -int(random() % 40));
    const double x = (random() & 1 ? -1.0 : 1.0) * magnitude;
    const int length = std::snprintf(buffer, sizeof buffer, "%.*f", decimals, x);
    double value = 0;
    if (readShortDecimal(buffer, value) != size_t(length)) continue;
    const double expected = viaFromChars(buffer);
    ASSERT_EQ(std::memcmp(&value, &expected, sizeof value), 0) << buffer;
  }
}

}  // namespace
}  // namespace reyes
