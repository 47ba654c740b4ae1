#pragma once
// Which bucket a server renders next. Plain logic, no sockets.
//
// Each server owns a rectangle of buckets and renders it row by row, top
// first. An idle server takes half of the largest rectangle left, below the
// row its owner is on: the right half of its columns (from the owner's row
// itself, while the owner has taken only buckets of that row's left half),
// or the bottom half of its rows once the rectangle is narrower than half
// its height (or, for a rectangle one column wide or one row from its end,
// the second half of what is left). Buckets go out one to each server in
// turn (handOut), so servers that start together each take a rectangle of
// their own from the first row. So up to about four servers cut the image
// into vertical strips that all move down together, and more cut those
// strips across:
//   - a server's buckets sit together, and grids that span them are diced
//     once (only grids on a rectangle's side are diced by two servers);
//   - image rows complete while the frame renders, so the dispatcher writes
//     and compresses them as they come, not all at the end.
// Buckets of a lost server go back to the others. At the end of the frame,
// buckets still out are handed to idle servers too (the one handed out last
// first: its server will reach it last), and the first tile to arrive wins.
#include <cstddef>
#include <cstdint>
#include <deque>
#include <map>
#include <set>
#include <utility>
#include <vector>

namespace reyes::farm {

class BucketScheduler {
 public:
  using ServerId = uint64_t;

  // Buckets are numbered row-major over `columns` x `rows`. `done`: buckets
  // already finished (from the journal); may be empty. `bucketAspect`: a
  // bucket's width over its height, in pixels.
  BucketScheduler(int columns, int rows, const std::vector<bool>& done = {}, double bucketAspect = 1);

  // The next bucket for `server`, or -1 when it has nothing to do. When only
  // buckets other servers hold are left, one of them is handed out only while
  // `server` holds fewer than `duplicateLimit` buckets (its threads: it gets
  // what it can start now, not what would wait in its queue).
  int next(ServerId server, int duplicateLimit = 1);
  // A server asking for up to `credit` buckets (`duplicateLimit` as for next()).
  struct Ask {
    ServerId server;
    int credit;
    int duplicateLimit;
  };
  // next() for each asking server in turn, one bucket at a time, until each
  // has its credit or nothing is left for it: the buckets of each, in order.
  std::vector<std::vector<int>> handOut(const std::vector<Ask>& asks);
  // Returns false when the bucket was already done (a late duplicate).
  bool finish(int bucket);
  // The servers asked for `bucket`, until it is finished.
  const std::set<ServerId>& holders(int bucket) const { return holders_[size_t(bucket)]; }
  // The server is gone: what it held and had not finished goes to the
  // others. Returns how many buckets that was.
  int lose(ServerId server);
  // `server` could not render `bucket`: it goes to another server, never
  // back to this one. Returns how many servers it has failed on.
  size_t fail(int bucket, ServerId server);
  bool hasFailedOn(int bucket, ServerId server) const;

  bool complete() const { return remaining_ == 0; }
  int remaining() const { return remaining_; }
  bool isDone(int bucket) const { return done_[size_t(bucket)]; }
  // Whether `server` was asked for `bucket` (and has not been lost since).
  bool isHeldBy(int bucket, ServerId server) const { return holders_[size_t(bucket)].count(server) != 0; }

 private:
  // Buckets not handed out yet: `head` first, then the rectangle columns
  // [c0, c1) x rows [r0, r1) row-major from position `cursor`.
  struct Run {
    std::deque<int> head;
    int c0 = 0, c1 = 0, r0 = 0, r1 = 0;
    int cursor = 0;
    int width() const { return c1 - c0; }
    int left() const { return int(head.size()) + width() * (r1 - r0) - cursor; }
  };
  static constexpr ServerId kNobody = ~ServerId(0);
  // Takes the first bucket not yet done from `run`, or -1.
  int takeFrom(Run& run);
  // Moves the second half of `from` into `to`.
  void split(Run& from, Run& to);
  int steal(ServerId server);
  int duplicate(ServerId server);
  void give(int bucket, ServerId server);
  void noteHolders(int bucket);  // keeps singlyHeld_ up to date after holders_[bucket] changed

  double bucketAspect_;
  int columns_, rows_, count_;
  int remaining_;
  std::vector<bool> done_;
  std::map<ServerId, Run> runs_;                // kNobody owns what nobody took yet
  std::set<int> returned_;                      // from lost servers, handed out first
  std::vector<std::set<ServerId>> holders_;     // servers asked for each bucket
  std::map<ServerId, int> held_;                // buckets each server holds
  std::map<int, std::set<ServerId>> failedOn_;  // servers that could not render a bucket
  // Buckets not done that exactly one server holds, by when they were handed out.
  std::set<std::pair<uint64_t, int>> singlyHeld_;
  std::vector<uint64_t> givenAt_;  // when each bucket was first handed out (its order)
  uint64_t given_ = 0;
  static constexpr size_t kMaxHolders = 2;  // a bucket is duplicated at most once at a time
};

}  // namespace reyes::farm
