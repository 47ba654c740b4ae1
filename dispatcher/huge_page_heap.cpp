#include "dispatcher/huge_page_heap.h"

#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <string>

namespace reyes::farm {

namespace {

constexpr const char* kTunables = "GLIBC_TUNABLES";

std::string thpMode() {
  std::ifstream in("/sys/kernel/mm/transparent_hugepage/enabled");
  std::string mode;
  std::getline(in, mode);
  return mode;
}

}  // namespace

std::string hugePageHeapTunables(const char* current, const std::string& thpMode) {
  const std::string tunables = current ? current : "";
  // Already restarted, or the user chose: their setting stands. Huge pages
  // always or never: nothing to ask for.
  if (tunables.find("glibc.malloc.hugetlb") != std::string::npos) return {};
  if (thpMode.find("[madvise]") == std::string::npos) return {};
  std::string ours = "glibc.malloc.hugetlb=1";
  if (tunables.find("glibc.malloc.arena_max") == std::string::npos) ours += ":glibc.malloc.arena_max=1";
  return tunables.empty() ? ours : tunables + ":" + ours;
}

void restartWithHugePageHeap(char** argv) {
  const char* current = std::getenv(kTunables);
  const std::string before = current ? current : "";
  const bool wasSet = current != nullptr;
  const std::string tunables = hugePageHeapTunables(current, thpMode());
  if (tunables.empty() || setenv(kTunables, tunables.c_str(), 1) != 0) return;
  execv("/proc/self/exe", argv);
  // Still here: run as we are, with the environment as it was.
  if (wasSet)
    setenv(kTunables, before.c_str(), 1);
  else
    unsetenv(kTunables);
}

}  // namespace reyes::farm
