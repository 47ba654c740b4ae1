#pragma once
// What a farm render cost, written as --stats JSON (tmp + rename). The keys
// are a contract: tests/bench parse them.
#include <cstdint>
#include <map>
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
  uint64_t involuntarySwitches = 0;  // times the kernel took a core from it for another task
  uint64_t duplicateTiles = 0;       // tiles that arrived after another server's
  // What it rendered, by its own count: beyond buckets and duplicateTiles,
  // renders whose tiles were dropped (a bucket taken from it while it
  // rendered, or work of a connection the dispatcher gave up on).
  uint64_t bucketsRendered = 0;
  int timesLost = 0;  // its buckets went to the others (silence, a second hello)
};

// The timeline: seconds since the dispatcher started, on its clock.
struct BucketBar {
  std::string server;  // its name, as in ServerRecord
  int frame = 0, bucket = 0, thread = 0;
  double start = 0, end = 0;
  bool duplicate = false;  // another server's tile had come first
};
struct BusySpan {
  std::string what;  // parse, receive, ..., write, send: docs/farm.md
  double start = 0, end = 0;
};
struct FrameSpan {
  int frame = 0;
  int columns = 0, rows = 0;  // the bucket grid; bucket b is at (b % columns, b / columns)
  double start = 0, end = 0;
};
struct TimelineRecord {
  std::vector<FrameSpan> frames;
  std::vector<BucketBar> buckets;
  std::vector<BusySpan> dispatcher;
  std::map<std::string, double> dispatcherBusySeconds;  // by what: the spans' total before merging
};

struct FarmStats {
  std::string input;
  double wallSeconds = 0, dispatcherCpuSeconds = 0;
  std::vector<FrameRecord> frames;
  std::vector<ServerRecord> servers;
  TimelineRecord timeline;
};

std::string farmStatsJson(const FarmStats& stats);
// Whole or not at all. Returns false on failure.
bool writeFarmStats(const std::string& path, const FarmStats& stats);

}  // namespace reyes::farm
