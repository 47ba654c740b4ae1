#pragma once
// When each bucket was rendered, on which server and thread, and when the
// dispatcher itself was busy, all on the dispatcher's clock: the --stats
// timeline, which tests/bench/farm_timeline.py draws.
//
// Servers time their buckets on their own steady clocks, and stamp every
// Tiles message with their clock as they send it. A message cannot arrive
// before it was sent, so (arrival on our clock - send time on theirs) is the
// offset between the clocks plus the message's delay; the smallest over a
// server's messages is the best estimate of the offset.
#include <chrono>
#include <map>
#include <mutex>
#include <string>
#include <vector>

#include "dispatcher/farm_stats.h"

namespace reyes::farm {

class FarmTimeline {
 public:
  using Clock = std::chrono::steady_clock;
  explicit FarmTimeline(Clock::time_point origin) : origin_(origin) {}

  // A Tiles message from `server`, stamped `sentAt` on its clock, arrived at `arrival`.
  void heardFrom(const std::string& server, double sentAt, Clock::time_point arrival);
  // A tile `server` rendered from `start` to `end` on its clock. Call after
  // heardFrom for the message that carried it.
  void bucket(const std::string& server, int frame, int bucket, int thread, double start, double end, bool duplicate);
  // The dispatcher did `what` from `start` to `end`. Thread-safe (the image
  // writer's thread reports too). Spans of one kind less than a millisecond
  // apart are merged: they would be one bar in the picture anyway.
  void busy(const char* what, Clock::time_point start, Clock::time_point end);
  // A frame's extent and bucket grid.
  void frame(int frame, int columns, int rows, Clock::time_point start, Clock::time_point end);

  // Everything so far, servers' times mapped onto ours (seconds since origin).
  TimelineRecord record() const;

  // Times the enclosing scope as `what`.
  class Busy {
   public:
    Busy(FarmTimeline& timeline, const char* what) : timeline_(timeline), what_(what), start_(Clock::now()) {}
    ~Busy() { timeline_.busy(what_, start_, Clock::now()); }
    Busy(const Busy&) = delete;
    Busy& operator=(const Busy&) = delete;

   private:
    FarmTimeline& timeline_;
    const char* what_;
    Clock::time_point start_;
  };

 private:
  double seconds(Clock::time_point t) const { return std::chrono::duration<double>(t - origin_).count(); }

  Clock::time_point origin_;
  std::map<std::string, double> offsets_;  // by server: our seconds - theirs
  std::vector<BucketBar> buckets_;         // on the servers' clocks until record()
  std::vector<FrameSpan> frames_;
  mutable std::mutex busyMutex_;
  std::map<std::string, std::vector<BusySpan>> busy_;  // by what
  std::map<std::string, double> busySeconds_;          // by what, unmerged
};

}  // namespace reyes::farm
