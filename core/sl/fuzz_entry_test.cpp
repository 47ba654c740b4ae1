#include "core/sl/fuzz_entry.h"

#include <gtest/gtest.h>

#include <fstream>
#include <random>
#include <sstream>
#include <string>

namespace reyes::sl {
namespace {

int fuzz(const std::string& s) { return fuzzSlBytes(reinterpret_cast<const uint8_t*>(s.data()), s.size()); }

TEST(SlFuzzEntry, SurvivesRandomBytes) {
  std::mt19937 random(4242);
  for (int round = 0; round < 1000; ++round) {
    std::string bytes(random() % 256, '\0');
    for (char& c : bytes) c = char(random());
    EXPECT_EQ(fuzz(bytes), 0);
  }
}

TEST(SlFuzzEntry, SurvivesMutatedShaders) {
  std::ifstream in(std::string(NETREYES_SOURCE_DIR) + "/tests/fuzz/sl_corpus/flow.sl");
  std::stringstream buf;
  buf << in.rdbuf();
  const std::string source = buf.str();
  ASSERT_FALSE(source.empty());
  const char alphabet[] = "(){}[];,.=+-*/^<>!?:\"#0123456789 \nabcsPNLCliuvf";
  std::mt19937 random(99);
  for (int round = 0; round < 1500; ++round) {
    std::string s = source;
    for (int k = 0, edits = 1 + int(random() % 4); k < edits; ++k) {
      const size_t at = random() % s.size();
      switch (random() % 3) {
        case 0: s[at] = alphabet[random() % (sizeof alphabet - 1)]; break;
        case 1: s.erase(at, 1 + random() % 8); break;
        default: s.insert(at, std::string(1, alphabet[random() % (sizeof alphabet - 1)])); break;
      }
      if (s.empty()) s = "x";
    }
    EXPECT_EQ(fuzz(s), 0);
  }
}

}  // namespace
}  // namespace reyes::sl
