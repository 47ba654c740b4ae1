#include "dispatcher/bucket_scheduler.h"

#include <algorithm>

namespace reyes::farm {

BucketScheduler::BucketScheduler(int bucketCount, const std::vector<bool>& done, std::vector<int> order)
    : count_(std::max(0, bucketCount)),
      order_(std::move(order)),
      remaining_(count_),
      done_(size_t(count_), false),
      holders_(size_t(count_)) {
  if (order_.size() != size_t(count_)) {
    order_.resize(size_t(count_));
    for (int b = 0; b < count_; ++b) order_[size_t(b)] = b;
  }
  for (int b = 0; b < count_ && size_t(b) < done.size(); ++b)
    if (done[size_t(b)]) {
      done_[size_t(b)] = true;
      --remaining_;
    }
  runs_[kNobody] = {0, count_};
}

int BucketScheduler::takeFrom(Run& run) {
  while (run.begin < run.end && done_[size_t(order_[size_t(run.begin)])]) ++run.begin;
  if (run.begin >= run.end) return -1;
  return order_[size_t(run.begin++)];
}

void BucketScheduler::give(int bucket, ServerId server) { holders_[size_t(bucket)].insert(server); }

int BucketScheduler::next(ServerId server) {
  while (!returned_.empty()) {
    const int b = *returned_.begin();
    returned_.erase(returned_.begin());
    if (!done_[size_t(b)]) {
      give(b, server);
      return b;
    }
  }
  if (auto it = runs_.find(server); it != runs_.end()) {
    const int b = takeFrom(it->second);
    if (b >= 0) {
      give(b, server);
      return b;
    }
  }
  int b = steal(server);
  if (b < 0) b = duplicate(server);
  if (b >= 0) give(b, server);
  return b;
}

int BucketScheduler::steal(ServerId server) {
  // The largest run left: nobody's if any remains, else the busiest server's.
  auto victim = runs_.end();
  int largest = 0;
  for (auto it = runs_.begin(); it != runs_.end(); ++it) {
    const int size = it->second.end - it->second.begin;
    if (it->first == server || size <= 0) continue;
    const bool unowned = it->first == kNobody;
    if (size > largest || (unowned && size == largest)) {
      victim = it;
      largest = size;
    }
  }
  if (victim == runs_.end()) return -1;
  Run& from = victim->second;
  // An owner keeps the first half (where it is working); a new server takes
  // all of nobody's run when it is the first, else a share of it.
  int split = from.begin + (from.end - from.begin) / 2;
  if (victim->first == kNobody && runs_.size() == 1) split = from.begin;
  Run taken{split, from.end};
  from.end = split;
  runs_[server] = taken;
  return takeFrom(runs_[server]);
}

int BucketScheduler::duplicate(ServerId server) {
  int best = -1;
  size_t fewest = kMaxHolders;
  for (int b = 0; b < count_; ++b) {
    if (done_[size_t(b)]) continue;
    const auto& h = holders_[size_t(b)];
    if (h.empty() || h.count(server)) continue;
    if (h.size() < fewest) {
      fewest = h.size();
      best = b;
    }
  }
  return best;
}

bool BucketScheduler::finish(int bucket) {
  if (bucket < 0 || bucket >= count_ || done_[size_t(bucket)]) return false;
  done_[size_t(bucket)] = true;
  --remaining_;
  holders_[size_t(bucket)].clear();
  return true;
}

void BucketScheduler::lose(ServerId server) {
  if (auto it = runs_.find(server); it != runs_.end()) {
    Run run = it->second;
    runs_.erase(it);
    // Its untouched run goes back to nobody (merged when adjacent would be
    // nicer; a separate run is as good for stealing).
    for (int k = run.begin; k < run.end; ++k)
      if (!done_[size_t(order_[size_t(k)])]) returned_.insert(order_[size_t(k)]);
  }
  for (int b = 0; b < count_; ++b) {
    auto& h = holders_[size_t(b)];
    if (h.erase(server) && h.empty() && !done_[size_t(b)]) returned_.insert(b);
  }
}

}  // namespace reyes::farm
