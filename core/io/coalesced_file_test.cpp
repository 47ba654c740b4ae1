// CoalescedFile: the bytes land where each write put them, in as few system
// calls as the writes' order allows, and failures are reported.
#include "core/io/coalesced_file.h"

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

namespace reyes {
namespace {

std::string contents(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string tempPath(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("reyes_coalesced_" + std::to_string(::getpid()) + name)).string();
}

TEST(CoalescedFile, WritesInOrderAndOutOfOrderLandAtTheirOffsets) {
  const std::string path = tempPath("order");
  CoalescedFile file(path);
  ASSERT_TRUE(file.error().empty()) << file.error();
  EXPECT_TRUE(file.write("head", 4, 0));
  EXPECT_TRUE(file.write("er", 2, 4));           // continues: kept
  EXPECT_TRUE(file.write("XXXX", 4, 6));         // a placeholder, rewritten below
  EXPECT_TRUE(file.write("body", 4, 10));
  EXPECT_TRUE(file.write("TBLE", 4, 6));         // back to the placeholder (as a chunk table is)
  EXPECT_TRUE(file.write("tail", 4, 20));        // past the end: a hole of zeros
  EXPECT_TRUE(file.close());
  EXPECT_EQ(contents(path), std::string("headerTBLEbody") + std::string(6, '\0') + "tail");
  std::filesystem::remove(path);
}

TEST(CoalescedFile, MoreThanItGathersIsWrittenWhole) {
  const std::string path = tempPath("large");
  std::string expected;
  {
    CoalescedFile file(path);
    std::string block(4096, 'a');
    for (size_t k = 0; expected.size() < 3 * CoalescedFile::kGather; ++k) {
      block.assign(4096, char('a' + k % 26));
      ASSERT_TRUE(file.write(block.data(), block.size(), expected.size()));
      expected += block;
    }
    ASSERT_TRUE(file.close());
  }
  EXPECT_EQ(contents(path), expected);
  std::filesystem::remove(path);
}

TEST(CoalescedFile, AFileThatCannotBeMadeSaysSo) {
  CoalescedFile file("/nonexistent-directory/image.exr");
  EXPECT_NE(file.error().find("cannot create the file"), std::string::npos) << file.error();
  EXPECT_FALSE(file.write("x", 1, 0));
  EXPECT_FALSE(file.close());
}

TEST(CoalescedFile, AFullDiskIsAnError) {
  if (!std::filesystem::exists("/dev/full")) GTEST_SKIP() << "no /dev/full here";
  CoalescedFile file("/dev/full");
  ASSERT_TRUE(file.error().empty()) << file.error();
  EXPECT_TRUE(file.write("kept", 4, 0));  // only kept so far
  EXPECT_FALSE(file.close());
  EXPECT_NE(file.error().find("cannot write the file"), std::string::npos) << file.error();
}

}  // namespace
}  // namespace reyes
