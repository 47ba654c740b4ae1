#pragma once
// The CPU time this process has used (user + system), from getrusage.
namespace reyes::farm {

double processCpuSeconds();
// The CPU time the calling thread has used: what a job cost, whatever else
// shares the cores (wall time would count the others' turns too).
double threadCpuSeconds();

}  // namespace reyes::farm
