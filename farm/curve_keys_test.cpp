#include "farm/curve_keys.h"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

namespace reyes::farm {
namespace {

namespace fs = std::filesystem;

mode_t modeOf(const fs::path& p) {
  struct stat st {};
  EXPECT_EQ(stat(p.c_str(), &st), 0) << p;
  return st.st_mode & 0777;
}

TEST(CurveKeys, TheSecretIsCreatedReadableByItsOwnerOnlyWhateverTheUmask) {
  if (!curveAvailable()) GTEST_SKIP() << "libzmq without CURVE";
  const fs::path dir = fs::path(::testing::TempDir()) / ("curve_keys_test_" + std::to_string(getpid()));
  fs::remove_all(dir);
  // A stale temporary file from a crash, readable by all: not reused.
  fs::create_directories(dir);
  { std::ofstream(dir / "node.key_secret.tmp") << "old"; }
  chmod((dir / "node.key_secret.tmp").c_str(), 0666);
  const mode_t old = umask(0);
  const CurveKeyPair pair = generateCurveKeyPair();
  writeCurveKeyPair(dir.string(), "node", pair);
  umask(old);
  EXPECT_EQ(modeOf(dir / "node.key_secret"), 0600u);
  EXPECT_EQ(modeOf(dir / "node.key"), 0644u);
  EXPECT_FALSE(fs::exists(dir / "node.key_secret.tmp"));
  EXPECT_EQ(readCurveKey((dir / "node.key_secret").string()), pair.secretKey);
  EXPECT_EQ(readCurveKey((dir / "node.key").string()), pair.publicKey);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace reyes::farm
