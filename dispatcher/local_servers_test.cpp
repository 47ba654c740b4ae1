#include "dispatcher/local_servers.h"

#include <gtest/gtest.h>
#include <sched.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <thread>

#include "server/batch_scheduling.h"

namespace reyes::farm {
namespace {

// A child that exits on SIGTERM, or (stubborn) ignores it.
pid_t startChild(bool stubborn) {
  const pid_t pid = fork();
  if (pid == 0) {
    if (stubborn) signal(SIGTERM, SIG_IGN);
    for (;;) pause();
  }
  return pid;
}

TEST(StopProcesses, TermsThenKillsWhatIgnoresItAfterTheDeadline) {
  const pid_t polite = startChild(false), stubborn = startChild(true);
  ASSERT_GT(polite, 0);
  ASSERT_GT(stubborn, 0);
  usleep(50000);  // the stubborn child has set its signal disposition
  const auto status = stopProcesses({polite, stubborn}, std::chrono::milliseconds(300));
  ASSERT_EQ(status.size(), 2u);
  EXPECT_TRUE(WIFSIGNALED(status[0]) && WTERMSIG(status[0]) == SIGTERM);
  EXPECT_TRUE(WIFSIGNALED(status[1]) && WTERMSIG(status[1]) == SIGKILL);
  // Both reaped: neither is our child any more.
  EXPECT_EQ(waitpid(polite, nullptr, WNOHANG), -1);
  EXPECT_EQ(waitpid(stubborn, nullptr, WNOHANG), -1);
  EXPECT_EQ(errno, ECHILD);
}

// Local servers share the machine's cores: they run as batch work
// (server/batch_scheduling.h) from their start, before any thread of theirs.
TEST(LocalServers, RunAsBatchWork) {
  const BatchScheduling probe = [] {  // may this machine's threads choose SCHED_BATCH?
    BatchScheduling b;
    std::thread([&] { b = scheduleAsBatchWork(); }).join();
    return b;
  }();
  if (!probe.batch) GTEST_SKIP() << "this machine does not let a process choose SCHED_BATCH: " << probe.error;
  const LocalServers servers(2, ServerOptions{});
  ASSERT_EQ(servers.pids().size(), 2u);
  for (pid_t pid : servers.pids()) {
    int policy = -1;
    for (int tries = 0; tries < 200 && (policy = sched_getscheduler(pid)) != SCHED_BATCH; ++tries) usleep(10000);
    EXPECT_EQ(policy, SCHED_BATCH) << "server " << pid;
  }
  EXPECT_EQ(sched_getscheduler(0), SCHED_OTHER);  // the dispatcher stays interactive
}

}  // namespace
}  // namespace reyes::farm
