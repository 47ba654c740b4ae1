#pragma once
// Runs a function once, thread-safely, like std::call_once, but without a
// system call when nobody waits: glibc's pthread_once (behind call_once)
// wakes waiters with a futex call every time, wanted or not, and a frame
// decides and dices every piece once, tens of thousands of system calls.
// Here a thread that finds the function running sleeps on the atomic
// (std::atomic::wait), and the runner's notify reaches the kernel only when
// such a thread exists.
#include <atomic>

namespace reyes {

class OnceFlag {
 public:
  // Calls `f` unless it has completed; if it throws, the next call tries again.
  template <class F>
  void call(F&& f) {
    if (state_.load(std::memory_order_acquire) == kDone) return;
    int expected = kIdle;
    while (!state_.compare_exchange_strong(expected, kRunning, std::memory_order_acquire)) {
      if (expected == kDone) return;
      state_.wait(kRunning, std::memory_order_acquire);
      expected = kIdle;
    }
    try {
      f();
    } catch (...) {
      finish(kIdle);
      throw;
    }
    finish(kDone);
  }

 private:
  static constexpr int kIdle = 0, kRunning = 1, kDone = 2;
  void finish(int state) {
    state_.store(state, std::memory_order_seq_cst);  // seq_cst: the waiter count is read after it
    state_.notify_all();
  }
  std::atomic<int> state_{kIdle};
};

}  // namespace reyes
