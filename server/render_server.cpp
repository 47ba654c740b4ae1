#include "server/render_server.h"

#include <fcntl.h>
#include <tbb/global_control.h>
#include <tbb/task_arena.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <deque>
#include <iostream>
#include <map>
#include <mutex>
#include <optional>
#include <set>
#include <thread>
#include <tuple>
#include <zmq.hpp>

#include "core/util/process_time.h"
#include "farm/drop_log.h"
#include "farm/socket_setup.h"
#include "farm/tile_codec.h"
#include "server/file_fetcher.h"
#include "server/scene_store.h"
#include "core/util/usable_cores.h"

namespace reyes::farm {

namespace {

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

std::string hostAndPid() {
  char host[256] = "host";
  gethostname(host, sizeof host - 1);
  return std::string(host) + ":" + std::to_string(getpid());
}

// One bucket the dispatcher asked for.
struct BucketJob {
  std::string sceneHash;
  uint32_t frame = 0;
  uint32_t bucket = 0;
};

// What rendering a job cost, for the counters the server reports.
struct JobWork {
  double loadSortSeconds = 0;
  uint64_t buckets = 0, grids = 0, micropolygons = 0;
  JobWork& operator+=(const JobWork& w) {
    loadSortSeconds += w.loadSortSeconds;
    buckets += w.buckets, grids += w.grids, micropolygons += w.micropolygons;
    return *this;
  }
};

// A finished job, with the connection generation it belongs to: results of a
// connection the dispatcher forgot are not sent. Neither a tile nor an error
// means the bucket was cancelled.
struct Outgoing {
  uint64_t generation;
  std::optional<wire::Tile> tile;
  std::optional<wire::Error> error;
  JobWork work;
};

// Tiles are sent in messages of at most this many bytes (a server with many
// threads and large buckets finishes more at once).
constexpr size_t kMaxTilesMessageBytes = size_t(8) << 20;

class RenderServer {
 public:
  explicit RenderServer(const ServerOptions& options)
      : options_(options),
        threads_(int(std::min(kMaxServerThreads, options.threads > 0 ? uint32_t(options.threads)
                                                                      : uint32_t(usableCores())))),
        slots_(int(kBucketSlotsPerThread) * threads_),
        name_(hostAndPid()),
        // Render threads wake the main thread to send their questions. An
        // unanswered one gives up after a while longer than it takes to
        // notice a silent dispatcher (which abandons them all).
        fetcher_([this] { wakeMainThread(); },
                 std::chrono::milliseconds(int64_t(1000 * std::max(30.0, 3 * options.dispatcherTimeout)))),
        // The scene's own errors, which its dispatcher reports too: a
        // request this server's --max-array-bytes refuses is named here.
        store_(options.maxSceneBytes, options.maxArrayBytes,
               [this](const std::string& hash, const Diagnostic& d) { log("scene " + hash + ": " + d.format()); }),
        parallelism_(tbb::global_control::max_allowed_parallelism, size_t(threads_) + 1),
        arena_(threads_, 0),
        socket_(context_, zmq::socket_type::dealer),
        started_(Clock::now()) {
    if (pipe2(wake_, O_NONBLOCK | O_CLOEXEC) != 0) throw std::runtime_error("cannot make a pipe");
    // The cache (with what earlier servers of this host left in it) is
    // pruned when this server writes to it, not at start-up: a server that
    // ships no texture never reads the cache's directory.
    store_.setTextureCacheBytes(options.textureCacheBytes);
    store_.setFileFetcher(&fetcher_);
    setCommonOptions(socket_, kMaxServerMessageBytes);
    socket_.set(zmq::sockopt::immediate, 1);  // no hellos queued for a dispatcher not there
    if (!options.curveKeysDir.empty()) {
      if (!curveAvailable()) throw std::runtime_error("this libzmq has no CURVE support");
      setCurveClient(socket_, loadServerKeys(options.curveKeysDir));
    }
    // Told of each new connection, the server speaks at once: a dispatcher
    // started for the next frame hears from its servers in milliseconds,
    // not at their next heartbeat.
    const std::string monitorEndpoint = "inproc://connections";
    if (zmq_socket_monitor(socket_.handle(), monitorEndpoint.c_str(), ZMQ_EVENT_HANDSHAKE_SUCCEEDED) != 0)
      throw std::runtime_error("cannot monitor the dispatcher connection");
    monitor_.connect(monitorEndpoint);
    socket_.connect(options.endpoint);
  }

