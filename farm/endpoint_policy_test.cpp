#include "farm/endpoint_policy.h"

#include <gtest/gtest.h>

namespace reyes::farm {
namespace {

TEST(EndpointPolicy, OnlyThisMachineCanReachLoopbackEndpoints) {
  for (const char* local : {"tcp://127.0.0.1:7700", "tcp://127.0.0.1:*", "tcp://127.8.9.10:1", "tcp://localhost:7700",
                            "tcp://[::1]:7700", "tcp://lo:7700", "ipc:///tmp/farm", "inproc://farm",
                            "tcp://10.0.0.5:0;127.0.0.1:7700"})
    EXPECT_TRUE(isLoopbackEndpoint(local)) << local;
  for (const char* remote : {"tcp://*:7700", "tcp://0.0.0.0:7700", "tcp://eth0:7700", "tcp://render-head:7700",
                             "tcp://192.168.1.2:7700", "tcp://[::]:7700", "tcp://[2001:db8::1]:7700",
                             "tcp://128.0.0.1:7700", "tcp://127.0.0.1.example.com:7700", "udp://127.0.0.1:7700",
                             "tcp://127.0.0.1:1;10.0.0.5:7700", ""})
    EXPECT_FALSE(isLoopbackEndpoint(remote)) << remote;
}

TEST(EndpointPolicy, ARemoteEndpointNeedsKeysOrInsecureByName) {
  EXPECT_EQ(endpointRefusal("reyes-dispatch", "--listen", "tcp://127.0.0.1:*", false, false), "");
  EXPECT_EQ(endpointRefusal("reyes-dispatch", "--listen", "tcp://*:7700", true, false), "");
  EXPECT_EQ(endpointRefusal("reyes-dispatch", "--listen", "tcp://*:7700", false, true), "");
  const std::string why = endpointRefusal("reyes-server", "--connect", "tcp://head:7700", false, false);
  EXPECT_NE(why.find("reyes-server: refusing --connect tcp://head:7700 without --curve-keys"), std::string::npos)
      << why;
  EXPECT_NE(why.find("--insecure"), std::string::npos) << why;
  EXPECT_NE(why.find("unencrypted"), std::string::npos) << why;
}

}  // namespace
}  // namespace reyes::farm
