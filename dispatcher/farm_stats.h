#pragma once
// What a farm render cost, written as --stats JSON (tmp + rename). The keys
// are a contract: tests/bench parse them.
#include <cstdint>
#include <string>
#include <vector>

namespace reyes::farm {

struct FrameRecord {
  int frame = 0;
  double wallSeconds = 0;
  int buckets = 0;
  std::vector<std::string> images;
};

// One server over this dispatcher's run: its own counters (differences of
// what it reported) and the bytes the dispatcher moved to and from it.
struct ServerRecord {
  std::string name;
  int threads = 0;
  uint64_t buckets = 0;  // tiles accepted from it
  double cpuSeconds = 0, wallSeconds = 0, loadSortSeconds = 0;
  uint64_t bytesSent = 0, bytesReceived = 0;
  uint64_t gridsDiced = 0, micropolygons = 0;
  uint64_t duplicateTiles = 0;  // tiles that arrived after another server's
};

struct FarmStats {
  std::string input;
  double wallSeconds = 0, dispatcherCpuSeconds = 0;
  std::vector<FrameRecord> frames;
  std::vector<ServerRecord> servers;
};

std::string farmStatsJson(const FarmStats& stats);
// Whole or not at all. Returns false on failure.
bool writeFarmStats(const std::string& path, const FarmStats& stats);

}  // namespace reyes::farm