  ~RenderServer() {
    fetcher_.abandonAll("the server is stopping");
    arena_.terminate();
    close(wake_[0]);
    close(wake_[1]);
  }

  int run();

 private:
  void log(const std::string& message) {
    // One write per line: scene parses log from their own threads.
    if (!options_.quiet) std::cerr << ("reyes-server " + name_ + ": " + message + "\n") << std::flush;
  }
  void logDropped(const std::string& message) {
    const std::string line = dropLog_.admit(message);
    if (!line.empty()) log(line);
  }
  void send(wire::Envelope& envelope);
  void fillStatus(wire::Credit* credit, wire::ServerCounters* counters);
  void sayHello();
  void receive(const zmq::message_t& message);
  void startBucket(const BucketJob& job);
  void renderJob(const BucketJob& job, uint64_t generation);
  void sendFinished();
  void sendQuestions();
  void forgetConnection();
  bool newConnection();
  void wakeMainThread() {
    const char byte = 1;
    (void)!write(wake_[1], &byte, 1);
  }

  ServerOptions options_;
  DropLog dropLog_;
  int threads_;
  // Finished tiles go out in batches of kBatch per thread (or sooner when the
  // server runs out of work): every message costs a wake-up of this thread,
  // of ZeroMQ's I/O threads and of the dispatcher, and on a machine whose
  // cores all render, those wake-ups cost as much CPU as the sockets.
  static constexpr int kBatch = int(kBucketSlotsPerThread) / 2;
  int slots_;  // bucket requests held at once: one batch rendering while the last is answered
  std::string name_;
  FileFetcher fetcher_;  // before the scenes, whose threads may be waiting in it
  SceneStore store_;
  tbb::global_control parallelism_;
  tbb::task_arena arena_;
  zmq::context_t context_;
  zmq::socket_t socket_;
  zmq::socket_t monitor_{context_, zmq::socket_type::pair};  // the socket's handshakes
  int wake_[2] = {-1, -1};  // render threads write a byte when a result is ready
  Clock::time_point started_;

  bool welcomed_ = false;
  int exitCode_ = -1;
  Clock::time_point lastHeard_, lastSent_;
  uint64_t requestsReceived_ = 0;
  int held_ = 0;  // requests received, their result not yet sent
  std::atomic<uint64_t> generation_{0};
  std::map<std::string, std::vector<BucketJob>> waitingForScene_;
  // Buckets finished on other servers, told while the scene was on its way
  // (frame, buckets): abandoned once it is here.
  std::map<std::string, std::vector<std::pair<uint32_t, std::vector<uint32_t>>>> finishedBeforeScene_;
  size_t finishedBeforeSceneCount_ = 0;  // buckets in it, bounded: beyond, they cost memory, not pixels
  static constexpr size_t kMaxFinishedBeforeScene = size_t(1) << 22;

  std::mutex finishedMutex_;
  std::deque<Outgoing> finished_;
  std::atomic<int> running_{0};  // jobs enqueued and not finished
  // Buckets asked for and not started, in the order they were asked for
  // (a server renders a rectangle row by row: neighbours share grids in its
  // caches, and the dispatcher duplicates what it would reach last), each
  // with the connection generation it was asked in.
  std::mutex jobsMutex_;
  std::deque<std::pair<BucketJob, uint64_t>> jobs_;
  // Buckets the dispatcher no longer wants (scene hash, frame, bucket):
  // skipped if they have not started.
  std::mutex cancelledMutex_;
  std::set<std::tuple<std::string, uint32_t, uint32_t>> cancelled_;
  bool takeCancelled(const BucketJob& job);
  // The lane of the dispatcher's timeline a rendering bucket takes: the
  // lowest one free, so lanes are 0 .. threads - 1 (the arena runs at most
  // that many jobs at once) and buckets in one lane never overlap in time.
  // (TBB's thread and slot indices need not be either.)
  struct Lane {
    explicit Lane(RenderServer& server) : server(server), index(server.takeLane()) {}
    ~Lane() { server.freeLane(index); }
    Lane(const Lane&) = delete;
    Lane& operator=(const Lane&) = delete;
    RenderServer& server;
    const int index;
  };
  int takeLane();
  void freeLane(int lane);
  std::mutex lanesMutex_;
  std::vector<bool> laneBusy_;

