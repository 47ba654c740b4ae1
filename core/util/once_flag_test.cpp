#include "core/util/once_flag.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <stdexcept>
#include <thread>
#include <vector>

namespace reyes {
namespace {

TEST(OnceFlag, RunsOnceAcrossThreadsAndEveryCallerSeesTheResult) {
  for (int round = 0; round < 50; ++round) {
    OnceFlag flag;
    std::atomic<int> calls{0};
    int value = 0;
    std::vector<std::thread> threads;
    std::atomic<int> sawValue{0};
    for (int t = 0; t < 4; ++t)
      threads.emplace_back([&] {
        flag.call([&] {
          ++calls;
          std::this_thread::sleep_for(std::chrono::microseconds(200));  // others arrive while it runs
          value = 42;
        });
        if (value == 42) ++sawValue;
      });
    for (auto& t : threads) t.join();
    EXPECT_EQ(calls, 1);
    EXPECT_EQ(sawValue, 4);
  }
}

TEST(OnceFlag, AThrowingCallIsRetriedByTheNext) {
  OnceFlag flag;
  int calls = 0;
  EXPECT_THROW(flag.call([&] {
    ++calls;
    throw std::runtime_error("first");
  }),
               std::runtime_error);
  flag.call([&] { ++calls; });
  flag.call([&] { ++calls; });
  EXPECT_EQ(calls, 2);
}

}  // namespace
}  // namespace reyes
