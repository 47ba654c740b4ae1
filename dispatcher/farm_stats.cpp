#include "dispatcher/farm_stats.h"

#include <cstdio>
#include <fstream>
#include <sstream>

#include "core/util/json_string.h"

namespace reyes::farm {

namespace {

// One object a line: a frame of 8000 buckets is 8000 lines, still readable.
void writeTimeline(std::ostream& out, const TimelineRecord& t) {
  out << "  \"timeline\": {\n    \"frames\": [";
  for (size_t i = 0; i < t.frames.size(); ++i) {
    const auto& f = t.frames[i];
    out << (i ? ",\n" : "\n") << "      {\"frame\": " << f.frame << ", \"columns\": " << f.columns
        << ", \"rows\": " << f.rows << ", \"start\": " << f.start << ", \"end\": " << f.end << "}";
  }
  out << "\n    ],\n    \"buckets\": [";
  for (size_t i = 0; i < t.buckets.size(); ++i) {
    const auto& b = t.buckets[i];
    out << (i ? ",\n" : "\n") << "      {\"frame\": " << b.frame << ", \"bucket\": " << b.bucket
        << ", \"server\": " << jsonString(b.server) << ", \"thread\": " << b.thread << ", \"start\": " << b.start
        << ", \"end\": " << b.end << ", \"duplicate\": " << (b.duplicate ? "true" : "false") << "}";
  }
  out << "\n    ],\n    \"dispatcher\": [";
  for (size_t i = 0; i < t.dispatcher.size(); ++i) {
    const auto& d = t.dispatcher[i];
    out << (i ? ",\n" : "\n") << "      {\"what\": " << jsonString(d.what) << ", \"start\": " << d.start
        << ", \"end\": " << d.end << "}";
  }
  out << "\n    ],\n    \"dispatcher_busy_seconds\": {";
  size_t i = 0;
  for (const auto& [what, seconds] : t.dispatcherBusySeconds)
    out << (i++ ? ", " : "") << jsonString(what) << ": " << seconds;
  out << "}\n  }";
}

}  // namespace

std::string farmStatsJson(const FarmStats& s) {
  std::ostringstream out;
  out.precision(9);
  out << "{\n  \"input\": " << jsonString(s.input) << ",\n  \"wall_seconds\": " << s.wallSeconds
      << ",\n  \"dispatcher_cpu_seconds\": " << s.dispatcherCpuSeconds
      << ",\n  \"dispatcher_overhead_seconds\": " << s.dispatcherCpuSeconds << ",\n  \"frames\": [";
  for (size_t i = 0; i < s.frames.size(); ++i) {
    const auto& f = s.frames[i];
    out << (i ? ",\n" : "\n") << "    {\"frame\": " << f.frame << ", \"wall_seconds\": " << f.wallSeconds
        << ", \"buckets\": " << f.buckets << ", \"images\": [";
    for (size_t k = 0; k < f.images.size(); ++k) out << (k ? ", " : "") << jsonString(f.images[k]);
    out << "]}";
  }
  out << "\n  ],\n  \"servers\": [";
  double cpu = 0;
  uint64_t bytes = 0, grids = 0, buckets = 0;
  for (size_t i = 0; i < s.servers.size(); ++i) {
    const auto& v = s.servers[i];
    out << (i ? ",\n" : "\n") << "    {\"name\": " << jsonString(v.name) << ", \"threads\": " << v.threads
        << ", \"buckets\": " << v.buckets << ", \"cpu_seconds\": " << v.cpuSeconds
        << ", \"wall_seconds\": " << v.wallSeconds << ", \"load_sort_seconds\": " << v.loadSortSeconds
        << ",\n     \"bytes_sent\": " << v.bytesSent << ", \"bytes_received\": " << v.bytesReceived
        << ", \"grids_diced\": " << v.gridsDiced << ", \"micropolygons\": " << v.micropolygons
        << ", \"involuntary_switches\": " << v.involuntarySwitches << ", \"duplicate_tiles\": " << v.duplicateTiles
        << ",\n     \"buckets_rendered\": " << v.bucketsRendered << ", \"times_lost\": " << v.timesLost << "}";
    cpu += v.cpuSeconds;
    bytes += v.bytesSent + v.bytesReceived;
    grids += v.gridsDiced;
    buckets += v.buckets;
  }
  out << "\n  ],\n  \"totals\": {\"server_cpu_seconds\": " << cpu << ", \"bytes_moved\": " << bytes
      << ", \"grids_diced\": " << grids << ", \"buckets\": " << buckets << "},\n";
  writeTimeline(out, s.timeline);
  out << "\n}\n";
  return out.str();
}

bool writeFarmStats(const std::string& path, const FarmStats& stats) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream file(tmp);
    if (!(file << farmStatsJson(stats))) return false;
  }
  return std::rename(tmp.c_str(), path.c_str()) == 0;
}

}  // namespace reyes::farm
