#pragma once
// Local servers that render on one thread each get their heap in 2 MB pages.
//
// Each --local server is a fork that builds its own copy of the scene and
// its pieces: tens of megabytes of fresh memory, first touched one 4 KB
// page at a time. On a kernel that gives huge pages only where asked
// (transparent_hugepage "madvise", Debian's default) glibc asks for them
// with its tunable glibc.malloc.hugetlb=1, and with one malloc arena
// (glibc.malloc.arena_max=1) every thread's memory comes from the heap it
// asks them for. Tunables are read when a process starts, so the
// dispatcher starts itself again with them set, once, before it forks.
// Measured on the heavy farm frame at 8 local servers, on 2 cores: 77 K
// page faults to 16 K and about 2% less CPU; the restart costs 5 ms.

#include <string>

namespace reyes::farm {

// GLIBC_TUNABLES as the restart sets it, from its value now (null: unset)
// and the kernel's transparent_hugepage mode ("always [madvise] never");
// empty when there is nothing to do.
std::string hugePageHeapTunables(const char* current, const std::string& thpMode);

// Returns when there is nothing to do: the tunables are set already (by us
// or the user), the kernel gives huge pages always or never, or exec failed.
void restartWithHugePageHeap(char** argv);

}  // namespace reyes::farm
