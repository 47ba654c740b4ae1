#include "core/util/quote.h"

#include <gtest/gtest.h>

namespace reyes {
namespace {

TEST(Quote, ShortTextIsQuotedWhole) {
  EXPECT_EQ(quote("plastic"), "\"plastic\"");
  EXPECT_EQ(quote(""), "\"\"");
  EXPECT_EQ(clipped("plastic"), "plastic");
}

TEST(Quote, LongTextShowsItsStartAndFullLength) {
  const std::string name(50'000'000, 'a');
  const std::string q = quote(name);
  EXPECT_EQ(q, "\"" + std::string(80, 'a') + "...\" (50000000 bytes)");
  EXPECT_EQ(clipped(name, 3), "aaa... (50000000 bytes)");
  EXPECT_EQ(quote(std::string(80, 'b')), "\"" + std::string(80, 'b') + "\"");  // 80 fit
}

TEST(Quote, ControlCharactersCannotForgeLines) {
  EXPECT_EQ(quote("a\nb.rib:1:1: error: x"), "\"a\\nb.rib:1:1: error: x\"");
  EXPECT_EQ(quote(std::string("\x01\t\x7f", 3)), "\"\\x01\\t\\x7f\"");
}

TEST(Quote, CutsAtACharacterBoundary) {
  // "é" is two bytes: a cut after byte 3 of "aaé..." would split it.
  const std::string text = "aa\xC3\xA9" + std::string(100, 'x');
  EXPECT_EQ(clipped(text, 3), "aa... (104 bytes)");
  EXPECT_EQ(clipped(text, 4), "aa\xC3\xA9... (104 bytes)");
}

}  // namespace
}  // namespace reyes
