#pragma once
// How many CPUs this process may run on: its affinity mask (what taskset or
// a batch scheduler's cgroup set), at least 1. std::thread::hardware_concurrency()
// counts the machine's, so a renderer confined to one core would start
// threads for cores it cannot use (and oneTBB would refuse them, loudly).

namespace reyes {

int usableCores();

}  // namespace reyes
