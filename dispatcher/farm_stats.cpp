#include "dispatcher/farm_stats.h"

#include <cstdio>
#include <fstream>
#include <sstream>

#include "core/util/json_string.h"

namespace reyes::farm {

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
        << ", \"duplicate_tiles\": " << v.duplicateTiles << "}";
    cpu += v.cpuSeconds;
    bytes += v.bytesSent + v.bytesReceived;
    grids += v.gridsDiced;
    buckets += v.buckets;
  }
  out << "\n  ],\n  \"totals\": {\"server_cpu_seconds\": " << cpu << ", \"bytes_moved\": " << bytes
      << ", \"grids_diced\": " << grids << ", \"buckets\": " << buckets << "}\n}\n";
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
