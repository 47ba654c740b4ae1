#include "core/io/coalesced_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace reyes {

CoalescedFile::CoalescedFile(const std::string& path) : path_(path) {
  fd_ = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
  if (fd_ < 0) fail("cannot create the file");
}

CoalescedFile::~CoalescedFile() {
  if (fd_ >= 0) ::close(fd_);
}

bool CoalescedFile::fail(const std::string& why) {
  if (error_.empty()) error_ = why + (errno ? std::string(": ") + std::strerror(errno) : std::string());
  return false;
}

bool CoalescedFile::write(const void* data, uint64_t size, uint64_t offset) {
  if (fd_ < 0 || !error_.empty()) return false;
  if (!kept_.empty() && offset != keptAt_ + kept_.size() && !flush()) return false;
  if (kept_.empty()) keptAt_ = offset;
  kept_.append(static_cast<const char*>(data), size_t(size));
  return kept_.size() <= kGather || flush();
}

bool CoalescedFile::flush() {
  const char* at = kept_.data();
  size_t left = kept_.size();
  uint64_t offset = keptAt_;
  while (left > 0) {
    const ssize_t n = ::pwrite(fd_, at, left, off_t(offset));
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return fail("cannot write the file");
    at += n, left -= size_t(n), offset += uint64_t(n);
  }
  kept_.clear();
  return true;
}

bool CoalescedFile::close() {
  if (fd_ < 0) return error_.empty();
  const bool flushed = error_.empty() && flush();
  const int fd = fd_;
  fd_ = -1;
  errno = 0;
  if (::close(fd) != 0 && flushed) return fail("cannot close the file");
  return flushed && error_.empty();
}

}  // namespace reyes
