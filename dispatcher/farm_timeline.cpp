#include "dispatcher/farm_timeline.h"

#include <algorithm>

namespace reyes::farm {

namespace {
constexpr double kMergeGapSeconds = 0.001;
}

void FarmTimeline::heardFrom(const std::string& server, double sentAt, Clock::time_point arrival) {
  if (sentAt <= 0) return;  // a server older than the timeline
  const double offset = seconds(arrival) - sentAt;
  auto [it, inserted] = offsets_.emplace(server, offset);
  if (!inserted) it->second = std::min(it->second, offset);
}

void FarmTimeline::bucket(const std::string& server, int frame, int bucket, int thread, double start, double end,
                          bool duplicate) {
  if (!offsets_.count(server) || start <= 0 || end < start) return;  // no timing from this server
  buckets_.push_back({server, frame, bucket, thread, start, end, duplicate});
}

void FarmTimeline::busy(const char* what, Clock::time_point start, Clock::time_point end) {
  const double s = seconds(start), e = seconds(end);
  std::lock_guard lock(busyMutex_);
  busySeconds_[what] += e - s;
  auto& spans = busy_[what];
  if (!spans.empty() && s <= spans.back().end + kMergeGapSeconds && e >= spans.back().start - kMergeGapSeconds) {
    spans.back().start = std::min(spans.back().start, s);
    spans.back().end = std::max(spans.back().end, e);
    return;
  }
  spans.push_back({what, s, e});
}

void FarmTimeline::frame(int frame, int columns, int rows, Clock::time_point start, Clock::time_point end) {
  frames_.push_back({frame, columns, rows, seconds(start), seconds(end)});
}

TimelineRecord FarmTimeline::record() const {
  TimelineRecord r;
  r.frames = frames_;
  // The offset is final only now: the least delayed message may be the last.
  for (BucketBar bar : buckets_) {
    const double offset = offsets_.at(bar.server);
    bar.start += offset;
    bar.end += offset;
    r.buckets.push_back(std::move(bar));
  }
  std::lock_guard lock(busyMutex_);
  for (const auto& [what, spans] : busy_) r.dispatcher.insert(r.dispatcher.end(), spans.begin(), spans.end());
  std::sort(r.dispatcher.begin(), r.dispatcher.end(),
            [](const BusySpan& a, const BusySpan& b) { return a.start < b.start; });
  r.dispatcherBusySeconds = busySeconds_;
  return r;
}

}  // namespace reyes::farm
