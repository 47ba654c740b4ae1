// farm_model: a trace-driven model of the render farm. It runs the real
// bucket scheduler (dispatcher/bucket_scheduler) on a simulated clock, with
// each bucket's render cost, each server's fixed costs and the dispatcher's
// cost per tile taken from a measured run (tests/bench/farm_model.py writes
// the trace from a --stats file), and the network's latency and bandwidth as
// parameters. It prints the predicted wall time of a frame on N servers.
//
//   farm_model TRACE --servers N [--threads K] [--cores C] [--loaded-speed E] [--latency S] [--bandwidth B]
//
// What it models, as the real farm does it:
//   - servers start together; each says hello after `server_start` seconds,
//     is handed buckets at once (one to each server in turn, so each takes
//     its own rectangle), then loads and sorts the scene (`scene_bytes` over
//     the network, then `load_sort` seconds) before it renders;
//   - a server holds at most kBucketSlotsPerThread (32) bucket requests per
//     thread (its credit);
//     each thread renders its queue in order; a finished tile reaches the
//     dispatcher after the latency plus its bytes over the bandwidth;
//   - the dispatcher handles one tile at a time (`per_tile` seconds: check,
//     journal, assemble), then asks the scheduler for more buckets for every
//     server with credit, and its image writer thread encodes the tile's
//     rows (`writer_per_tile` seconds, in turn); at the end of
//     the frame idle servers duplicate outstanding buckets and the first tile
//     wins, the others are cancelled (a bucket already started runs on);
//   - each tile also costs `message_per_tile` seconds of CPU that no timer
//     sees (the kernel's side of its messages and wake-ups, the ZeroMQ I/O
//     threads), spent as the tile crosses from the server to the dispatcher
//     by one more thing that runs; the frame does not wait for it;
//   - with --cores C, everything that runs (server threads, the dispatcher,
//     that messaging) shares C cores: each goes at min(1, C / running) of
//     its speed, times the speed of a core while b = min(running, C) of them
//     are busy: 1 alone, E (--loaded-speed, measured) with all C busy, linear
//     between (busy cores share caches, memory and the host; the trace's
//     costs come from a run that kept one core busy).
//   - the frame ends when every bucket is in and the writer has caught up
//     (then `finish` seconds to close the image).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <deque>
#include <fstream>
#include <iostream>
#include <map>
#include <numeric>
#include <set>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include "dispatcher/bucket_scheduler.h"
#include "farm/protocol.h"

