#include "dispatcher/bucket_scheduler.h"

#include <algorithm>

namespace reyes::farm {

BucketScheduler::BucketScheduler(int columns, int rows, const std::vector<bool>& done, double bucketAspect)
    : bucketAspect_(bucketAspect > 0 ? bucketAspect : 1),
      columns_(std::max(0, columns)),
      rows_(std::max(0, rows)),
      count_(columns_ * rows_),
      remaining_(count_),
      done_(size_t(count_), false),
      holders_(size_t(count_)),
      givenAt_(size_t(count_), 0) {
  for (int b = 0; b < count_ && size_t(b) < done.size(); ++b)
    if (done[size_t(b)]) {
      done_[size_t(b)] = true;
      --remaining_;
    }
  Run all;
  all.c1 = columns_;
  all.r1 = rows_;
  runs_[kNobody] = all;
}

int BucketScheduler::takeFrom(Run& run) {
  while (!run.head.empty()) {
    const int b = run.head.front();
    run.head.pop_front();
    if (!done_[size_t(b)]) return b;
  }
  const int w = run.width();
  for (; w > 0 && run.cursor < w * (run.r1 - run.r0); ++run.cursor) {
    const int b = (run.r0 + run.cursor / w) * columns_ + run.c0 + run.cursor % w;
    if (!done_[size_t(b)]) {
      ++run.cursor;
      return b;
    }
  }
  return -1;
}

void BucketScheduler::split(Run& from, Run& to) {
  const int w = from.width();
  const int rowsBelow = w > 0 ? from.r1 - from.r0 - (from.cursor + w - 1) / w : 0;
  // Vertical strips keep every server on the same rows, so rows complete
  // while the frame renders; but strips narrower than half their height
  // have long sides, and grids on a side are diced twice: cut those across.
  const bool columns = w >= 2 && rowsBelow >= 1 && w * bucketAspect_ >= 0.5 * rowsBelow;
  const bool rows = !columns && rowsBelow >= 2;
  const int taken = w > 0 ? from.cursor % w : 0;  // of the row the owner is on
  if (columns && taken > 0 && 2 * taken <= w) {
    // The owner has handed out only buckets of the left half of its row:
    // the thief's half starts on that row, not below it (so servers that
    // arrive together at a frame's start all start on its first row).
    const int row = from.r0 + from.cursor / w;
    to = Run{};
    to.c0 = from.c0 + w / 2;
    to.c1 = from.c1;
    to.r0 = row;
    to.r1 = from.r1;
    from.c1 = to.c0;
    from.r0 = row;
    from.cursor = taken;
    return;
  }
  if (columns || rows) {
    // The owner finishes the row it is on, then keeps the left or top half.
    const int row = from.r1 - rowsBelow;
    for (int k = from.cursor; k < (row - from.r0) * w; ++k)
      from.head.push_back((from.r0 + k / w) * columns_ + from.c0 + k % w);
    from.r0 = row;
    from.cursor = 0;
    to = Run{};
    to.c0 = from.c0;
    to.c1 = from.c1;
    to.r0 = from.r0;
    to.r1 = from.r1;
    if (columns) {
      to.c0 = from.c1 = from.c0 + w / 2;
    } else {
      to.r0 = from.r1 = row + rowsBelow / 2;
    }
    return;
  }
  // One column or one row left: the second half of what is left, in order.
  std::vector<int> rest(from.head.begin(), from.head.end());
  for (int k = from.cursor; w > 0 && k < w * (from.r1 - from.r0); ++k)
    rest.push_back((from.r0 + k / w) * columns_ + from.c0 + k % w);
  const size_t keep = rest.size() / 2;  // the owner has buckets in flight already
  from = Run{};
  from.head.assign(rest.begin(), rest.begin() + std::ptrdiff_t(keep));
  to.head.assign(rest.begin() + std::ptrdiff_t(keep), rest.end());
}

void BucketScheduler::give(int bucket, ServerId server) {
  if (holders_[size_t(bucket)].empty()) givenAt_[size_t(bucket)] = ++given_;
  if (holders_[size_t(bucket)].insert(server).second) ++held_[server];
  noteHolders(bucket);
}

void BucketScheduler::noteHolders(int bucket) {
  const std::pair<uint64_t, int> key{givenAt_[size_t(bucket)], bucket};
  if (!done_[size_t(bucket)] && holders_[size_t(bucket)].size() == 1)
    singlyHeld_.insert(key);
  else
    singlyHeld_.erase(key);
}

int BucketScheduler::next(ServerId server, int duplicateLimit) {
  for (auto it = returned_.begin(); it != returned_.end();) {
    const int b = *it;
    if (done_[size_t(b)]) {
      it = returned_.erase(it);
    } else if (hasFailedOn(b, server)) {
      ++it;  // for another server
    } else {
      returned_.erase(it);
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
  if (b < 0 && held_[server] < duplicateLimit) b = duplicate(server);
  if (b >= 0) give(b, server);
  return b;
}

std::vector<std::vector<int>> BucketScheduler::handOut(const std::vector<Ask>& asks) {
  std::vector<std::vector<int>> given(asks.size());
  std::vector<bool> asking(asks.size(), true);
  for (bool gave = true; gave;) {
    gave = false;
    for (size_t i = 0; i < asks.size(); ++i) {
      if (!asking[i] || int(given[i].size()) >= asks[i].credit) continue;
      const int b = next(asks[i].server, asks[i].duplicateLimit);
      if (b < 0) {
        asking[i] = false;
        continue;
      }
      given[i].push_back(b);
      gave = true;
    }
  }
  return given;
}

int BucketScheduler::steal(ServerId server) {
  // Nobody's run if any is left, else the largest run of another server.
  auto victim = runs_.find(kNobody);
  if (victim == runs_.end() || victim->second.left() <= 0) {
    victim = runs_.end();
    int largest = 0;
    for (auto it = runs_.begin(); it != runs_.end(); ++it)
      if (it->first != server && it->second.left() > largest) {
        victim = it;
        largest = it->second.left();
      }
  }
  if (victim == runs_.end()) return -1;
  Run taken;
  if (victim->first == kNobody)
    std::swap(taken, victim->second);  // the whole image, or a lost server's rectangle
  else
    split(victim->second, taken);
  Run& mine = runs_[server];
  mine = std::move(taken);
  return takeFrom(mine);
}

int BucketScheduler::duplicate(ServerId server) {
  // A bucket is duplicated at most once at a time (kMaxHolders = 2): the
  // candidates are the buckets out with one server. The one handed out last
  // is the one its server will reach last (a server renders its requests in
  // order): most likely not started, so the copy saves the most time, and
  // the cancel its server gets spares it the work.
  static_assert(kMaxHolders == 2);
  for (auto it = singlyHeld_.rbegin(); it != singlyHeld_.rend(); ++it)
    if (!holders_[size_t(it->second)].count(server) && !hasFailedOn(it->second, server)) return it->second;
  return -1;
}

bool BucketScheduler::finish(int bucket) {
  if (bucket < 0 || bucket >= count_ || done_[size_t(bucket)]) return false;
  done_[size_t(bucket)] = true;
  --remaining_;
  for (ServerId server : holders_[size_t(bucket)]) --held_[server];
  holders_[size_t(bucket)].clear();
  noteHolders(bucket);
  return true;
}

bool BucketScheduler::hasFailedOn(int bucket, ServerId server) const {
  auto it = failedOn_.find(bucket);
  return it != failedOn_.end() && it->second.count(server) != 0;
}

size_t BucketScheduler::fail(int bucket, ServerId server) {
  if (bucket < 0 || bucket >= count_) return 0;
  std::set<ServerId>& failed = failedOn_[bucket];
  failed.insert(server);
  auto& h = holders_[size_t(bucket)];
  if (h.erase(server)) --held_[server];
  if (h.empty() && !done_[size_t(bucket)]) returned_.insert(bucket);
  noteHolders(bucket);
  return failed.size();
}

int BucketScheduler::lose(ServerId server) {
  int held = 0;
  if (auto it = runs_.find(server); it != runs_.end()) {
    Run run = std::move(it->second);
    runs_.erase(it);
    // Its untouched run goes to nobody, for the next idle server to take.
    if (run.left() > 0) {
      Run& nobody = runs_[kNobody];
      if (nobody.left() == 0)
        nobody = std::move(run);
      else
        for (int b = takeFrom(run); b >= 0; b = takeFrom(run)) returned_.insert(b);
    }
  }
  for (int b = 0; b < count_; ++b) {
    auto& h = holders_[size_t(b)];
    if (!h.erase(server)) continue;
    held += !done_[size_t(b)];
    if (h.empty() && !done_[size_t(b)]) returned_.insert(b);
    noteHolders(b);
  }
  held_.erase(server);
  return held;
}

}  // namespace reyes::farm
