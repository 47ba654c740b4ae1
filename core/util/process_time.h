#pragma once
// CPU time used by this process (user + system, getrusage) and by the
// calling thread; and the process's peak resident memory.
namespace reyes {

double processCpuSeconds();
// The CPU time the calling thread has used: what a job cost, whatever else
// shares the cores (wall time would count the others' turns too).
double threadCpuSeconds();
// The largest resident set this process has had, in KiB.
long peakMemoryKiB();

}  // namespace reyes
