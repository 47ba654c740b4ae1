#include "farm/protocol.h"

#include <gtest/gtest.h>

#include <random>

namespace reyes::farm {
namespace {

std::string helloBytes(uint32_t version = kProtocolVersion) {
  wire::Envelope e;
  e.mutable_hello()->set_name("host:1");
  e.mutable_hello()->set_threads(4);
  return encode(e, version);
}

TEST(Protocol, RoundTripsAndStampsTheVersion) {
  const std::string bytes = helloBytes();
  Decoded d = decode(bytes.data(), bytes.size(), 1 << 20);
  ASSERT_TRUE(d.ok) << d.error;
  EXPECT_EQ(d.envelope.version(), kProtocolVersion);
  EXPECT_EQ(d.envelope.hello().name(), "host:1");
  EXPECT_EQ(bodyName(d.envelope), "hello");
}

TEST(Protocol, RefusesAnotherVersionButSaysWhich) {
  const std::string bytes = helloBytes(kProtocolVersion + 1);
  Decoded d = decode(bytes.data(), bytes.size(), 1 << 20);
  EXPECT_FALSE(d.ok);
  EXPECT_TRUE(d.versionMismatch);
  EXPECT_NE(d.error.find("protocol version " + std::to_string(kProtocolVersion + 1)), std::string::npos) << d.error;
  EXPECT_TRUE(d.envelope.has_hello());  // still readable, for the refusal message
}

TEST(Protocol, RefusesOversizedTruncatedAndEmptyMessages) {
  const std::string bytes = helloBytes();
  EXPECT_FALSE(decode(bytes.data(), bytes.size(), bytes.size() - 1).ok);
  EXPECT_NE(decode(bytes.data(), bytes.size(), 4).error.find("over the limit"), std::string::npos);
  EXPECT_FALSE(decode(bytes.data(), bytes.size() - 3, 1 << 20).ok);
  EXPECT_FALSE(decode("", 0, 1 << 20).ok);
  EXPECT_FALSE(decode("", 0, 1 << 20).versionMismatch) << "an empty message is junk, not another version";
  wire::Envelope empty;
  const std::string none = encode(empty);
  Decoded d = decode(none.data(), none.size(), 1 << 20);
  EXPECT_FALSE(d.ok);
  EXPECT_NE(d.error.find("without a body"), std::string::npos);
}

TEST(Protocol, RandomBytesAreRefusedNotCrashed) {
  std::mt19937 rng(5);
  int accepted = 0;
  for (int i = 0; i < 2000; ++i) {
    std::string junk(size_t(rng() % 64), '\0');
    for (char& c : junk) c = char(rng());
    accepted += decode(junk.data(), junk.size(), 1 << 20).ok;
  }
  EXPECT_LT(accepted, 20);  // protobuf accepts a few by chance; they still need a valid body
}

}  // namespace
}  // namespace reyes::farm
