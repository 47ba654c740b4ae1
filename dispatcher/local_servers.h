#pragma once
// --local N: render servers on this machine. Each is a fork of the
// dispatcher, made before it has any thread or ZeroMQ socket, that runs the
// reyes-server code (server/render_server.h): no second program to load and
// link, so a short frame pays for one process start-up, not two. They die
// with the dispatcher, even when it is killed (PR_SET_PDEATHSIG), and are
// stopped when it exits.
#include <sys/types.h>

#include <chrono>
#include <cstddef>
#include <string>
#include <vector>

#include <zmq.hpp>

#include "server/render_server.h"

namespace reyes::farm {

class LocalServers {
 public:
  // Forks `count` servers with `options` (its endpoint is ignored): they
  // wait for connect(). Call it while this process has a single thread.
  // Throws std::runtime_error when fork fails.
  LocalServers(int count, const ServerOptions& options);
  ~LocalServers();
  LocalServers(const LocalServers&) = delete;
  LocalServers& operator=(const LocalServers&) = delete;

  // Tells every server the dispatcher's endpoint, once it is bound.
  void connect(const std::string& endpoint);

  const std::vector<pid_t>& pids() const { return pids_; }

 private:
  // Made before the forks and never used: ZeroMQ's first context in a
  // process initialises its transports (OpenPGM looks its protocol up
  // through NSS, trying libraries that are not there); a server inherits
  // that, so its own context starts at once. It has no thread or socket
  // until one is made, so forking with it is safe.
  zmq::context_t initialised_;
  std::vector<pid_t> pids_;
  std::vector<int> endpointPipes_;  // the write end of each server's pipe, until connect()
};

// Asks the processes to stop (SIGTERM), waits for them up to `deadline`, then
// kills those still running (SIGKILL) and reaps them. Returns each one's
// wait status, in order.
std::vector<int> stopProcesses(const std::vector<pid_t>& pids, std::chrono::milliseconds deadline);

// How long local servers get to exit after SIGTERM.
constexpr std::chrono::milliseconds kLocalServerStopDeadline{3000};

}  // namespace reyes::farm
