#pragma once
// CPU time used by this process (user + system, getrusage) and by the
// calling thread; and the process's peak resident memory.
#include <cstdint>

namespace reyes {

struct ProcessUsage {
  double cpuSeconds = 0;
  uint64_t involuntarySwitches = 0;  // times the kernel took a core from it to run another task
};
// Both from one getrusage call.
ProcessUsage processUsage();
double processCpuSeconds();
// The CPU time the calling thread has used: what a job cost, whatever else
// shares the cores (wall time would count the others' turns too).
double threadCpuSeconds();
// The largest resident set this process has had, in KiB.
long peakMemoryKiB();

}  // namespace reyes
