#pragma once
// A render server is batch work: it computes for minutes and answers
// messages that can wait a few milliseconds. Scheduled as such (Linux's
// SCHED_BATCH, and a 100 ms time slice, the most Linux 6.12 lets a task ask
// for), servers that share cores (--local with more servers than cores, or
// a farm node that also runs other jobs) take turns every 100 ms instead of
// every millisecond or so, and each turn starts with warmer caches: eight
// servers' working sets do not fit one cache, so every turn begins by
// reading the server's own back from memory. Measured on 2 cores with 8
// local servers, in interleaved rounds: batch work with a 20 ms slice used
// about 10% less CPU time than the normal policy, 100 ms 3-4% less again;
// 2 servers (one per core) the same either way. The dispatcher stays
// interactive: it wakes for every tile and, with the shorter slice, gets
// the core at once.
#include <chrono>
#include <string>

namespace reyes::farm {

constexpr std::chrono::milliseconds kBatchTimeSlice{100};

struct BatchScheduling {
  bool batch = false;  // the policy is SCHED_BATCH
  bool slice = false;  // and the time slice is kBatchTimeSlice
  std::string error;   // why not, when either is false
};

// Schedules the calling thread, and the threads it starts from now on, as
// batch work. Call it before starting threads.
BatchScheduling scheduleAsBatchWork();

}  // namespace reyes::farm
