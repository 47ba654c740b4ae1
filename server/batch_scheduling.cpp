#include "server/batch_scheduling.h"

#include <sched.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <cstring>

namespace reyes::farm {

namespace {

// struct sched_attr (sched_setattr(2)); glibc 2.36 declares no wrapper.
struct SchedAttr {
  uint32_t size;
  uint32_t policy;
  uint64_t flags;
  int32_t nice;
  uint32_t priority;
  uint64_t runtime;  // for SCHED_OTHER and SCHED_BATCH: the requested slice (Linux 6.12)
  uint64_t deadline;
  uint64_t period;
};

int setAttr(const SchedAttr& attr) { return int(syscall(SYS_sched_setattr, 0, &attr, 0)); }
int getAttr(SchedAttr& attr) { return int(syscall(SYS_sched_getattr, 0, &attr, sizeof attr, 0)); }

}  // namespace

BatchScheduling scheduleAsBatchWork() {
  BatchScheduling result;
  SchedAttr attr{};
  if (getAttr(attr) != 0) {
    result.error = std::strerror(errno);
    return result;
  }
  if (attr.policy != SCHED_OTHER && attr.policy != SCHED_BATCH) {  // real-time or idle: what the user chose
    result.error = "the server keeps the scheduling policy it was started with";
    return result;
  }
  // The nice value stays: a server started with `nice` keeps it.
  attr.size = sizeof attr;
  attr.policy = SCHED_BATCH;
  attr.flags = 0;
  attr.runtime = uint64_t(std::chrono::nanoseconds(kBatchTimeSlice).count());
  if (setAttr(attr) == 0) {
    result.batch = true;
    // Kernels before 6.12 accept and ignore the slice: read it back.
    SchedAttr now{};
    if (getAttr(now) == 0 && now.runtime == attr.runtime)
      result.slice = true;
    else
      result.error = "this kernel keeps its own time slice";
    return result;
  }
  result.error = std::strerror(errno);
  attr.runtime = 0;  // a kernel that refuses the slice may still take the policy
  if (setAttr(attr) == 0) result.batch = true;
  return result;
}

}  // namespace reyes::farm
