// An image is written whole or not at all.
#include "core/io/atomic_file.h"

#include <gtest/gtest.h>

#include "core/io/image_writer.h"
#include "core/io/io_test_util.h"

namespace reyes {
namespace {

using namespace reyes::testing;

ImageBuffer smallImage() {
  ImageBuffer img(4, 4, {"R", "G", "B", "A"});
  for (size_t i = 0; i < img.pixels.size(); ++i) img.pixels[i] = float(i % 5) / 4.0f;
  return img;
}
const std::vector<QuantizeSpec> k8(4, QuantizeSpec{255, 0, 255, 0.5f});

void writeFile(const std::string& path, const std::string& text) { std::ofstream(path, std::ios::binary) << text; }

TEST(AtomicWrite, FailureLeavesNoTemporaryAndKeepsTheOldFile) {
  ScratchDir dir;
  const std::string target = dir / "keep.tif";
  writeFile(target, "the previous frame");
  ImageWriteOptions opts;
  std::string seenTemp;
  opts.beforeCommit = [&](const std::string& temp) {
    seenTemp = temp;
    // The temporary is a complete image, beside the target, not the target.
    EXPECT_EQ(std::filesystem::path(temp).parent_path(), std::filesystem::path(target).parent_path());
    EXPECT_NE(temp, target);
    EXPECT_GT(std::filesystem::file_size(temp), 0u);
    throw std::runtime_error("simulated failure");
  };
  EXPECT_THROW(writeImage(target, "tiff", smallImage(), k8, opts), std::runtime_error);
  EXPECT_FALSE(seenTemp.empty());
  EXPECT_FALSE(std::filesystem::exists(seenTemp));
  EXPECT_EQ(fileContents(target), "the previous frame");
  EXPECT_EQ(dir.entries(), (std::vector<std::string>{"keep.tif"}));
}

TEST(AtomicWrite, SuccessReplacesTheOldFileAndLeavesNothingElse) {
  ScratchDir dir;
  const std::string target = dir / "frame.exr";
  writeFile(target, "old");
  writeImage(target, "openexr", smallImage(), std::vector<QuantizeSpec>(4, QuantizeSpec{0, 0, 0, 0}));
  EXPECT_EQ(readImage(target).spec.width, 4);
  EXPECT_EQ(dir.entries(), (std::vector<std::string>{"frame.exr"}));
}

TEST(AtomicWrite, FailedRenameRemovesTheTemporary) {
  ScratchDir dir;
  const std::string target = dir / "late.png";
  ImageWriteOptions opts;
  // Something else puts a non-empty directory at the target meanwhile: the rename fails.
  opts.beforeCommit = [&](const std::string&) {
    std::filesystem::create_directories(target + "/inside");
  };
  try {
    writeImage(target, "png", smallImage(), k8, opts);
    ADD_FAILURE() << "rename over a directory succeeded";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("late.png"), std::string::npos) << e.what();
  }
  EXPECT_EQ(dir.entries(), (std::vector<std::string>{"late.png", "late.png/inside"}));
}

TEST(AtomicWrite, UnwritablePathThrowsWithTheFileName) {
  ScratchDir dir;
  writeFile(dir / "plain", "x");
  // The parent "directory" is a regular file (refused even for root).
  try {
    writeImage(dir / "plain/sub/out.tif", "tiff", smallImage(), k8);
    ADD_FAILURE() << "wrote below a regular file";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("plain/sub/out.tif"), std::string::npos) << e.what();
  }
  try {
    writeImage(dir / "plain/out.tif", "tiff", smallImage(), k8);
    ADD_FAILURE() << "wrote below a regular file";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("not a directory"), std::string::npos) << e.what();
  }
  // The target itself is a directory.
  std::filesystem::create_directories(dir / "adir");
  EXPECT_THROW(writeImage(dir / "adir", "tiff", smallImage(), k8), std::runtime_error);
  EXPECT_THROW(writeImage("", "tiff", smallImage(), k8), std::runtime_error);
  EXPECT_EQ(dir.entries(), (std::vector<std::string>{"adir", "plain"}));
}

TEST(AtomicFile, RemovesTheTemporaryUnlessCommitted) {
  ScratchDir dir;
  std::string temp;
  {
    AtomicFile f(dir / "x.bin");
    temp = f.tempPath();
    EXPECT_TRUE(std::filesystem::exists(temp));
  }
  EXPECT_FALSE(std::filesystem::exists(temp));
  {
    AtomicFile f(dir / "y.bin");
    writeFile(f.tempPath(), "data");
    f.commit();
  }
  EXPECT_EQ(fileContents(dir / "y.bin"), "data");
  EXPECT_EQ(dir.entries(), (std::vector<std::string>{"y.bin"}));
}

TEST(AtomicFile, SyncedCommitReplacesTheTargetLikeARename) {
  ScratchDir dir;
  writeFile(dir / "z.bin", "old");
  {
    AtomicFile f(dir / "z.bin");
    writeFile(f.tempPath(), "new");
    EXPECT_EQ(fileContents(dir / "z.bin"), "old");
    f.commit(AtomicFile::Durability::Synced);
  }
  EXPECT_EQ(fileContents(dir / "z.bin"), "new");
  EXPECT_EQ(dir.entries(), (std::vector<std::string>{"z.bin"}));
}

}  // namespace
}  // namespace reyes
