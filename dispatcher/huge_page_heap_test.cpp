#include "dispatcher/huge_page_heap.h"

#include <gtest/gtest.h>

namespace reyes::farm {
namespace {

TEST(HugePageHeap, AskedForOnlyWhereTheKernelGivesHugePagesOnRequest) {
  EXPECT_EQ(hugePageHeapTunables(nullptr, "always [madvise] never"), "glibc.malloc.hugetlb=1:glibc.malloc.arena_max=1");
  EXPECT_EQ(hugePageHeapTunables(nullptr, "[always] madvise never"), "");
  EXPECT_EQ(hugePageHeapTunables(nullptr, "always madvise [never]"), "");
  EXPECT_EQ(hugePageHeapTunables(nullptr, ""), "") << "no transparent huge pages at all";
}

TEST(HugePageHeap, KeepsTheUsersTunablesAndRestartsOnce) {
  EXPECT_EQ(hugePageHeapTunables("glibc.malloc.tcache_count=0", "always [madvise] never"),
            "glibc.malloc.tcache_count=0:glibc.malloc.hugetlb=1:glibc.malloc.arena_max=1");
  EXPECT_EQ(hugePageHeapTunables("glibc.malloc.arena_max=4", "always [madvise] never"),
            "glibc.malloc.arena_max=4:glibc.malloc.hugetlb=1");
  // Set already (by the restart itself, or by the user): nothing to do.
  EXPECT_EQ(hugePageHeapTunables("glibc.malloc.hugetlb=1:glibc.malloc.arena_max=1", "always [madvise] never"), "");
  EXPECT_EQ(hugePageHeapTunables("glibc.malloc.hugetlb=0", "always [madvise] never"), "");
}

}  // namespace
}  // namespace reyes::farm
