#include "core/ri/run_program.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <sstream>
#include <vector>

#include "core/rib/filesystem.h"
#include "core/util/quote.h"

extern char** environ;

namespace reyes {

namespace {

using Clock = std::chrono::steady_clock;

// Closes what it holds on every path out.
struct Fd {
  int fd = -1;
  ~Fd() { reset(); }
  void reset() {
    if (fd >= 0) ::close(fd);
    fd = -1;
  }
};

std::vector<std::string> splitWords(const std::string& text) {
  std::istringstream in(text);
  std::vector<std::string> words;
  for (std::string w; in >> w;) words.push_back(w);
  return words;
}

std::string describeStatus(int status) {
  if (WIFEXITED(status)) return "exited with status " + std::to_string(WEXITSTATUS(status));
  if (WIFSIGNALED(status)) return std::string("was killed by signal ") + strsignal(WTERMSIG(status));
  return "stopped";
}

// Waits for the child up to `seconds`, then kills it. Returns its status.
int reap(pid_t pid, double seconds) {
  const auto until = Clock::now() + std::chrono::duration<double>(seconds);
  int status = 0;
  while (true) {
    const pid_t r = waitpid(pid, &status, WNOHANG);
    if (r == pid || (r < 0 && errno != EINTR)) return status;
    if (Clock::now() >= until) {
      kill(-pid, SIGKILL);
      while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
      }
      return status;
    }
    usleep(2000);
  }
}

}  // namespace

ProgramOutput runProgram(const std::string& commandLine, const std::string& data, double detail,
                         const std::string& includingFile, double timeoutSeconds, size_t maxBytes) {
  ProgramOutput out;
  std::vector<std::string> words = splitWords(commandLine);
  if (words.empty()) {
    out.error = "RunProgram names no program";
    return out;
  }
  const std::string written = words[0];
  if (written.find('/') != std::string::npos) {
    words[0] = resolveArchivePath(includingFile, written);
  } else {
    std::error_code ec;
    const std::string beside = resolveArchivePath(includingFile, written);
    if (std::filesystem::is_regular_file(beside, ec) && access(beside.c_str(), X_OK) == 0) words[0] = beside;
  }
  const std::string name = quote(written);

  // Its input is a socket, written with MSG_NOSIGNAL: a program that exits
  // without reading must not raise SIGPIPE in the renderer.
  int in[2], outPipe[2];
  if (socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, in) != 0 || pipe2(outPipe, O_CLOEXEC) != 0) {
    out.error = "RunProgram " + name + ": cannot make its pipes (" + std::strerror(errno) + ")";
    return out;
  }
  Fd childIn{in[1]}, ourIn{in[0]}, ourOut{outPipe[0]}, childOut{outPipe[1]};
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, childIn.fd, 0);
  posix_spawn_file_actions_adddup2(&actions, childOut.fd, 1);
  std::vector<char*> argv;
  for (std::string& w : words) argv.push_back(w.data());
  argv.push_back(nullptr);
  // A process group of its own: a kill reaches what it started too.
  posix_spawnattr_t attributes;
  posix_spawnattr_init(&attributes);
  posix_spawnattr_setflags(&attributes, POSIX_SPAWN_SETPGROUP);
  posix_spawnattr_setpgroup(&attributes, 0);
  pid_t pid = 0;
  const int spawned = posix_spawnp(&pid, argv[0], &actions, &attributes, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  posix_spawnattr_destroy(&attributes);
  if (spawned != 0) {
    out.error = "RunProgram " + name + ": cannot run it (" + std::strerror(spawned) + ")";
    return out;
  }
  childIn.reset();
  childOut.reset();

  char detailText[64];
  std::snprintf(detailText, sizeof detailText, "%.9g ", detail);
  const std::string request = detailText + data + "\n";
  size_t sent = 0;
  bool answered = false, closed = false;
  const auto until = Clock::now() + std::chrono::duration<double>(timeoutSeconds);
  while (!answered && !closed) {
    const double left = std::chrono::duration<double>(until - Clock::now()).count();
    if (left <= 0) {
      kill(-pid, SIGKILL);
      reap(pid, 1);
      out.rib.clear();
      char seconds[32];
      std::snprintf(seconds, sizeof seconds, "%g", timeoutSeconds);
      out.error = "RunProgram " + name + " did not answer within " + seconds + " seconds; it was killed";
      return out;
    }
    pollfd fds[2] = {{ourOut.fd, POLLIN, 0}, {ourIn.fd, POLLOUT, 0}};
    const int n = poll(fds, sent < request.size() ? 2 : 1, int(std::min(left * 1000 + 1, 1e6)));
    if (n < 0 && errno != EINTR) break;
    if (sent < request.size() && (fds[1].revents & (POLLOUT | POLLERR | POLLHUP))) {
      const ssize_t w = send(ourIn.fd, request.data() + sent, request.size() - sent, MSG_NOSIGNAL | MSG_DONTWAIT);
      if (w > 0) sent += size_t(w);
      if (w < 0 && errno != EAGAIN && errno != EINTR) sent = request.size();  // it stopped reading
    }
    if (fds[0].revents & (POLLIN | POLLHUP | POLLERR)) {
      char buffer[65536];
      const ssize_t r = read(ourOut.fd, buffer, sizeof buffer);
      if (r == 0) closed = true;
      if (r > 0) {
        const void* end = std::memchr(buffer, '\377', size_t(r));
        const size_t keep = end ? size_t(static_cast<const char*>(end) - buffer) : size_t(r);
        out.rib.append(buffer, keep);
        answered = end != nullptr;
        if (out.rib.size() > maxBytes) {
          kill(-pid, SIGKILL);
          reap(pid, 1);
          out.rib.clear();
          out.error = "RunProgram " + name + " wrote more than " + std::to_string(maxBytes) + " bytes; it was killed";
          return out;
        }
      }
    }
  }
  // One request per run: closing its input asks it to finish.
  ourIn.reset();
  ourOut.reset();
  const int status = reap(pid, answered ? 5 : timeoutSeconds);
  const bool ok = WIFEXITED(status) && WEXITSTATUS(status) == 0;
  if (!answered && !ok) {
    out.rib.clear();
    out.error = "RunProgram " + name + " " + describeStatus(status) + " without answering";
  }
  return out;
}

}  // namespace reyes
