#include "server/batch_scheduling.h"

#include <gtest/gtest.h>
#include <sched.h>
#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <cstring>
#include <iostream>
#include <string>
#include <thread>

namespace reyes::farm {
namespace {

pid_t threadId() { return pid_t(syscall(SYS_gettid)); }

// Whether this machine lets a thread make itself SCHED_BATCH at all (a
// sandbox's seccomp filter may not): empty if so, else why not.
std::string batchRefused() {
  std::string why;
  std::thread([&] {
    sched_param none{};
    if (sched_setscheduler(0, SCHED_BATCH, &none) != 0) why = std::strerror(errno);
  }).join();
  return why;
}

// The calling thread's requested time slice in nanoseconds (sched_getattr's
// sched_runtime; 0 where the kernel keeps its own).
uint64_t requestedSlice() {
  struct {
    uint32_t size, policy;
    uint64_t flags;
    int32_t nice;
    uint32_t priority;
    uint64_t runtime, deadline, period;
  } attr{};
  if (syscall(SYS_sched_getattr, 0, &attr, sizeof attr, 0) != 0) return 0;
  return attr.runtime;
}

// Each test runs in a thread of its own: scheduling is per thread, and the
// test runner's thread keeps its own.
TEST(BatchScheduling, MakesTheThreadAndThoseItStartsBatchWorkWithTheLongSlice) {
  if (const std::string why = batchRefused(); !why.empty())
    GTEST_SKIP() << "this machine does not let a thread choose SCHED_BATCH: " << why;
  std::thread([] {
    const BatchScheduling batch = scheduleAsBatchWork();
    ASSERT_TRUE(batch.batch) << batch.error;
    EXPECT_EQ(sched_getscheduler(0), SCHED_BATCH);
    if (batch.slice) {
      EXPECT_EQ(requestedSlice(), uint64_t(std::chrono::nanoseconds(kBatchTimeSlice).count()));
    } else {
      std::cout << "this kernel keeps its own time slice (" << batch.error << "): only the policy is checked\n";
    }
    std::thread([&] {
      EXPECT_EQ(sched_getscheduler(0), SCHED_BATCH);
      if (batch.slice) {
        EXPECT_EQ(requestedSlice(), uint64_t(std::chrono::nanoseconds(kBatchTimeSlice).count()));
      }
    }).join();
  }).join();
  EXPECT_EQ(sched_getscheduler(0), SCHED_OTHER);
}

TEST(BatchScheduling, KeepsTheNiceValueTheServerWasStartedWith) {
  if (const std::string why = batchRefused(); !why.empty())
    GTEST_SKIP() << "this machine does not let a thread choose SCHED_BATCH: " << why;
  std::thread([] {
    const int before = getpriority(PRIO_PROCESS, id_t(threadId()));
    ASSERT_EQ(setpriority(PRIO_PROCESS, id_t(threadId()), std::min(19, before + 3)), 0);
    ASSERT_TRUE(scheduleAsBatchWork().batch);
    EXPECT_EQ(getpriority(PRIO_PROCESS, id_t(threadId())), std::min(19, before + 3));
  }).join();
}

TEST(BatchScheduling, LeavesAnIdlePolicyAlone) {
  if (const std::string why = batchRefused(); !why.empty())
    GTEST_SKIP() << "this machine does not let a thread choose its scheduling policy: " << why;
  std::thread([] {
    sched_param none{};
    ASSERT_EQ(sched_setscheduler(0, SCHED_IDLE, &none), 0);
    const BatchScheduling batch = scheduleAsBatchWork();
    EXPECT_FALSE(batch.batch);
    EXPECT_FALSE(batch.error.empty());
    EXPECT_EQ(sched_getscheduler(0), SCHED_IDLE);
  }).join();
}

}  // namespace
}  // namespace reyes::farm
