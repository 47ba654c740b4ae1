#include "dispatcher/local_servers.h"

#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <stdexcept>

namespace reyes::farm {

std::string executableDirectory() {
  std::error_code ec;
  const auto self = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? std::string(".") : self.parent_path().string();
}

LocalServers::LocalServers(int count, const std::string& endpoint, int threads, size_t maxArrayBytes,
                           const std::string& curveKeysDir, bool quiet) {
  const std::string binary = executableDirectory() + "/reyes-server";
  if (access(binary.c_str(), X_OK) != 0) throw std::runtime_error("cannot find " + binary);
  std::vector<std::string> args = {binary,
                                   "--connect",
                                   endpoint,
                                   "--threads",
                                   std::to_string(threads),
                                   "--max-array-bytes",
                                   std::to_string(maxArrayBytes)};
  if (!curveKeysDir.empty()) args.insert(args.end(), {"--curve-keys", curveKeysDir});
  // Their joins and scenes are the dispatcher's to report; errors still print.
  args.push_back("--quiet");
  (void)quiet;
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  const pid_t parent = getpid();
  for (int i = 0; i < count; ++i) {
    const pid_t pid = fork();
    if (pid < 0) throw std::runtime_error("cannot start a local server (fork failed)");
    if (pid == 0) {
      // Only async-signal-safe calls between fork and exec.
      prctl(PR_SET_PDEATHSIG, SIGTERM);
      if (getppid() != parent) _exit(1);
      execv(binary.c_str(), argv.data());
      _exit(127);
    }
    pids_.push_back(pid);
  }
}

std::vector<int> stopProcesses(const std::vector<pid_t>& pids, std::chrono::milliseconds deadline) {
  std::vector<int> status(pids.size(), 0);
  std::vector<bool> reaped(pids.size(), false);
  for (pid_t pid : pids) kill(pid, SIGTERM);
  const auto end = std::chrono::steady_clock::now() + deadline;
  for (size_t left = pids.size(); left > 0;) {
    for (size_t i = 0; i < pids.size(); ++i)
      if (!reaped[i] && waitpid(pids[i], &status[i], WNOHANG) != 0) reaped[i] = true, --left;
    if (left == 0) break;
    if (std::chrono::steady_clock::now() >= end) {
      for (size_t i = 0; i < pids.size(); ++i)
        if (!reaped[i]) {
          kill(pids[i], SIGKILL);
          waitpid(pids[i], &status[i], 0);
          reaped[i] = true;
        }
      break;
    }
    usleep(5000);
  }
  return status;
}

LocalServers::~LocalServers() { stopProcesses(pids_, kLocalServerStopDeadline); }

}  // namespace reyes::farm
