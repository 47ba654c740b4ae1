#pragma once
// The dispatcher's journal of finished tiles, so a killed dispatcher can
// resume (--resume): frames whose images were written are skipped, and the
// frame under way re-renders only its missing buckets.
//
// Append-only records: "RTJ1", payload length (u32 LE), payload (a
// JournalRecord: scene hash, frame, tile), CRC-32 of the payload (u32 LE).
// Reading stops at the first record that is short or fails its checksum: a
// torn last write is ignored, and so is anything after damage.
#include <cstdio>
#include <string>
#include <vector>

#include "farm/protocol.h"
#include "core/util/default_init_allocator.h"

namespace reyes::farm {

class TileJournal {
 public:
  // Opens `path` for appending (creating it). Throws std::runtime_error.
  // `sync`: frameWritten() flushes the new list to the disk.
  explicit TileJournal(std::string path, bool sync = false);
  ~TileJournal();
  TileJournal(const TileJournal&) = delete;
  TileJournal& operator=(const TileJournal&) = delete;

  // Held until flush(): the dispatcher flushes after each burst of messages,
  // so a burst costs one write(). A killed dispatcher loses at most the
  // tiles of the burst it was reading, and re-renders them on --resume.
  void append(const std::string& sceneHash, uint32_t frame, const wire::Tile& tile);
  // Hands what was appended to the kernel in one write. Throws std::runtime_error.
  void flush();
  // The frame's images are written: its tiles are no longer needed. The
  // file is replaced (atomically) by the list of written frames, with each
  // image's size.
  void frameWritten(const std::string& sceneHash, uint32_t frame, const std::vector<std::string>& images);
  // A frame a killed run wrote (read back with readJournal): kept in the
  // list frameWritten() writes. The file is not touched.
  void rememberWritten(const wire::JournalRecord& record) { written_.push_back(record); }
  // Closes and deletes the file (what was not flushed is dropped).
  void remove();
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  bool sync_;
  int fd_ = -1;
  UninitializedVector<char> pending_;         // records appended since the last flush
  std::vector<wire::JournalRecord> written_;  // frames written, kept across frameWritten()
  void add(const wire::JournalRecord& record);
};

// Every intact record of `path` (none if it does not exist).
std::vector<wire::JournalRecord> readJournal(const std::string& path);

}  // namespace reyes::farm
