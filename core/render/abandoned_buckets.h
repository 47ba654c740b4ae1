#pragma once
// Buckets this process will not render because another one has (a render
// server told that another server's tile arrived). A piece waits for every
// bucket it touches before it frees its grid and children; a piece on the
// border of a server's part of the frame would otherwise wait for buckets
// rendered elsewhere, and hold its memory to the end of the frame.
//
// One mutex orders the two things that must agree on each piece's count of
// buckets to wait for: a split making children (each waits only for the
// buckets not abandoned yet) and the abandoning of a bucket (which walks
// only the children made before it).
#include <cstdint>
#include <mutex>
#include <vector>

namespace reyes {

class AbandonedBuckets {
 public:
  AbandonedBuckets(int columns, int rows) : columns_(columns), abandoned_(size_t(columns) * size_t(rows), 0) {}

  std::mutex& mutex() { return mutex_; }
  // The rest under mutex().
  void mark(int bucket) { abandoned_[size_t(bucket)] = 1; }
  bool marked(int bucket) const { return abandoned_[size_t(bucket)] != 0; }
  // The buckets of columns i0..i1 and rows j0..j1 (inclusive) not abandoned.
  int pendingIn(int i0, int j0, int i1, int j1) const {
    int pending = 0;
    for (int j = j0; j <= j1; ++j)
      for (int i = i0; i <= i1; ++i) pending += abandoned_[size_t(j) * size_t(columns_) + size_t(i)] ? 0 : 1;
    return pending;
  }

 private:
  std::mutex mutex_;
  int columns_;
  std::vector<uint8_t> abandoned_;
};

}  // namespace reyes
