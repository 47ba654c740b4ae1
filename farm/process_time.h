#pragma once
// The CPU time this process has used (user + system), from getrusage.
namespace reyes::farm {

double processCpuSeconds();

}  // namespace reyes::farm
