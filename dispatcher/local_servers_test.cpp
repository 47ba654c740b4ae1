#include "dispatcher/local_servers.h"

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>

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

}  // namespace
}  // namespace reyes::farm
