#include "core/io/atomic_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <functional>
#include <stdexcept>
#include <system_error>
#include <thread>

namespace reyes {

namespace fs = std::filesystem;

namespace {

std::string errnoText(int err) { return std::strerror(err); }

void syncPath(const std::string& path, int flags) {
  const int fd = ::open(path.c_str(), flags | O_CLOEXEC);
  if (fd < 0) return;
  (void)::fsync(fd);
  ::close(fd);
}

}  // namespace

AtomicFile::AtomicFile(std::string target) : target_(std::move(target)) {
  if (target_.empty()) throw std::runtime_error("cannot write an image: the file name is empty");
  const fs::path path(target_);
  if (!path.has_filename() || path.filename() == "." || path.filename() == "..")
    fail("the name has no file part");
  std::error_code ec;
  if (fs::is_directory(path, ec)) fail("it is a directory");

  fs::path dir = path.parent_path();
  if (dir.empty()) dir = ".";
  if (!fs::exists(dir, ec)) {
    fs::create_directories(dir, ec);
    if (ec) fail("cannot create directory " + dir.string() + ": " + ec.message());
  } else if (!fs::is_directory(dir, ec)) {
    fail(dir.string() + " is not a directory");
  }

  // A name no other writer uses: process, thread and time, retried on a clash.
  const auto pid = unsigned(::getpid());
  const size_t thread = std::hash<std::thread::id>{}(std::this_thread::get_id());
  for (int attempt = 0; attempt < 100; ++attempt) {
    const auto now = uint64_t(std::chrono::steady_clock::now().time_since_epoch().count());
    const std::string suffix = ".tmp-" + std::to_string(pid) + "-" + std::to_string((thread ^ now) % 1000000007u) +
                               "-" + std::to_string(attempt);
    const std::string candidate = (dir / ("." + path.filename().string() + suffix)).string();
    const int fd = ::open(candidate.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd >= 0) {
      ::close(fd);
      temp_ = candidate;
      return;
    }
    if (errno != EEXIST) fail("cannot create a file in " + dir.string() + ": " + errnoText(errno));
  }
  fail("cannot find an unused temporary name in " + dir.string());
}

AtomicFile::~AtomicFile() {
  if (!committed_ && !temp_.empty()) ::unlink(temp_.c_str());
}

void AtomicFile::commit(Durability durability) {
  if (committed_) return;
  const bool synced = durability == Durability::Synced;
  if (synced) syncPath(temp_, O_RDONLY);
  if (::rename(temp_.c_str(), target_.c_str()) != 0) {
    const int err = errno;
    ::unlink(temp_.c_str());
    temp_.clear();
    fail(errnoText(err));
  }
  committed_ = true;
  if (!synced) return;
  fs::path dir = fs::path(target_).parent_path();
  syncPath(dir.empty() ? std::string(".") : dir.string(), O_RDONLY | O_DIRECTORY);
}

void AtomicFile::fail(const std::string& reason) const {
  throw std::runtime_error("cannot write " + target_ + ": " + reason);
}

}  // namespace reyes
