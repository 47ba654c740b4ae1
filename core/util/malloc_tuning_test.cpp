// keepFreedMemoryForReuse(): a block a render thread frees stays in its heap
// for the next bucket, where glibc's default thresholds hand it back to the
// kernel and the next bucket faults its pages in afresh. Each case runs in a
// child process, so the settings it makes stay there.
#include "core/util/malloc_tuning.h"

#include <malloc.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <cstring>
#include <thread>

#include <gtest/gtest.h>

namespace reyes {
namespace {

// AddressSanitizer brings its own allocator, which mallopt does not set.
#if defined(__SANITIZE_ADDRESS__)
#define SKIP_WITHOUT_GLIBC_MALLOC() GTEST_SKIP() << "AddressSanitizer's allocator replaces glibc's"
#else
#define SKIP_WITHOUT_GLIBC_MALLOC() (void)0
#endif

constexpr size_t kBlock = size_t(4) << 20;  // a large bucket's arrays: 1,024 pages

long threadPageFaults() {
  rusage usage{};
  getrusage(RUSAGE_THREAD, &usage);
  return usage.ru_minflt;
}

// The page faults of a thread's second bucket (a 4 MiB block allocated,
// written and freed, after a first one), in a child that calls `setUp` first.
long secondBucketFaults(void (*setUp)()) {
  int pipe[2];
  if (::pipe(pipe) != 0) return -1;
  const pid_t child = fork();
  if (child == 0) {
    setUp();
    long faults = 0;
    std::thread render([&faults] {
      for (int bucket = 0; bucket < 2; ++bucket) {
        const long before = threadPageFaults();
        void* p = std::malloc(kBlock);
        std::memset(p, bucket + 1, kBlock);
        asm volatile("" : : "r"(p) : "memory");  // the compiler may not drop the block
        std::free(p);
        faults = threadPageFaults() - before;
      }
    });
    render.join();
    (void)!write(pipe[1], &faults, sizeof faults);
    _exit(0);
  }
  close(pipe[1]);
  long faults = -1;
  if (read(pipe[0], &faults, sizeof faults) != sizeof faults) faults = -1;
  close(pipe[0]);
  waitpid(child, nullptr, 0);
  return faults;
}

TEST(MallocTuning, TheSecondBucketReusesTheFirstsPages) {
  SKIP_WITHOUT_GLIBC_MALLOC();
  const long faults = secondBucketFaults(keepFreedMemoryForReuse);
  EXPECT_GE(faults, 0);
  EXPECT_LT(faults, 16);
}

TEST(MallocTuning, GlibcsDefaultThresholdsFaultThemInAgain) {
  SKIP_WITHOUT_GLIBC_MALLOC();
  // What the case above would see without the tuning: glibc's documented
  // defaults (128 KiB), set explicitly so earlier allocations in this
  // process do not move them.
  const long faults = secondBucketFaults([] {
    mallopt(M_MMAP_THRESHOLD, 128 << 10);
    mallopt(M_TRIM_THRESHOLD, 128 << 10);
  });
  EXPECT_GE(faults, long(kBlock / 4096) / 2);
}

}  // namespace
}  // namespace reyes