namespace {

using reyes::farm::BucketScheduler;

struct Trace {
  int columns = 0, rows = 0;
  double bucketAspect = 1;
  double parse = 0;         // the dispatcher reads the scene before it hands out buckets
  double serverStart = 0;   // a server process's start, up to its hello
  double loadSort = 0;      // a server's scene load and sort
  double sceneBytes = 0;    // the scene shipped to each server
  double tileBytes = 0;     // one tile on the wire
  double perTile = 0;       // the dispatcher's work per tile (its main thread: check, journal, assemble)
  double writerPerTile = 0;  // the image writer's work per tile (its own thread: encoding, compression)
  // CPU per tile that no timer of the farm sees: the kernel's side of each
  // message and wake-up and the ZeroMQ I/O threads, on both ends.
  double messagePerTile = 0;
  double finish = 0;         // after the last tile is written: closing the image
  std::vector<double> cost;  // render seconds of each bucket
};

Trace readTrace(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read " + path);
  Trace t;
  std::string line;
  int lineNumber = 0;
  while (std::getline(in, line)) {
    ++lineNumber;
    std::istringstream words(line);
    std::string key;
    if (!(words >> key) || key[0] == '#') continue;
    auto number = [&]() {
      double v;
      if (!(words >> v)) throw std::runtime_error(path + ":" + std::to_string(lineNumber) + ": a number expected");
      return v;
    };
    if (key == "grid") {
      t.columns = int(number());
      t.rows = int(number());
      t.cost.assign(size_t(t.columns * t.rows), -1);
    } else if (key == "bucket_aspect") {
      t.bucketAspect = number();
    } else if (key == "parse") {
      t.parse = number();
    } else if (key == "server_start") {
      t.serverStart = number();
    } else if (key == "load_sort") {
      t.loadSort = number();
    } else if (key == "scene_bytes") {
      t.sceneBytes = number();
    } else if (key == "tile_bytes") {
      t.tileBytes = number();
    } else if (key == "per_tile") {
      t.perTile = number();
    } else if (key == "writer_per_tile") {
      t.writerPerTile = number();
    } else if (key == "message_per_tile") {
      t.messagePerTile = number();
    } else if (key == "finish") {
      t.finish = number();
    } else if (key == "cost") {
      const int b = int(number());
      const double seconds = number();
      if (b < 0 || size_t(b) >= t.cost.size())
        throw std::runtime_error(path + ":" + std::to_string(lineNumber) + ": bucket outside the grid");
      t.cost[size_t(b)] = seconds;
    } else {
      throw std::runtime_error(path + ":" + std::to_string(lineNumber) + ": unknown key " + key);
    }
  }
  if (t.cost.empty()) throw std::runtime_error(path + ": no grid");
  // Buckets the trace does not time (none in a complete run) cost the mean.
  double sum = 0;
  int known = 0;
  for (double c : t.cost)
    if (c >= 0) sum += c, ++known;
  for (double& c : t.cost)
    if (c < 0) c = known ? sum / known : 0;
  return t;
}

struct Settings {
  int servers = 1, threads = 1;
  double cores = 0;  // 0: every thread has a core of its own
  double loadedSpeed = 1;  // a core's speed with all `cores` busy, against one busy alone
  double latency = 0.0001, bandwidth = 1e9;
};

struct Prediction {
  double wall = 0;
  double renderSeconds = 0;     // every bucket rendered, duplicates included
  double duplicateSeconds = 0;  // of which the copies that lost
  double dispatcherSeconds = 0, writerSeconds = 0, messagingSeconds = 0;
  double firstTile = 0;  // when the first tile reached the dispatcher
};

struct Thread {
  int bucket = -1;
  double left = 0;  // seconds of work at full speed
};

struct Server {
  BucketScheduler::ServerId id = 0;
  double helloAt = 0, readyAt = 0;  // when it joins; when its scene is loaded
  double setupLeft = 0;             // load and sort left (CPU work)
  bool joined = false, ready = false;
  int outstanding = 0;                                // requests not answered
  std::deque<std::pair<double, int>> arriving;        // (time, bucket) requests on the wire
  std::deque<int> queue;                              // requests arrived, not started
  std::set<int> cancelled;
  std::vector<Thread> threads;
};

Prediction simulate(const Trace& t, const Settings& s) {
  BucketScheduler scheduler(t.columns, t.rows, {}, t.bucketAspect);
  const int credit = int(reyes::farm::kBucketSlotsPerThread) * s.threads;
  const double meanCost =
      std::max(1e-6, std::accumulate(t.cost.begin(), t.cost.end(), 0.0) / double(t.cost.size()));
  const double dt = std::min(1e-3, meanCost / 20);
  std::vector<Server> servers(size_t(s.servers));
  for (int i = 0; i < s.servers; ++i) {
    servers[size_t(i)].id = BucketScheduler::ServerId(i + 1);
    servers[size_t(i)].helloAt = t.serverStart;
    servers[size_t(i)].threads.resize(size_t(s.threads));
  }
  std::multimap<double, std::pair<int, int>> tilesOnWire;  // arrival -> (server index, bucket)
  std::deque<std::pair<int, int>> dispatcherQueue;
  double dispatcherLeft = 0;
  int writerQueue = 0;  // tiles assembled, not yet encoded
  double writerLeft = 0;
  double messagingLeft = 0;  // the unseen CPU of the tiles sent so far, not yet spent
  int dispatcherTile = -1, dispatcherFrom = -1;
  Prediction p;
  bool firstTile = true;
  auto handOut = [&](double now) {
    std::vector<BucketScheduler::Ask> asks;
    std::vector<Server*> asking;
    for (Server& srv : servers)
      if (srv.joined && srv.outstanding < credit) {
        asks.push_back({srv.id, credit - srv.outstanding, s.threads});
        asking.push_back(&srv);
      }
    const auto given = scheduler.handOut(asks);  // as the dispatcher hands them out
    for (size_t i = 0; i < asking.size(); ++i)
      for (int b : given[i]) {
        ++asking[i]->outstanding;
        asking[i]->arriving.emplace_back(now + s.latency, b);
      }
  };
  double now = 0;
  bool started = false;
  for (long step = 0;; ++step) {
    now = double(step) * dt;
    if (!started && now >= t.parse) started = true;
    // Who runs now, for the share of the cores each gets.
    int running = (dispatcherTile >= 0 ? 1 : 0) + (writerLeft > 0 ? 1 : 0) + (messagingLeft > 0 ? 1 : 0);
    for (const Server& srv : servers) {
      if (srv.joined && !srv.ready && now >= srv.readyAt) running += 1;
      for (const Thread& th : srv.threads) running += th.bucket >= 0;
    }
    double speed = s.cores > 0 && running > s.cores ? s.cores / running : 1.0;
    if (s.cores > 1 && running > 1)
      speed *= 1 - (1 - s.loadedSpeed) * (std::min(double(running), s.cores) - 1) / (s.cores - 1);
    const double work = dt * speed;
    // Servers that join at once are handed their first buckets together.
    bool joining = false;
    for (Server& srv : servers)
      if (!srv.joined && started && now >= srv.helloAt) {
        srv.joined = joining = true;
        // The scene crosses the network when the first request asks for it.
        srv.readyAt = now + s.latency * 2 + t.sceneBytes / s.bandwidth;
        srv.setupLeft = t.loadSort;
      }
    if (joining) handOut(now);
    for (Server& srv : servers) {
      while (!srv.arriving.empty() && srv.arriving.front().first <= now) {
        srv.queue.push_back(srv.arriving.front().second);
        srv.arriving.pop_front();
      }
      if (srv.joined && !srv.ready && now >= srv.readyAt) {
        srv.setupLeft -= work;
        if (srv.setupLeft <= 0) srv.ready = true;
        continue;
      }
      if (!srv.ready) continue;
      for (Thread& th : srv.threads) {
        if (th.bucket >= 0) {
          th.left -= work;
          p.renderSeconds += work;
          if (th.left <= 0) {
            tilesOnWire.emplace(now + s.latency + t.tileBytes / s.bandwidth,
                                std::make_pair(int(&srv - servers.data()), th.bucket));
            messagingLeft += t.messagePerTile;
            th.bucket = -1;
          }
        }
        while (th.bucket < 0 && !srv.queue.empty()) {
          const int b = srv.queue.front();
          srv.queue.pop_front();
          if (srv.cancelled.erase(b) || scheduler.isDone(b)) {
            --srv.outstanding;  // answered at once, as a server answers a cancel
            continue;
          }
          th.bucket = b;
          th.left = t.cost[size_t(b)];
        }
      }
    }
    while (!tilesOnWire.empty() && tilesOnWire.begin()->first <= now) {
      dispatcherQueue.push_back(tilesOnWire.begin()->second);
      tilesOnWire.erase(tilesOnWire.begin());
    }
    while (dispatcherTile < 0 && !dispatcherQueue.empty()) {
      std::tie(dispatcherFrom, dispatcherTile) = dispatcherQueue.front();
      dispatcherQueue.pop_front();
      if (firstTile) p.firstTile = now, firstTile = false;
      if (scheduler.isDone(dispatcherTile)) {
        // A late copy: recognised and dropped at once.
        --servers[size_t(dispatcherFrom)].outstanding;
        p.duplicateSeconds += t.cost[size_t(dispatcherTile)];
        dispatcherTile = -1;
        handOut(now);
        continue;
      }
      dispatcherLeft = t.perTile;
    }
    if (dispatcherTile >= 0) {
      dispatcherLeft -= work;
      p.dispatcherSeconds += work;
      if (dispatcherLeft <= 0) {
        Server& from = servers[size_t(dispatcherFrom)];
        --from.outstanding;
        // The other holders need not render it: a cancel each.
        for (Server& other : servers)
          if (&other != &from && scheduler.isHeldBy(dispatcherTile, other.id)) other.cancelled.insert(dispatcherTile);
        scheduler.finish(dispatcherTile);
        ++writerQueue;
        dispatcherTile = -1;
        handOut(now);
      }
    }
    if (writerLeft <= 0 && writerQueue > 0) {
      --writerQueue;
      writerLeft = t.writerPerTile;
    }
    if (writerLeft > 0) {
      writerLeft -= work;
      p.writerSeconds += work;
    }
    if (messagingLeft > 0) {
      messagingLeft -= work;
      p.messagingSeconds += work;
    }
    if (scheduler.complete() && dispatcherTile < 0 && dispatcherQueue.empty() && writerQueue == 0 &&
        writerLeft <= 0)
      break;
    if (now > 1e6) throw std::runtime_error("the model did not finish (no servers?)");
  }
  p.wall = now + t.finish;
  return p;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    if (argc < 2) {
      std::cerr << "usage: farm_model TRACE --servers N [--threads K] [--cores C] [--loaded-speed E] [--latency S] "
                   "[--bandwidth B]\n";
      return 2;
    }
    Trace trace = readTrace(argv[1]);
    Settings s;
    for (int i = 2; i + 1 < argc; i += 2) {
      const std::string option = argv[i];
      const double value = std::atof(argv[i + 1]);
      if (option == "--servers") s.servers = std::max(1, int(value));
      else if (option == "--threads") s.threads = std::max(1, int(value));
      else if (option == "--cores") s.cores = value;
      else if (option == "--loaded-speed") s.loadedSpeed = std::clamp(value, 0.05, 1.0);
      else if (option == "--latency") s.latency = value;
      else if (option == "--bandwidth") s.bandwidth = value;
      else throw std::runtime_error("unknown option " + option);
    }
    const Prediction p = simulate(trace, s);
    std::printf(
        "{\"servers\": %d, \"wall_seconds\": %.6f, \"render_seconds\": %.6f, \"duplicate_seconds\": %.6f, "
        "\"dispatcher_seconds\": %.6f, \"writer_seconds\": %.6f, \"messaging_seconds\": %.6f, "
        "\"first_tile_seconds\": %.6f}\n",
        s.servers, p.wall, p.renderSeconds, p.duplicateSeconds, p.dispatcherSeconds, p.writerSeconds, p.messagingSeconds,
        p.firstTile);
  } catch (const std::exception& e) {
    std::cerr << "farm_model: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
