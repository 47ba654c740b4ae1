#pragma once
// Which bucket a server renders next. Plain logic, no sockets.
//
// The frame's buckets, in a given order (a Hilbert curve over the image, so a
// run is a compact patch), are cut into runs of neighbours, one per server, so a server's buckets sit together and its grid cache
// stays useful. An idle server takes the second half of the largest run
// (its owner keeps the first half); buckets of a lost server go back to the
// others. At the end of the frame, buckets still out are handed to idle
// servers too, and the first tile to arrive wins.
#include <cstddef>
#include <cstdint>
#include <map>
#include <set>
#include <vector>

namespace reyes::farm {

class BucketScheduler {
 public:
  using ServerId = uint64_t;

  // `done`: buckets already finished (from the journal); may be empty.
  // `order`: every bucket once, in the order runs follow; empty: index order.
  BucketScheduler(int bucketCount, const std::vector<bool>& done = {}, std::vector<int> order = {});

  // The next bucket for `server`, or -1 when it has nothing to do.
  int next(ServerId server);
  // Returns false when the bucket was already done (a late duplicate).
  bool finish(int bucket);
  // The server is gone: what it held and had not finished goes to the others.
  void lose(ServerId server);

  bool complete() const { return remaining_ == 0; }
  int remaining() const { return remaining_; }
  bool isDone(int bucket) const { return done_[size_t(bucket)]; }
  // Whether `server` was asked for `bucket` (and has not been lost since).
  bool isHeldBy(int bucket, ServerId server) const { return holders_[size_t(bucket)].count(server) != 0; }

 private:
  struct Run {
    int begin, end;  // unassigned buckets order_[begin, end)
  };
  static constexpr ServerId kNobody = ~ServerId(0);
  // Takes the first bucket not yet done from `run`, or -1.
  int takeFrom(Run& run);
  int steal(ServerId server);
  int duplicate(ServerId server);
  void give(int bucket, ServerId server);

  int count_;
  std::vector<int> order_;  // position in the hand-out order -> bucket
  int remaining_;
  std::vector<bool> done_;
  std::map<ServerId, Run> runs_;             // kNobody owns what nobody took yet
  std::set<int> returned_;                   // from lost servers, handed out first
  std::vector<std::set<ServerId>> holders_;  // servers asked for each bucket
  static constexpr size_t kMaxHolders = 2;   // a bucket is duplicated at most once at a time
};

}  // namespace reyes::farm
