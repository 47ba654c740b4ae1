#include "dispatcher/file_shipper.h"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <random>

#include "core/util/scratch_directory.h"
#include "farm/content_hash.h"

namespace reyes::farm {
namespace {

namespace fs = std::filesystem;

class FileShipperTest : public ::testing::Test {
 protected:
  reyes::testing::ScratchDirectory scratch{"file_shipper"};
  std::string scene = scratch / "scene", keys = scratch / "keys", outside = scratch / "outside";
  FileShipper shipper{keys, 1000};
  void SetUp() override {
    fs::create_directories(scene + "/maps");
    fs::create_directories(keys);
    fs::create_directories(outside);
    write(scene + "/maps/tex.tx", "texels");
    write(keys + "/dispatcher.key_secret", "secret");
    write(outside + "/private.tx", "private");
    write(scene + "/big.tx", std::string(1001, 'x'));
    shipper.startFrame("H", 0, {scene});
  }
  static void write(const std::string& path, const std::string& text) { std::ofstream(path) << text; }
  static wire::FileWanted question(const std::string& path, uint32_t frame = 0, const std::string& hash = "H") {
    wire::FileWanted q;
    q.set_scene_hash(hash);
    q.set_frame(frame);
    q.set_path(path);
    return q;
  }
  wire::FileAnswer ask(const std::string& path, uint32_t frame = 0, const std::string& hash = "H") {
    auto a = shipper.answer("server", question(path, frame, hash));
    EXPECT_TRUE(a.has_value()) << path;
    return a.value_or(wire::FileAnswer{});
  }
};

TEST_F(FileShipperTest, ShipsAFileUnderTheFramesTextureDirectoriesByContentHash) {
  const wire::FileAnswer a = ask(scene + "/maps/tex.tx");
  ASSERT_EQ(a.status(), wire::FileAnswer::FOUND) << a.reason();
  EXPECT_EQ(a.path(), scene + "/maps/tex.tx");
  EXPECT_EQ(a.file().contents(), "texels");
  EXPECT_EQ(a.file().hash(), contentHash("texels"));
  // Through ".." that stays inside, too.
  EXPECT_EQ(ask(scene + "/maps/../maps/tex.tx").status(), wire::FileAnswer::FOUND);
}

TEST_F(FileShipperTest, AMissingFileIsNotFound) {
  EXPECT_EQ(ask(scene + "/nothing.tx").status(), wire::FileAnswer::NOT_FOUND);
  EXPECT_EQ(ask(scene + "/maps").status(), wire::FileAnswer::NOT_FOUND);  // a directory
}

TEST_F(FileShipperTest, RefusesWhatASingleProcessRenderWouldNotLookFor) {
  fs::create_symlink(keys + "/dispatcher.key_secret", scene + "/innocent.tx");
  fs::create_hard_link(keys + "/dispatcher.key_secret", scene + "/hard.tx");
  for (const std::string& path :
       {outside + "/private.tx", scene + "/../outside/private.tx", scene + "/maps/../../outside/private.tx",
        keys + "/dispatcher.key_secret", std::string("/etc/passwd"), scene + "/innocent.tx", scene + "/hard.tx",
        std::string(), std::string(5000, 'a'), scene + std::string("/maps/tex.tx\0/../../../etc/passwd", 33),
        scene + "/big.tx", scene}) {
    const wire::FileAnswer a = ask(path);
    EXPECT_EQ(a.status(), wire::FileAnswer::REFUSED) << path.substr(0, 100);
    EXPECT_FALSE(a.reason().empty());
    EXPECT_TRUE(a.file().contents().empty());
  }
}

TEST_F(FileShipperTest, NeverReadsADeviceOrAPipe) {
  ASSERT_EQ(::mkfifo((scene + "/pipe.tx").c_str(), 0600), 0);
  EXPECT_EQ(ask(scene + "/pipe.tx").status(), wire::FileAnswer::NOT_FOUND);  // it would block
  shipper.startFrame("H", 1, {"/dev"});
  EXPECT_EQ(ask("/dev/zero", 1).status(), wire::FileAnswer::NOT_FOUND);
}

TEST_F(FileShipperTest, EveryServerGetsTheFramesFirstBytes) {
  EXPECT_EQ(ask(scene + "/maps/tex.tx").file().contents(), "texels");
  write(scene + "/maps/tex.tx", "changed");
  EXPECT_EQ(ask(scene + "/maps/tex.tx").file().contents(), "texels");
  // The next frame reads it anew (a depth pass may have written it).
  shipper.startFrame("H", 1, {scene});
  EXPECT_EQ(ask(scene + "/maps/tex.tx", 1).file().contents(), "changed");
}

TEST_F(FileShipperTest, AQuestionForALaterFrameWaitsForIt) {
  EXPECT_FALSE(shipper.answer("a", question(scene + "/later.tx", 1)));
  shipper.endFrame();
  EXPECT_FALSE(shipper.answer("b", question(scene + "/later.tx", 1)));
  write(scene + "/later.tx", "made by frame 0");
  const auto answers = shipper.startFrame("H", 1, {scene});
  ASSERT_EQ(answers.size(), 2u);
  EXPECT_EQ(answers[0].first, "a");
  EXPECT_EQ(answers[1].first, "b");
  for (const auto& [asker, a] : answers) EXPECT_EQ(a.file().contents(), "made by frame 0");
}

TEST_F(FileShipperTest, AnotherSceneOrAnEarlierFrameIsUnavailable) {
  shipper.startFrame("H", 2, {scene});
  EXPECT_EQ(ask(scene + "/maps/tex.tx", 1).status(), wire::FileAnswer::UNAVAILABLE);
  EXPECT_EQ(ask(scene + "/maps/tex.tx", 2, "other").status(), wire::FileAnswer::UNAVAILABLE);
  EXPECT_EQ(ask(scene + "/maps/tex.tx", 3, "other").status(), wire::FileAnswer::UNAVAILABLE);
}

TEST_F(FileShipperTest, RandomPathsNeverShipAnythingOutside) {
  std::mt19937 rng(5);
  const std::string pieces[] = {"..", ".", "/", "maps", "tex.tx", "outside", "private.tx", "keys", "//", "\\", "~"};
  for (int k = 0; k < 2000; ++k) {
    std::string path = rng() % 2 ? scene + "/" : "";
    for (int n = int(rng() % 8); n >= 0; --n) path += pieces[rng() % std::size(pieces)] + (rng() % 2 ? "/" : "");
    std::optional<wire::FileAnswer> a = shipper.answer("x", question(path));
    ASSERT_TRUE(a);
    if (a->status() == wire::FileAnswer::FOUND) {
      EXPECT_EQ(a->file().contents(), "texels") << path;
    }
  }
}

}  // namespace
}  // namespace reyes::farm
