#pragma once
// --local N: render servers started on this machine, found next to the
// dispatcher binary. They die with the dispatcher, even when it is killed
// (PR_SET_PDEATHSIG), and are stopped when it exits.
#include <sys/types.h>

#include <chrono>
#include <cstddef>
#include <string>
#include <vector>

namespace reyes::farm {

class LocalServers {
 public:
  // Starts `count` reyes-server processes connecting to `endpoint`, with
  // the dispatcher's --max-array-bytes. Throws std::runtime_error when the
  // binary is missing or fork fails.
  LocalServers(int count, const std::string& endpoint, int threads, size_t maxArrayBytes,
               const std::string& curveKeysDir, bool quiet);
  ~LocalServers();
  LocalServers(const LocalServers&) = delete;
  LocalServers& operator=(const LocalServers&) = delete;

 private:
  std::vector<pid_t> pids_;
};

// Asks the processes to stop (SIGTERM), waits for them up to `deadline`, then
// kills those still running (SIGKILL) and reaps them. Returns each one's
// wait status, in order.
std::vector<int> stopProcesses(const std::vector<pid_t>& pids, std::chrono::milliseconds deadline);

// How long local servers get to exit after SIGTERM.
constexpr std::chrono::milliseconds kLocalServerStopDeadline{3000};

// The directory of the running executable.
std::string executableDirectory();

}  // namespace reyes::farm
