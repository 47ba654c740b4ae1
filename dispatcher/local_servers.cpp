#include "dispatcher/local_servers.h"

#include <poll.h>
#include <signal.h>
#include <sys/syscall.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <iostream>
#include <stdexcept>

#include "core/stdlib/standard_library.h"
#include "server/batch_scheduling.h"

namespace reyes::farm {

namespace {

// A forked server's life: read the endpoint (EOF: the dispatcher gave up),
// then serve until killed. Never returns.
[[noreturn]] void serveInChild(int endpointPipe, ServerOptions options) {
  prctl(PR_SET_NAME, "reyes-server");
  signal(SIGTERM, SIG_DFL);
  signal(SIGINT, SIG_DFL);
  signal(SIGPIPE, SIG_DFL);
  // Local servers share this machine's cores, often more servers than
  // cores: as batch work they take turns less often (server/batch_scheduling.h).
  (void)scheduleAsBatchWork();
  std::string endpoint;
  char buffer[256];
  for (ssize_t n; (n = read(endpointPipe, buffer, sizeof buffer)) != 0;) {
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) _exit(1);
    endpoint.append(buffer, size_t(n));
  }
  close(endpointPipe);
  if (endpoint.empty()) _exit(1);
  options.endpoint = endpoint;
  int code = 1;
  try {
    code = runRenderServer(options);
  } catch (...) {
  }
  std::cerr << std::flush;
  _exit(code);  // not the dispatcher's exit handlers and destructors
}

}  // namespace

LocalServers::LocalServers(int count, const ServerOptions& options) {
  const pid_t parent = getpid();
  // Made once, here, the shader every graphics state starts with is
  // inherited by every server instead of being made again by each.
  stdlib::defaultSurface();
  std::cout << std::flush;
  std::cerr << std::flush;
  for (int i = 0; i < count; ++i) {
    int fds[2];
    if (pipe2(fds, O_CLOEXEC) != 0) throw std::runtime_error("cannot start a local server (pipe failed)");
    const pid_t pid = fork();
    if (pid < 0) {
      close(fds[0]);
      close(fds[1]);
      throw std::runtime_error("cannot start a local server (fork failed)");
    }
    if (pid == 0) {
      prctl(PR_SET_PDEATHSIG, SIGTERM);
      if (getppid() != parent) _exit(1);
      close(fds[1]);
      for (int other : endpointPipes_) close(other);  // so each server sees EOF if the dispatcher dies
      serveInChild(fds[0], options);
    }
    close(fds[0]);
    pids_.push_back(pid);
    endpointPipes_.push_back(fds[1]);
  }
}

void LocalServers::connect(const std::string& endpoint) {
  // A server that died before reading its pipe must not take the
  // dispatcher with it (SIGPIPE): its write fails instead.
  struct sigaction ignore {}, before {};
  ignore.sa_handler = SIG_IGN;
  sigaction(SIGPIPE, &ignore, &before);
  for (int fd : endpointPipes_) {
    for (size_t done = 0; done < endpoint.size();) {
      const ssize_t n = write(fd, endpoint.data() + done, endpoint.size() - done);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) break;  // that server is gone; the farm goes on without it
      done += size_t(n);
    }
    close(fd);
  }
  endpointPipes_.clear();
  sigaction(SIGPIPE, &before, nullptr);
}

namespace {

// A descriptor that becomes readable when `pid` exits (Linux 5.3), or -1.
int openPidDescriptor(pid_t pid) { return int(syscall(SYS_pidfd_open, pid, 0)); }

}  // namespace

std::vector<int> stopProcesses(const std::vector<pid_t>& pids, std::chrono::milliseconds deadline) {
  std::vector<int> status(pids.size(), 0);
  std::vector<bool> reaped(pids.size(), false);
  std::vector<int> pidfds;
  for (pid_t pid : pids) {
    pidfds.push_back(openPidDescriptor(pid));
    kill(pid, SIGTERM);
  }
  // Waiting on the exits themselves (not on a sleep) ends the wait the
  // moment the last server is gone: a short frame pays no poll interval.
  const auto end = std::chrono::steady_clock::now() + deadline;
  for (size_t left = pids.size(); left > 0;) {
    for (size_t i = 0; i < pids.size(); ++i)
      if (!reaped[i] && waitpid(pids[i], &status[i], WNOHANG) != 0) reaped[i] = true, --left;
    if (left == 0) break;
    const auto now = std::chrono::steady_clock::now();
    if (now >= end) {
      for (size_t i = 0; i < pids.size(); ++i)
        if (!reaped[i]) {
          kill(pids[i], SIGKILL);
          waitpid(pids[i], &status[i], 0);
          reaped[i] = true;
        }
      break;
    }
    std::vector<pollfd> waiting;
    for (size_t i = 0; i < pids.size(); ++i)
      if (!reaped[i] && pidfds[i] >= 0) waiting.push_back({pidfds[i], POLLIN, 0});
    const int remaining = int(std::chrono::ceil<std::chrono::milliseconds>(end - now).count());
    if (waiting.size() == left)
      (void)poll(waiting.data(), nfds_t(waiting.size()), remaining);
    else
      usleep(1000);  // a kernel without pidfd_open
  }
  for (int fd : pidfds)
    if (fd >= 0) close(fd);
  return status;
}

LocalServers::~LocalServers() {
  for (int fd : endpointPipes_) close(fd);
  stopProcesses(pids_, kLocalServerStopDeadline);
}

}  // namespace reyes::farm