  // The work of the jobs whose results the main thread has taken (sent,
  // or dropped with a forgotten connection): the counters a message carries
  // never count a bucket whose tile comes in a later message.
  JobWork reported_;
};

void RenderServer::send(wire::Envelope& envelope) {
  const std::string bytes = encode(envelope, options_.protocolVersion);
  // Never block: with no dispatcher connected the message is dropped, and
  // the hello/heartbeat timers make up for it.
  (void)socket_.send(zmq::buffer(bytes), zmq::send_flags::dontwait);
  lastSent_ = Clock::now();
}

void RenderServer::fillStatus(wire::Credit* credit, wire::ServerCounters* counters) {
  credit->set_requests_received(requestsReceived_);
  credit->set_free_slots(uint32_t(std::max(0, slots_ - held_)));
  const ProcessUsage usage = processUsage();  // every tile message carries it
  counters->set_cpu_seconds(usage.cpuSeconds);
  counters->set_wall_seconds(secondsSince(started_));
  counters->set_load_sort_seconds(reported_.loadSortSeconds);
  counters->set_buckets(reported_.buckets);
  counters->set_grids_diced(reported_.grids);
  counters->set_micropolygons(reported_.micropolygons);
  counters->set_involuntary_switches(usage.involuntarySwitches);
}

void RenderServer::sayHello() {
  wire::Envelope e;
  auto* hello = e.mutable_hello();
  hello->set_name(name_);
  hello->set_threads(uint32_t(threads_));
  fillStatus(hello->mutable_credit(), hello->mutable_counters());
  send(e);
}

// The dispatcher forgot us (restarted, or took us for dead): drop what it
// asked of this connection; results of running jobs are discarded.
void RenderServer::forgetConnection() {
  welcomed_ = false;
  ++generation_;
  held_ = 0;  // what is still rendering belongs to the old generation and is not sent
  waitingForScene_.clear();
  finishedBeforeScene_.clear();
  finishedBeforeSceneCount_ = 0;
  requestsReceived_ = 0;
  fetcher_.abandonAll("the connection to the dispatcher was lost");
}

// True when the monitor reports a connection made since the last call (a
// dispatcher restarted on the same endpoint, or the link came back).
bool RenderServer::newConnection() {
  bool connected = false;
  zmq::message_t event, endpoint;
  while (monitor_.recv(event, zmq::recv_flags::dontwait)) {
    if (event.more()) (void)monitor_.recv(endpoint, zmq::recv_flags::none);
    connected = true;
  }
  return connected;
}

void RenderServer::startBucket(const BucketJob& job) {
  ++running_;
  {
    std::lock_guard lock(jobsMutex_);
    jobs_.push_back({job, generation_});
  }
  // TBB's enqueue does not keep the order of its tasks; the jobs' own queue
  // does: each task renders the oldest job.
  arena_.enqueue([this] {
    std::pair<BucketJob, uint64_t> next;
    {
      std::lock_guard lock(jobsMutex_);
      next = std::move(jobs_.front());
      jobs_.pop_front();
    }
    renderJob(next.first, next.second);
  });
}

void RenderServer::renderJob(const BucketJob& job, uint64_t generation) {
  Outgoing out{generation, {}, {}, {}};
  if (generation == generation_ && !takeCancelled(job)) {
    bool rendering = false;  // past loading the scene: an error is this bucket's
    try {
      double loadSort = 0;
      auto frame = store_.frame(job.sceneHash, job.frame, &loadSort);
      out.work.loadSortSeconds = loadSort;
      // Finished on another server since it was asked for: as if cancelled.
      if (frame && frame->prepared->abandoned(int(std::min<uint32_t>(job.bucket, INT32_MAX)))) frame.reset();
      if (frame) {
        if (job.bucket >= uint32_t(frame->context->layout.count()))
          throw std::runtime_error("bucket " + std::to_string(job.bucket) + " is not in frame index " +
                                   std::to_string(job.frame));
        RenderStats stats;
        const Lane lane(*this);
        const auto begin = Clock::now();
        rendering = true;
        if (options_.failBuckets.count(job.bucket))
          throw std::runtime_error("bucket " + std::to_string(job.bucket) + " fails as --fail-buckets asks");
        const Tile tile = renderBucket(frame->sceneFor(int(job.bucket), stats), int(job.bucket), stats);
        wire::Tile& t = out.tile.emplace();
        tileToWire(tile, &t);
        t.set_scene_hash(job.sceneHash);
        t.set_frame(job.frame);
        // For the dispatcher's timeline: when, and in which lane.
        t.set_render_start_seconds(std::chrono::duration<double>(begin - started_).count());
        t.set_render_seconds(secondsSince(begin));
        t.set_thread(uint32_t(lane.index));
        out.work.buckets = 1;
        out.work.grids = stats.diced;
        out.work.micropolygons = stats.micropolygons;
      }
    } catch (const std::exception& e) {
      out.tile.reset();
      wire::Error& error = out.error.emplace();
      error.set_scene_hash(job.sceneHash);
      error.set_message(e.what());
      if (rendering) {
        error.set_frame(job.frame);
        error.set_bucket(job.bucket);
      }
    }
  }
  const bool urgent = !out.tile;  // errors and cancels free their slot at once
  size_t ready;
  {
    std::lock_guard lock(finishedMutex_);
    finished_.push_back(std::move(out));
    ready = finished_.size();
  }
  const bool idle = --running_ == 0;
  if (idle || urgent || ready >= size_t(kBatch * threads_)) wakeMainThread();
}

int RenderServer::takeLane() {
  std::lock_guard lock(lanesMutex_);
  auto it = std::find(laneBusy_.begin(), laneBusy_.end(), false);
  if (it == laneBusy_.end()) it = laneBusy_.insert(it, false);
  *it = true;
  return int(it - laneBusy_.begin());
}

void RenderServer::freeLane(int lane) {
  std::lock_guard lock(lanesMutex_);
  laneBusy_[size_t(lane)] = false;
}

bool RenderServer::takeCancelled(const BucketJob& job) {
  std::lock_guard lock(cancelledMutex_);
  return cancelled_.erase({job.sceneHash, job.frame, job.bucket}) != 0;
}

void RenderServer::sendFinished() {
  char drain[256];
  while (read(wake_[0], drain, sizeof drain) > 0) {
  }
  std::deque<Outgoing> ready;
  {
    std::lock_guard lock(finishedMutex_);
    ready.swap(finished_);
  }
  // Every finished slot is free again before the credit is stated.
  std::vector<wire::Envelope> batches(1);
  // The work each batch's counters add: a tile's goes with its own batch,
  // so no message counts a bucket whose tile comes later.
  std::vector<JobWork> batchWork(1);
  size_t batchBytes = 0;
  bool freed = false;
  for (auto& out : ready) {
    if (out.generation != generation_ || !out.tile) batchWork.back() += out.work;
    if (out.generation != generation_) continue;  // held_ was reset with the generation
    --held_;
    freed = true;
    if (out.tile) {
      const size_t bytes = out.tile->ByteSizeLong();
      if (batchBytes > 0 && batchBytes + bytes > kMaxTilesMessageBytes) {
        batches.emplace_back();
        batchWork.emplace_back();
        batchBytes = 0;
      }
      *batches.back().mutable_tiles()->add_tiles() = std::move(*out.tile);
      batchWork.back() += out.work;
      batchBytes += bytes;
    } else if (out.error) {
      std::cerr << "reyes-server " << name_ << ": cannot render: " << out.error->message() << std::endl;
      wire::Envelope e;
      *e.mutable_error() = std::move(*out.error);
      send(e);
    }  // else cancelled: nothing to send
  }
  if (batchBytes == 0) {
    reported_ += batchWork.front();
    // Only cancelled buckets (or errors): the credit they free goes out now,
    // not with the next heartbeat.
    if (freed) {
      wire::Envelope e;
      fillStatus(e.mutable_heartbeat()->mutable_credit(), e.mutable_heartbeat()->mutable_counters());
      send(e);
    }
    return;
  }
  for (size_t k = 0; k < batches.size(); ++k) {
    reported_ += batchWork[k];
    fillStatus(batches[k].mutable_tiles()->mutable_credit(), batches[k].mutable_tiles()->mutable_counters());
    batches[k].mutable_tiles()->set_sent_at_seconds(secondsSince(started_));
    send(batches[k]);
  }
}

// The render threads' questions for files the scene did not ship.
void RenderServer::sendQuestions() {
  if (!welcomed_) return;  // asked once the dispatcher knows this server
  for (wire::FileWanted& question : fetcher_.takeQuestions()) {
    wire::Envelope e;
    *e.mutable_file_wanted() = std::move(question);
    send(e);
  }
}

void RenderServer::receive(const zmq::message_t& message) {
  Decoded d = decode(message.data(), message.size(), size_t(kMaxServerMessageBytes), options_.protocolVersion);
  if (d.versionMismatch) {
    if (d.envelope.has_error()) {
      std::cerr << "reyes-server " << name_ << ": refused by the dispatcher: " << d.envelope.error().message()
                << std::endl;
      if (d.envelope.error().fatal()) exitCode_ = 3;
      return;
    }
    logDropped("dropped a message from the dispatcher: " + d.error);
    wire::Envelope e;
    e.mutable_error()->set_message("server " + name_ + " speaks protocol version " +
                                   std::to_string(options_.protocolVersion) + ", not " +
                                   std::to_string(d.envelope.version()));
    e.mutable_error()->set_fatal(true);
    send(e);
    return;
  }
  if (!d.ok) {
    logDropped("dropped a message from the dispatcher: " + d.error);
    return;
  }
  lastHeard_ = Clock::now();
  wire::Envelope& e = d.envelope;
  switch (e.body_case()) {
    case wire::Envelope::kWelcome:
      if (!welcomed_) log("connected to " + options_.endpoint);
      welcomed_ = true;
      break;
    case wire::Envelope::kHelloAgain:
      forgetConnection();
      sayHello();
      break;
    case wire::Envelope::kHeartbeat:
      break;
    case wire::Envelope::kScene: {
      const std::string hash = e.scene().hash();
      std::string problem = store_.has(hash) ? std::string() : store_.add(e.scene());
      auto waiting = std::move(waitingForScene_[hash]);
      waitingForScene_.erase(hash);
      auto finished = std::move(finishedBeforeScene_[hash]);
      finishedBeforeScene_.erase(hash);
      for (const auto& told : finished) finishedBeforeSceneCount_ -= told.second.size();
      if (!problem.empty()) {
        std::cerr << "reyes-server " << name_ << ": cannot load scene " << hash << ": " << problem << std::endl;
        held_ -= int(waiting.size());
        wire::Envelope error;
        error.mutable_error()->set_scene_hash(hash);
        error.mutable_error()->set_message(problem);
        send(error);
        break;
      }
      log("received scene " + hash + " (" + std::to_string(e.scene().files_size()) + " files)");
      for (const auto& [frame, buckets] : finished) store_.abandon(hash, frame, buckets);
      for (auto& request : waiting) startBucket(request);
      break;
    }
    case wire::Envelope::kBucketRequest: {
      if (!welcomed_) break;
      const auto& request = e.bucket_request();
      const bool loaded = store_.has(request.scene_hash());
      if (request.finished_size() > 0) {
        std::vector<uint32_t> finished(request.finished().begin(), request.finished().end());
        if (loaded) {
          store_.abandon(request.scene_hash(), request.frame(), finished);
        } else if (finishedBeforeSceneCount_ + finished.size() <= kMaxFinishedBeforeScene) {
          finishedBeforeSceneCount_ += finished.size();
          finishedBeforeScene_[request.scene_hash()].emplace_back(request.frame(), std::move(finished));
        }
      }
      for (uint32_t bucket : request.buckets()) {
        ++requestsReceived_;
        ++held_;
        BucketJob job{request.scene_hash(), request.frame(), bucket};
        if (loaded) {
          startBucket(job);
          continue;
        }
        auto& waiting = waitingForScene_[job.sceneHash];
        if (waiting.empty()) {
          wire::Envelope want;
          want.mutable_scene_wanted()->set_hash(job.sceneHash);
          send(want);
        }
        waiting.push_back(std::move(job));
      }
      break;
    }
    case wire::Envelope::kCancel: {
      if (!welcomed_ || held_ == 0) break;
      std::lock_guard lock(cancelledMutex_);
      // Cancels that came after their bucket had started stay here; the set
      // is bounded, and forgetting a cancel only costs a render.
      if (cancelled_.size() >= size_t(2 * slots_)) cancelled_.clear();
      cancelled_.insert({e.cancel().scene_hash(), e.cancel().frame(), e.cancel().bucket()});
      break;
    }
    case wire::Envelope::kFileAnswer: {
      std::string why;
      if (!fetcher_.answer(e.file_answer(), &why)) logDropped("dropped " + why + " from the dispatcher");
      break;
    }
    case wire::Envelope::kError:
      log("the dispatcher says: " + e.error().message());
      if (e.error().fatal()) exitCode_ = 3;
      break;
    default:
      logDropped("dropped an unexpected " + bodyName(e) + " message from the dispatcher");
  }
}

int RenderServer::run() {
  log("serving with " + std::to_string(threads_) + " threads, connecting to " + options_.endpoint);
  auto lastHello = Clock::now() - std::chrono::hours(1);
  lastHeard_ = lastSent_ = Clock::now();
  while (exitCode_ < 0) {
    // A due hello (the first one at once) waits for the socket to become
    // writable, which with ZMQ_IMMEDIATE is the moment a dispatcher is
    // connected: a short frame does not wait a poll timeout for its server.
    const bool helloDue = !welcomed_ && secondsSince(lastHello) >= 1.0;
    const short socketEvents = ZMQ_POLLIN | (helloDue ? ZMQ_POLLOUT : 0);
    zmq::pollitem_t items[] = {{socket_.handle(), 0, socketEvents, 0},
                               {nullptr, wake_[0], ZMQ_POLLIN, 0},
                               {monitor_.handle(), 0, ZMQ_POLLIN, 0}};
    zmq::poll(items, 3, std::chrono::milliseconds(50));
    // A new connection while welcomed: a heartbeat at once, which a new
    // dispatcher answers with hello-again and the old one (a link that came
    // back) just takes. Not a hello: one not yet welcomed says hello as the
    // connection opens anyway, and a second would make the dispatcher take
    // the buckets it has just sent for lost.
    if ((items[2].revents & ZMQ_POLLIN) && newConnection() && welcomed_)
      lastSent_ = Clock::now() - std::chrono::hours(1);
    if (items[0].revents & ZMQ_POLLIN) {
      zmq::message_t message;
      while (exitCode_ < 0 && socket_.recv(message, zmq::recv_flags::dontwait)) {
        // A multi-part message is junk to us: read it whole and drop it.
        bool more = message.more();
        if (more)
          logDropped("dropped a multi-part message from the dispatcher");
        else
          receive(message);
        while (more && socket_.recv(message, zmq::recv_flags::dontwait)) more = message.more();
      }
    }
    sendFinished();
    sendQuestions();
    if (!welcomed_) {
      if (helloDue && (items[0].revents & ZMQ_POLLOUT)) {
        sayHello();
        lastHello = Clock::now();
      }
    } else if (secondsSince(lastHeard_) > options_.dispatcherTimeout) {
      log("no word from the dispatcher for " + std::to_string(int(options_.dispatcherTimeout)) +
          " s; saying hello until it answers");
      forgetConnection();
    } else if (secondsSince(lastSent_) >= options_.heartbeatSeconds) {
      wire::Envelope e;
      fillStatus(e.mutable_heartbeat()->mutable_credit(), e.mutable_heartbeat()->mutable_counters());
      send(e);
    }
  }
  return exitCode_;
}

}  // namespace

int runRenderServer(const ServerOptions& options) {
  try {
    RenderServer server(options);
    return server.run();
  } catch (const std::exception& e) {
    std::cerr << "reyes-server: " << e.what() << std::endl;
    return 2;
  }
}

}  // namespace reyes::farm
