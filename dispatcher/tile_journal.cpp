#include "dispatcher/tile_journal.h"

#include <fcntl.h>
#include <unistd.h>
#include <libdeflate.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>

namespace reyes::farm {

namespace {
constexpr char kMagic[4] = {'R', 'T', 'J', '1'};
constexpr uint32_t kMaxRecordBytes = uint32_t(kMaxDispatcherMessageBytes);

template <typename Bytes>
void putU32(Bytes& out, uint32_t v) {
  for (int i = 0; i < 4; ++i) out.push_back(char((v >> (8 * i)) & 0xFF));
}
uint32_t crc32Of(const char* data, size_t size) {
  // The CRC-32 of zlib and gzip; libdeflate's runs several times faster.
  return libdeflate_crc32(0, data, size);
}
template <typename Bytes>
void writeAll(int fd, const Bytes& bytes, const std::string& path) {
  size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) throw std::runtime_error("cannot write journal " + path + ": " + std::strerror(errno));
    done += size_t(n);
  }
}
uint32_t getU32(const char* p) {
  uint32_t v = 0;
  for (int i = 0; i < 4; ++i) v |= uint32_t(uint8_t(p[i])) << (8 * i);
  return v;
}
}  // namespace

TileJournal::TileJournal(std::string path, bool sync) : path_(std::move(path)), sync_(sync) {
  fd_ = ::open(path_.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  if (fd_ < 0) throw std::runtime_error("cannot open journal " + path_ + ": " + std::strerror(errno));
}

TileJournal::~TileJournal() {
  if (fd_ < 0) return;
  try {
    flush();
  } catch (const std::exception&) {
    // A journal that cannot be written only costs re-rendering on --resume.
  }
  ::close(fd_);
}

void TileJournal::add(const wire::JournalRecord& record) {
  // Serialized in place, after its magic and length: a tile's bytes are
  // copied once, into the journal's buffer.
  const size_t size = record.ByteSizeLong();
  pending_.insert(pending_.end(), kMagic, kMagic + 4);
  putU32(pending_, uint32_t(size));
  const size_t at = pending_.size();
  pending_.resize(at + size);
  record.SerializeWithCachedSizesToArray(reinterpret_cast<uint8_t*>(pending_.data() + at));
  putU32(pending_, crc32Of(pending_.data() + at, size));
}

void TileJournal::append(const std::string& sceneHash, uint32_t frame, const wire::Tile& tile) {
  if (fd_ < 0) return;
  wire::JournalRecord record;
  record.set_scene_hash(sceneHash);
  record.set_frame(frame);
  // Lent to the record for the serialization, not copied into it.
  record.unsafe_arena_set_allocated_tile(const_cast<wire::Tile*>(&tile));
  try {
    add(record);
  } catch (...) {
    (void)record.unsafe_arena_release_tile();
    throw;
  }
  (void)record.unsafe_arena_release_tile();
}

namespace {

// The rename itself reaches the disk with its directory.
void syncDirectoryOf(const std::string& path) {
  const size_t slash = path.rfind('/');
  const std::string dir = slash == std::string::npos ? "." : slash == 0 ? "/" : path.substr(0, slash);
  const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return;
  (void)::fsync(fd);
  ::close(fd);
}

}  // namespace

void TileJournal::frameWritten(const std::string& sceneHash, uint32_t frame, const std::vector<std::string>& images) {
  if (fd_ < 0) return;
  wire::JournalRecord record;
  record.set_scene_hash(sceneHash);
  record.set_frame(frame);
  record.set_frame_written(true);
  for (const auto& image : images) {
    record.add_images(image);
    std::error_code ec;
    const uintmax_t size = std::filesystem::file_size(image, ec);
    record.add_image_sizes(ec ? 0 : uint64_t(size));
  }
  written_.push_back(record);
  // The new file holds only the written frames; rename() swaps it in whole.
  pending_.clear();
  for (const auto& r : written_) add(r);
  const std::string temporary = path_ + ".tmp";
  const int fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw std::runtime_error("cannot write journal " + temporary + ": " + std::strerror(errno));
  try {
    writeAll(fd, pending_, temporary);
    // --sync: on disk before it replaces the old journal, so a power cut
    // after the frame was written never leaves a journal that forgot it
    // (without, it costs re-rendering the frame on --resume).
    if (sync_ && ::fsync(fd) != 0)
      throw std::runtime_error("cannot sync journal " + temporary + ": " + std::strerror(errno));
  } catch (...) {
    ::close(fd);
    throw;
  }
  ::close(fd);
  pending_.clear();
  if (::rename(temporary.c_str(), path_.c_str()) != 0)
    throw std::runtime_error("cannot replace journal " + path_ + ": " + std::strerror(errno));
  if (sync_) syncDirectoryOf(path_);
  ::close(fd_);
  fd_ = ::open(path_.c_str(), O_WRONLY | O_APPEND | O_CLOEXEC);
  if (fd_ < 0) throw std::runtime_error("cannot open journal " + path_ + ": " + std::strerror(errno));
}

void TileJournal::flush() {
  if (fd_ < 0) return;
  // One write per burst, so records are torn only by a crash inside write().
  writeAll(fd_, pending_, path_);
  pending_.clear();
}

void TileJournal::remove() {
  pending_.clear();
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
  ::unlink(path_.c_str());
}

std::vector<wire::JournalRecord> readJournal(const std::string& path) {
  std::vector<wire::JournalRecord> records;
  std::ifstream in(path, std::ios::binary);
  if (!in) return records;
  const std::string data((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  size_t at = 0;
  while (data.size() - at >= 12 && std::memcmp(data.data() + at, kMagic, 4) == 0) {
    const uint32_t length = getU32(data.data() + at + 4);
    if (length > kMaxRecordBytes || data.size() - at - 12 < length) break;
    const char* payload = data.data() + at + 8;
    if (getU32(payload + length) != crc32Of(payload, length)) break;
    wire::JournalRecord record;
    if (!record.ParseFromArray(payload, int(length))) break;
    records.push_back(std::move(record));
    at += 12 + length;
  }
  return records;
}

}  // namespace reyes::farm
