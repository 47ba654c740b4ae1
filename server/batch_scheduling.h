#pragma once
// A render server is batch work: it computes for minutes and answers
// messages that can wait a few milliseconds. Scheduled as such (Linux's
// SCHED_BATCH, and a 20 ms time slice where the kernel lets a task ask for
// one, Linux 6.12), servers that share cores (--local with more servers than
// cores, or a farm node that also runs other jobs) take turns every 20 ms
// instead of every millisecond or so, and each turn starts with warmer
// caches. Measured on 2 cores with 8 local servers, in interleaved rounds
// with and without it: about 10% less CPU time for the same frame, and the
// same with 2 servers (one per core). The dispatcher stays
// interactive: it wakes for every tile and, with the shorter slice, gets the
// core at once.
#include <chrono>
#include <string>

namespace reyes::farm {

constexpr std::chrono::milliseconds kBatchTimeSlice{20};

struct BatchScheduling {
  bool batch = false;  // the policy is SCHED_BATCH
  bool slice = false;  // and the time slice is kBatchTimeSlice
  std::string error;   // why not, when either is false
};

// Schedules the calling thread, and the threads it starts from now on, as
// batch work. Call it before starting threads.
BatchScheduling scheduleAsBatchWork();

}  // namespace reyes::farm
