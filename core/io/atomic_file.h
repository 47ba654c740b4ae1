#pragma once
// An output file written whole or not at all: the data goes to a temporary
// file beside the target (same directory, so the same file system), which
// commit() renames over the target in one step: a reader, or a render killed
// at any moment, never sees a partial file. Destroyed without commit(), the
// temporary is removed: a failed write leaves neither a partial file nor a
// changed target. Missing parent directories are created.
// Errors throw std::runtime_error naming the target and the reason.
#include <string>

namespace reyes {

class AtomicFile {
 public:
  explicit AtomicFile(std::string target);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  const std::string& target() const { return target_; }
  // An empty file reserved for the data (created exclusively, mode 0666 & ~umask).
  const std::string& tempPath() const { return temp_; }
  // Durability::Synced also flushes the data, then the rename, to the disk
  // (fsync of the file and of its directory): the file survives a power cut
  // or a kernel crash once commit() returns. That costs 10-30 ms per file on
  // a local disk, more on a network one, so it is asked for, not the default.
  enum class Durability { Renamed, Synced };
  void commit(Durability durability = Durability::Renamed);

  // "cannot write <target>: <reason>"
  [[noreturn]] void fail(const std::string& reason) const;

 private:
  std::string target_, temp_;
  bool committed_ = false;
};

}  // namespace reyes
