#include "dispatcher/farm_stats.h"

#include <charconv>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "core/util/json_string.h"

namespace reyes::farm {

namespace {

// A double as "%.9g" writes it, through std::to_chars: a heavy frame's
// timeline has some 50,000 of them, and the stream's own formatting (glibc's
// printf, in multiple precision) took 5% of the dispatcher's instructions.
struct Number {
  double value;
};
std::ostream& operator<<(std::ostream& out, Number n) {
  char text[32];
  const auto end = std::to_chars(text, text + sizeof text, n.value, std::chars_format::general, 9).ptr;
  return out.write(text, end - text);
}

// One object a line: a frame of 8000 buckets is 8000 lines, still readable.
void writeTimeline(std::ostream& out, const TimelineRecord& t) {
  out << "  \"timeline\": {\n    \"frames\": [";
  for (size_t i = 0; i < t.frames.size(); ++i) {
    const auto& f = t.frames[i];
    out << (i ? ",\n" : "\n") << "      {\"frame\": " << f.frame << ", \"columns\": " << f.columns
        << ", \"rows\": " << f.rows << ", \"start\": " << Number{f.start} << ", \"end\": " << Number{f.end} << "}";
  }
  out << "\n    ],\n    \"buckets\": [";
  for (size_t i = 0; i < t.buckets.size(); ++i) {
    const auto& b = t.buckets[i];
    out << (i ? ",\n" : "\n") << "      {\"frame\": " << b.frame << ", \"bucket\": " << b.bucket
        << ", \"server\": " << jsonString(b.server) << ", \"thread\": " << b.thread
        << ", \"start\": " << Number{b.start} << ", \"end\": " << Number{b.end}
        << ", \"duplicate\": " << (b.duplicate ? "true" : "false") << "}";
  }
  out << "\n    ],\n    \"dispatcher\": [";
  for (size_t i = 0; i < t.dispatcher.size(); ++i) {
    const auto& d = t.dispatcher[i];
    out << (i ? ",\n" : "\n") << "      {\"what\": " << jsonString(d.what) << ", \"start\": " << Number{d.start}
        << ", \"end\": " << Number{d.end} << "}";
  }
  out << "\n    ],\n    \"dispatcher_busy_seconds\": {";
  size_t i = 0;
  for (const auto& [what, seconds] : t.dispatcherBusySeconds)
    out << (i++ ? ", " : "") << jsonString(what) << ": " << Number{seconds};
  out << "}\n  }";
}

}  // namespace

std::string farmStatsJson(const FarmStats& s) {
  std::ostringstream out;
  out.precision(9);
  out << "{\n  \"input\": " << jsonString(s.input) << ",\n  \"wall_seconds\": " << Number{s.wallSeconds}
      << ",\n  \"dispatcher_cpu_seconds\": " << Number{s.dispatcherCpuSeconds}
      << ",\n  \"dispatcher_overhead_seconds\": " << Number{s.dispatcherCpuSeconds} << ",\n  \"frames\": [";
  for (size_t i = 0; i < s.frames.size(); ++i) {
    const auto& f = s.frames[i];
    out << (i ? ",\n" : "\n") << "    {\"frame\": " << f.frame << ", \"wall_seconds\": " << Number{f.wallSeconds}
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
        << ", \"buckets\": " << v.buckets << ", \"cpu_seconds\": " << Number{v.cpuSeconds}
        << ", \"wall_seconds\": " << Number{v.wallSeconds} << ", \"load_sort_seconds\": " << Number{v.loadSortSeconds}
        << ",\n     \"bytes_sent\": " << v.bytesSent << ", \"bytes_received\": " << v.bytesReceived
        << ", \"grids_diced\": " << v.gridsDiced << ", \"micropolygons\": " << v.micropolygons
        << ", \"involuntary_switches\": " << v.involuntarySwitches << ", \"duplicate_tiles\": " << v.duplicateTiles
        << ",\n     \"buckets_rendered\": " << v.bucketsRendered << ", \"times_lost\": " << v.timesLost << "}";
    cpu += v.cpuSeconds;
    bytes += v.bytesSent + v.bytesReceived;
    grids += v.gridsDiced;
    buckets += v.buckets;
  }
  out << "\n  ],\n  \"totals\": {\"server_cpu_seconds\": " << Number{cpu} << ", \"bytes_moved\": " << bytes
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
