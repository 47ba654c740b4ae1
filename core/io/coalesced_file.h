#pragma once
// A file written at offsets, with the writes that continue one another
// gathered into one system call. OpenEXRCore writes a header field by field:
// sixty-odd writes of a few bytes for a small image, each a system call
// that a short frame pays for.
#include <cstdint>
#include <string>

namespace reyes {

class CoalescedFile {
 public:
  // Creates or truncates `path` (mode 0666 less the umask); see error().
  explicit CoalescedFile(const std::string& path);
  ~CoalescedFile();
  CoalescedFile(const CoalescedFile&) = delete;
  CoalescedFile& operator=(const CoalescedFile&) = delete;

  // `size` bytes at `offset`: kept while they continue the bytes kept,
  // written when a write elsewhere comes or more than kGather are kept.
  bool write(const void* data, uint64_t size, uint64_t offset);
  // Writes what is kept, then closes the file. False on any failure so far.
  bool close();
  // Empty while every call has succeeded.
  const std::string& error() const { return error_; }

  static constexpr size_t kGather = size_t(1) << 20;

 private:
  bool flush();
  bool fail(const std::string& why);

  int fd_ = -1;
  std::string path_;
  std::string kept_;
  uint64_t keptAt_ = 0;  // the file offset of kept_'s first byte
  std::string error_;
};

}  // namespace reyes
