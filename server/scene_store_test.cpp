#include "server/scene_store.h"

#include <gtest/gtest.h>

#include "farm/content_hash.h"
#include "farm/scene_hash.h"
#include "server/frame_feed.h"

namespace reyes::farm {
namespace {

wire::Scene makeScene(const std::map<std::string, std::string>& files, const std::string& main) {
  wire::Scene s;
  s.set_main_path(main);
  for (auto& [path, contents] : files) {
    auto* f = s.add_files();
    f->set_path(path);
    f->set_contents(contents);
    f->set_hash(contentHash(contents));
  }
  s.set_hash(sceneHash(s));
  return s;
}

const char* kTwoFrames = R"(Format 32 16 1
FrameBegin 1
WorldBegin
ReadArchive "part.rib"
WorldEnd
FrameEnd
FrameBegin 2
WorldBegin
ReadArchive "/etc/hostname"
WorldEnd
FrameEnd
)";

TEST(SceneStore, LoadsShippedFilesAndPreparesFramesInOrder) {
  SceneStore store(1 << 20);
  const auto scene = makeScene({{"dir/main.rib", kTwoFrames}, {"dir/part.rib", "Sphere 1 -1 1 360\n"}}, "dir/main.rib");
  ASSERT_EQ(store.add(scene), "");
  EXPECT_TRUE(store.has(scene.hash()));
  double seconds = 0;
  auto first = store.frame(scene.hash(), 0, &seconds);
  ASSERT_TRUE(first);
  EXPECT_EQ(first->scene->frameNumber, 1);
  EXPECT_EQ(first->scene->surfaces.size(), 1u);  // the shipped archive was read
  auto second = store.frame(scene.hash(), 1, &seconds);
  ASSERT_TRUE(second);
  EXPECT_TRUE(second->scene->surfaces.empty()) << "a path outside the shipped files is never read";
  EXPECT_EQ(store.frame(scene.hash(), 0, &seconds), nullptr) << "an earlier frame is let go";
  EXPECT_THROW(store.frame(scene.hash(), 2, &seconds), std::runtime_error);
  EXPECT_GE(seconds, 0.0);
}

TEST(SceneStore, AbandonsBucketsRenderedElsewhereBeforeAndAfterSorting) {
  // Format 32 16 in 16-pixel buckets: two buckets a frame.
  SceneStore store(1 << 20);
  const auto scene = makeScene({{"dir/main.rib", kTwoFrames}, {"dir/part.rib", "Sphere 1 -1 1 360\n"}}, "dir/main.rib");
  ASSERT_EQ(store.add(scene), "");
  store.abandon(scene.hash(), 0, {1, 7, 4000000000u});  // before the frame is sorted; 7 and up are not in it
  store.abandon("no such scene", 0, {0});
  double seconds = 0;
  auto first = store.frame(scene.hash(), 0, &seconds);
  ASSERT_TRUE(first);
  ASSERT_EQ(first->context->layout.count(), 2);
  EXPECT_FALSE(first->prepared->claim(1)) << "abandoned as the frame was sorted";
  store.abandon(scene.hash(), 0, {0});  // after
  EXPECT_FALSE(first->prepared->claim(0));
  store.abandon(scene.hash(), 1, {0});  // the next frame, not sorted yet
  auto second = store.frame(scene.hash(), 1, &seconds);
  ASSERT_TRUE(second);
  EXPECT_FALSE(second->prepared->claim(0));
  EXPECT_TRUE(second->prepared->claim(1));
  store.abandon(scene.hash(), 0, {0, 1});  // a frame let go: ignored
}

// A sequence: the parser stays a frame ahead of the frame asked for.
TEST(FrameFeed, HoldsTheFrameAskedForAndOneMore) {
  std::string rib = "Format 16 16 1\n";
  for (int n = 1; n <= 6; ++n)
    rib += "FrameBegin " + std::to_string(n) + "\nWorldBegin\nSphere 1 -1 1 360\nWorldEnd\nFrameEnd\n";
  FrameFeed feed(makeScene({{"seq.rib", rib}}, "seq.rib"));
  for (uint32_t k = 0; k < 6; ++k) {
    auto scene = feed.frame(k);
    ASSERT_TRUE(scene);
    EXPECT_EQ(scene->frameNumber, int(k) + 1);
    EXPECT_LE(feed.framesHeld(), 2u) << "frame index " << k;
  }
  EXPECT_EQ(feed.frame(2), nullptr) << "an earlier frame is let go";
  EXPECT_THROW(feed.frame(6), std::runtime_error);
  EXPECT_GT(feed.parseSeconds(), 0.0);
}

TEST(FrameFeed, SkipsFramesNotAskedFor) {
  std::string rib;
  for (int n = 1; n <= 40; ++n) rib += "FrameBegin " + std::to_string(n) + "\nWorldBegin\nWorldEnd\nFrameEnd\n";
  FrameFeed feed(makeScene({{"seq.rib", rib}}, "seq.rib"));
  auto last = feed.frame(39);
  ASSERT_TRUE(last);
  EXPECT_EQ(last->frameNumber, 40);
  EXPECT_LE(feed.framesHeld(), 2u);
}

TEST(FrameFeed, GoingAwayStopsTheParse) {
  std::string rib;
  for (int n = 1; n <= 1000; ++n) rib += "FrameBegin " + std::to_string(n) + "\nWorldBegin\nWorldEnd\nFrameEnd\n";
  { FrameFeed feed(makeScene({{"seq.rib", rib}}, "seq.rib")); }  // returns: the parser waits at frame 2, is stopped
}

TEST(SceneStore, RefusesFilesThatDoNotMatchTheirHashes) {
  SceneStore store(1 << 20);
  auto scene = makeScene({{"main.rib", kTwoFrames}}, "main.rib");
  scene.mutable_files(0)->set_contents("WorldBegin WorldEnd");
  EXPECT_NE(store.add(scene).find("does not match"), std::string::npos);
  auto renamed = makeScene({{"main.rib", kTwoFrames}}, "main.rib");
  renamed.set_hash("0000");
  EXPECT_NE(store.add(renamed), "");
  EXPECT_FALSE(store.has("0000"));
}

TEST(SceneStore, RefusesScenesOverItsLimit) {
  SceneStore store(10);
  const auto scene = makeScene({{"main.rib", kTwoFrames}}, "main.rib");
  EXPECT_NE(store.add(scene).find("over this server's limit"), std::string::npos);
}

TEST(SceneStore, ASceneWithoutFramesFailsWithTheParseErrors) {
  SceneStore store(1 << 20);
  const auto scene = makeScene({{"main.rib", "WorldBegin\nSphere 1 2\n"}}, "main.rib");
  ASSERT_EQ(store.add(scene), "");
  double seconds = 0;
  try {
    store.frame(scene.hash(), 0, &seconds);
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("no frame"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace reyes::farm
