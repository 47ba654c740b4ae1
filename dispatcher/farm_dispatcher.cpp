#include "dispatcher/farm_dispatcher.h"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <thread>
#include <zmq.hpp>

#include "core/io/display_output.h"
#include "core/io/image_writer.h"
#include "core/render/frame_layout.h"
#include "core/util/process_time.h"
#include "core/util/usable_cores.h"
#include "dispatcher/bucket_scheduler.h"
#include "dispatcher/farm_stats.h"
#include "dispatcher/farm_timeline.h"
#include "dispatcher/file_shipper.h"
#include "dispatcher/local_servers.h"
#include "dispatcher/scene_package.h"
#include "dispatcher/tile_journal.h"
#include "farm/drop_log.h"
#include "farm/socket_setup.h"
#include "farm/tile_codec.h"
#include "farm/zap_authenticator.h"
#include "reyes/progress_bar.h"

namespace reyes::farm {

namespace {

using Clock = std::chrono::steady_clock;
double secondsSince(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

bool operator==(const PixelRect& a, const PixelRect& b) {
  return a.x0 == b.x0 && a.y0 == b.y0 && a.x1 == b.x1 && a.y1 == b.y1;
}

// The timeline's name for what the image writer reports.
const char* timelineKind(DisplayStreams::Event event) {
  switch (event) {
    case DisplayStreams::Event::Wrote:
      return "write";
    case DisplayStreams::Event::WaitedForWriter:
      break;
  }
  return "wait for writer";
}

// The farm gave up (a server cannot load the scene, no servers): exit non-zero.
struct FarmFailure : std::runtime_error {
  using std::runtime_error::runtime_error;
};
// This frame cannot be finished (a bucket failed on several servers); the
// next frames are still rendered.
struct FrameFailure : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// A bucket that fails on this many servers fails its frame (or sooner, when
// every connected server has failed it).
constexpr size_t kMaxBucketFailures = 3;

// A connected server, by its ROUTER routing id.
struct Link {
  BucketScheduler::ServerId id;
  std::string name;
  Clock::time_point lastHeard;
  int threads = 1;
  uint64_t requestsSent = 0;      // bucket requests sent on this connection
  uint64_t requestsReceived = 0;  // ... of which it had received (its last credit)
  uint32_t freeSlots = 0;
  // What the server claims, within what its threads can use.
  void setFreeSlots(uint32_t claimed) { freeSlots = std::min(claimed, kBucketSlotsPerThread * uint32_t(threads)); }
  int credit() const { return int(freeSlots) - int(requestsSent - requestsReceived); }
};

// The counters a server reported first and last in this run.
struct ServerTally {
  ServerRecord record;
  wire::ServerCounters first, last;
};

// The frame being rendered.
struct ActiveFrame {
  const FramePlan* plan;
  std::unique_ptr<FrameLayout> context;      // no sample pattern: the servers sample
  std::unique_ptr<DisplayStreams> displays;  // declared before the film that streams into it
  std::unique_ptr<Film> film;
  std::unique_ptr<BucketScheduler> scheduler;
  std::map<int, std::vector<std::string>> bucketFailures;  // the servers' messages, by bucket
  // Buckets finished (or resumed), in order, and how many of them each
  // server has been told of: each request tells a server the rest, so it
  // frees what it kept for buckets rendered elsewhere.
  std::vector<uint32_t> finished;
  std::map<BucketScheduler::ServerId, size_t> finishedTold;
};

class Dispatcher {
 public:
  // localServers: the --local servers, forked already, told the endpoint here.
  Dispatcher(const DispatchOptions& options, LocalServers* localServers);
  int run();

 private:
  void log(const std::string& message) {
    if (bar_) bar_->finish();
    if (!options_.quiet) std::cerr << "reyes-dispatch: " << message << std::endl;
  }
  void bindSockets();
  void send(const std::string& identity, wire::Envelope& envelope);
  void pump(int timeoutMs);
  void receive(const std::string& identity, const zmq::message_t& payload, Clock::time_point arrival);
  void handleHello(const std::string& identity, const wire::Hello& hello);
  void handleTile(Link& link, const wire::Tile& tile);
  void handleBucketFailure(Link& link, const wire::Error& error);
  void takeCounters(Link& link, const wire::Credit& credit, const wire::ServerCounters& counters);
  void refuse(const std::string& from, const std::string& why);
  void cancelDuplicates(int bucket, BucketScheduler::ServerId answered);
  void sendFileAnswer(const std::string& identity, wire::FileAnswer& answer);
  void dropDeadServers();
  void handOutBuckets();
  void waitForServers(size_t wanted, const std::string& why);
  // `last`: no frame follows (it is not recorded in the journal as written:
  // the journal is removed once it is).
  void renderFrame(const FramePlan& plan, bool last);
  bool alreadyWritten(const FramePlan& plan);
  std::string linkName(const std::string& identity) const;
  FarmStats stats(double wall) const;

  DispatchOptions options_;
  Clock::time_point started_ = Clock::now();
  FarmTimeline timeline_{started_};
  DropLog dropLog_;
  DiagnosticSink sink_;
  ScenePackage package_;
  std::string sceneBytes_;  // the encoded Scene message, made on first request
  zmq::context_t context_;
  std::unique_ptr<ZapAuthenticator> zap_;
  zmq::socket_t router_;
  LocalServers* localServers_;
  std::string localEndpoint_;

  std::map<std::string, Link> links_;           // by routing id
  std::map<std::string, ServerTally> tallies_;  // by server name
  BucketScheduler::ServerId nextId_ = 1;
  Clock::time_point lastHeartbeat_ = Clock::now();
  std::optional<ActiveFrame> frame_;
  // Texture files the scene did not ship, for the servers that ask.
  FileShipper files_{options_.curveKeysDir, uint64_t(kMaxServerMessageBytes) - (uint64_t(1) << 20)};
  std::map<uint32_t, std::vector<wire::Tile>> journaled_;  // --resume: tiles by frame index
  std::map<uint32_t, wire::JournalRecord> written_;        // --resume: frames written, by index
  std::string journalPath_;
  std::unique_ptr<TileJournal> journal_;
  std::unique_ptr<ProgressBar> bar_;
  std::vector<FrameRecord> frames_;
};

Dispatcher::Dispatcher(const DispatchOptions& options, LocalServers* localServers)
    : options_(options),
      sink_([quiet = options.quiet](const Diagnostic& d) {
        if (quiet && d.severity < Severity::Error) return;
        std::cerr << d.format() << "\n";
      }),
      router_(context_, zmq::socket_type::router),
      localServers_(localServers) {
  journalPath_ = options.journalPath;
  if (journalPath_.empty())
    journalPath_ =
        (options.output.empty() ? (options.input == "-" ? "reyes-dispatch" : options.input) : options.output) +
        ".journal";
}

void Dispatcher::bindSockets() {
  setCommonOptions(router_, kMaxDispatcherMessageBytes);
  router_.set(zmq::sockopt::router_mandatory, 1);
  if (!options_.curveKeysDir.empty()) {
    if (!curveAvailable()) throw std::runtime_error("this libzmq has no CURVE support");
    const DispatcherKeys keys = loadDispatcherKeys(options_.curveKeysDir);
    zap_ = std::make_unique<ZapAuthenticator>(context_, keys.allowedServers, [this](const std::string& m) { log(m); });
    setCurveServer(router_, keys);
  }
  if (!options_.listen.empty()) {
    router_.bind(options_.listen);
    log("listening on " + router_.get(zmq::sockopt::last_endpoint));
  }
  if (options_.localServers > 0) {
    router_.bind("tcp://127.0.0.1:*");
    localEndpoint_ = router_.get(zmq::sockopt::last_endpoint);
  }
}

void Dispatcher::send(const std::string& identity, wire::Envelope& envelope) {
  FarmTimeline::Busy busy(timeline_, "send");
  const std::string bytes = encode(envelope);
  try {
    if (!router_.send(zmq::buffer(identity), zmq::send_flags::sndmore | zmq::send_flags::dontwait)) return;
    (void)router_.send(zmq::buffer(bytes), zmq::send_flags::dontwait);
  } catch (const zmq::error_t&) {
    return;  // the peer is gone (ROUTER_MANDATORY); its heartbeat timeout handles it
  }
  if (auto it = links_.find(identity); it != links_.end()) tallies_[it->second.name].record.bytesSent += bytes.size();
}

std::string Dispatcher::linkName(const std::string& identity) const {
  auto it = links_.find(identity);
  return it != links_.end() ? it->second.name : "an unknown peer";
}

void Dispatcher::refuse(const std::string& from, const std::string& why) {
  const std::string line = dropLog_.admit("dropped a message from " + from + ": " + why);
  if (!line.empty()) log(line);
}

void Dispatcher::pump(int timeoutMs) {
  zmq::pollitem_t item{router_.handle(), 0, ZMQ_POLLIN, 0};
  zmq::poll(&item, 1, std::chrono::milliseconds(timeoutMs));
  for (int n = 0; n < 10000; ++n) {
    zmq::message_t identity, payload;
    const auto arrival = Clock::now();
    if (!router_.recv(identity, zmq::recv_flags::dontwait)) break;
    bool more = identity.more();
    if (!more) continue;
    (void)router_.recv(payload, zmq::recv_flags::none);
    timeline_.busy("receive", arrival, Clock::now());
    more = payload.more();
    if (more) {
      while (more) {
        zmq::message_t extra;
        (void)router_.recv(extra, zmq::recv_flags::none);
        more = extra.more();
      }
      refuse(linkName(identity.to_string()), "multi-part message");
      continue;
    }
    receive(identity.to_string(), payload, arrival);
  }
  if (journal_) {
    FarmTimeline::Busy busy(timeline_, "journal");
    journal_->flush();
  }
  dropDeadServers();
  if (secondsSince(lastHeartbeat_) >= 1.0) {
    lastHeartbeat_ = Clock::now();
    for (auto& [identity, link] : links_) {
      wire::Envelope e;
      e.mutable_heartbeat();
      send(identity, e);
    }
  }
  handOutBuckets();
}

void Dispatcher::receive(const std::string& identity, const zmq::message_t& payload, Clock::time_point arrival) {
  auto linkIt = links_.find(identity);
  if (linkIt != links_.end()) tallies_[linkIt->second.name].record.bytesReceived += payload.size();
  const auto decodeStart = Clock::now();
  Decoded d = decode(payload.data(), payload.size(), size_t(kMaxDispatcherMessageBytes));
  timeline_.busy("receive", decodeStart, Clock::now());
  if (d.versionMismatch) {
    const std::string who = d.envelope.has_hello() ? "server '" + d.envelope.hello().name() + "'" : linkName(identity);
    log("refused " + who + ": it speaks protocol version " + std::to_string(d.envelope.version()) +
        ", this dispatcher version " + std::to_string(kProtocolVersion));
    wire::Envelope e;
    e.mutable_error()->set_message("protocol version " + std::to_string(d.envelope.version()) +
                                   " refused: the dispatcher speaks version " + std::to_string(kProtocolVersion));
    e.mutable_error()->set_fatal(true);
    send(identity, e);
    return;
  }
  if (!d.ok) return refuse(linkName(identity), d.error);
  wire::Envelope& e = d.envelope;
  if (e.has_hello()) return handleHello(identity, e.hello());
  if (linkIt == links_.end()) {
    // A server we do not know (we restarted, or took it for dead): start over.
    wire::Envelope again;
    again.mutable_hello_again();
    send(identity, again);
    return;
  }
  Link& link = linkIt->second;
  link.lastHeard = Clock::now();
  switch (e.body_case()) {
    case wire::Envelope::kHeartbeat:
      takeCounters(link, e.heartbeat().credit(), e.heartbeat().counters());
      break;
    case wire::Envelope::kTiles:
      takeCounters(link, e.tiles().credit(), e.tiles().counters());
      timeline_.heardFrom(link.name, e.tiles().sent_at_seconds(), arrival);
      for (const wire::Tile& tile : e.tiles().tiles()) handleTile(link, tile);
      break;
    case wire::Envelope::kSceneWanted: {
      if (e.scene_wanted().hash() != package_.scene.hash()) {
        refuse(link.name, "asks for unknown scene " + e.scene_wanted().hash());
        break;
      }
      FarmTimeline::Busy busy(timeline_, "send");
      if (sceneBytes_.empty()) {
        wire::Envelope scene;
        *scene.mutable_scene() = package_.scene;
        sceneBytes_ = encode(scene);
      }
      try {
        if (router_.send(zmq::buffer(identity), zmq::send_flags::sndmore | zmq::send_flags::dontwait) &&
            router_.send(zmq::buffer(sceneBytes_), zmq::send_flags::dontwait))
          tallies_[link.name].record.bytesSent += sceneBytes_.size();
      } catch (const zmq::error_t&) {
      }
      break;
    }
    case wire::Envelope::kFileWanted:
      if (auto answer = files_.answer(identity, e.file_wanted())) sendFileAnswer(identity, *answer);
      break;
    case wire::Envelope::kError:
      if (e.error().has_bucket() && !e.error().fatal() && e.error().scene_hash() == package_.scene.hash()) {
        handleBucketFailure(link, e.error());
        break;
      }
      if (e.error().scene_hash() == package_.scene.hash() || e.error().fatal())
        throw FarmFailure("server " + link.name + " cannot render the scene: " + e.error().message());
      log("server " + link.name + " reports: " + e.error().message());
      break;
    default:
      refuse(link.name, "unexpected " + bodyName(e) + " message");
  }
}

void Dispatcher::sendFileAnswer(const std::string& identity, wire::FileAnswer& answer) {
  if (answer.status() == wire::FileAnswer::REFUSED) {
    const std::string line =
        dropLog_.admit("refused to ship " + answer.path() + " to " + linkName(identity) + ": " + answer.reason());
    if (!line.empty()) log(line);
  }
  wire::Envelope e;
  *e.mutable_file_answer() = std::move(answer);
  send(identity, e);
}

void Dispatcher::handleHello(const std::string& identity, const wire::Hello& hello) {
  if (hello.name().empty() || hello.name().size() > 256 || hello.threads() == 0 || hello.threads() > kMaxServerThreads)
    return refuse("a peer", "hello with an impossible name or thread count");
  auto it = links_.find(identity);
  if (it != links_.end()) {
    // Hello again on a known connection: the server forgot what it held.
    if (frame_ && frame_->scheduler->lose(it->second.id) > 0) ++tallies_[it->second.name].record.timesLost;
    links_.erase(it);
  }
  Link link{nextId_++, hello.name(), Clock::now(), int(hello.threads())};
  auto& tally = tallies_[hello.name()];
  if (tally.record.name.empty()) {
    tally.record.name = hello.name();
    tally.first = hello.counters();
  }
  tally.record.threads = int(hello.threads());
  tally.last = hello.counters();
  // What the server has received on this connection counts as sent: the
  // credit it reports from now on is measured from there (a second hello
  // on the connection would otherwise claim more than was ever sent, and
  // takeCounters() would never take its credit again).
  link.requestsSent = link.requestsReceived = hello.credit().requests_received();
  link.setFreeSlots(hello.credit().free_slots());
  links_.emplace(identity, link);
  tally.record.bytesReceived += hello.ByteSizeLong();
  log("server " + hello.name() + " joined (" + std::to_string(hello.threads()) + " threads, " +
      std::to_string(links_.size()) + " connected)");
  wire::Envelope welcome;
  welcome.mutable_welcome();
  send(identity, welcome);
}

void Dispatcher::takeCounters(Link& link, const wire::Credit& credit, const wire::ServerCounters& counters) {
  // Credit only grows stale, never goes backwards within a connection.
  if (credit.requests_received() <= link.requestsSent && credit.requests_received() >= link.requestsReceived) {
    link.requestsReceived = credit.requests_received();
    link.setFreeSlots(credit.free_slots());
  }
  auto& tally = tallies_[link.name];
  if (counters.cpu_seconds() >= tally.last.cpu_seconds()) tally.last = counters;
}

void Dispatcher::handleTile(Link& link, const wire::Tile& wireTile) {
  auto& tally = tallies_[link.name].record;
  auto bar = [&](bool duplicate) {
    const int frame = package_.frames[wireTile.frame()].frameNumber;
    timeline_.bucket(link.name, frame, int(wireTile.bucket()), int(wireTile.thread()), wireTile.render_start_seconds(),
                     wireTile.render_start_seconds() + wireTile.render_seconds(), duplicate);
  };
  std::optional<FarmTimeline::Busy> busy(std::in_place, timeline_, "check");
  if (wireTile.scene_hash() != package_.scene.hash())
    return refuse(link.name, "tile for another scene (" + wireTile.scene_hash() + ")");
  if (!frame_ || wireTile.frame() != frame_->plan->index) {
    if (wireTile.frame() < (frame_ ? frame_->plan->index : uint32_t(package_.frames.size()))) {
      ++tally.duplicateTiles;  // a late answer for a frame already written
      return bar(true);
    }
    return refuse(link.name, "tile for frame index " + std::to_string(wireTile.frame()) + ", not being rendered");
  }
  std::string error;
  std::optional<Tile> tile = tileFromWire(wireTile, &error);
  if (!tile) return refuse(link.name, error);
  const BucketLayout& layout = frame_->context->layout;
  const int b = tile->bucket;
  if (b >= layout.count() || !(tile->rect == layout.tileRect(b)) || !(tile->bucketRect == layout.bucketRect(b)) ||
      tile->depth.empty() == frame_->context->wantDepth)
    return refuse(link.name, "tile " + std::to_string(b) + " with an impossible rectangle or channels");
  if (frame_->scheduler->isDone(b)) {
    ++tally.duplicateTiles;
    return bar(true);
  }
  if (!frame_->scheduler->isHeldBy(b, link.id))
    return refuse(link.name, "tile " + std::to_string(b) + " it was not asked for");
  bar(false);
  busy.emplace(timeline_, "journal");
  journal_->append(package_.scene.hash(), frame_->plan->index, wireTile);
  busy.emplace(timeline_, "assemble");
  frame_->film->add(std::move(*tile));
  cancelDuplicates(b, link.id);
  frame_->scheduler->finish(b);
  frame_->finished.push_back(uint32_t(b));
  ++tally.buckets;
}

void Dispatcher::handleBucketFailure(Link& link, const wire::Error& error) {
  if (!frame_ || error.frame() != frame_->plan->index) return;  // a frame already written or failed
  if (error.bucket() >= uint32_t(frame_->context->layout.count()))
    return refuse(link.name, "error for bucket " + std::to_string(error.bucket()) + ", not in the frame");
  const int b = int(error.bucket());
  if (frame_->scheduler->isDone(b)) return;
  if (!frame_->scheduler->isHeldBy(b, link.id))
    return refuse(link.name, "error for bucket " + std::to_string(b) + " it was not asked for");
  std::vector<std::string>& messages = frame_->bucketFailures[b];
  messages.push_back("server " + link.name + ": " + error.message());
  const size_t failures = frame_->scheduler->fail(b, link.id);
  size_t untried = 0;
  for (const auto& [identity, other] : links_) untried += !frame_->scheduler->hasFailedOn(b, other.id);
  if (failures >= kMaxBucketFailures || untried == 0) {
    std::string why = "bucket " + std::to_string(b) + " failed on " + std::to_string(failures) + " server(s):";
    for (const std::string& m : messages) why += "\n  " + m;
    throw FrameFailure(why);
  }
  log("server " + link.name + " could not render bucket " + std::to_string(b) + " (" + error.message() +
      "); it goes to another server");
}

// The other servers asked for `bucket` need not render it any more.
void Dispatcher::cancelDuplicates(int bucket, BucketScheduler::ServerId answered) {
  const auto& holders = frame_->scheduler->holders(bucket);
  if (holders.size() < 2) return;
  for (auto& [identity, link] : links_) {
    if (link.id == answered || !holders.count(link.id)) continue;
    wire::Envelope e;
    auto* cancel = e.mutable_cancel();
    cancel->set_scene_hash(package_.scene.hash());
    cancel->set_frame(frame_->plan->index);
    cancel->set_bucket(uint32_t(bucket));
    send(identity, e);
  }
}

void Dispatcher::dropDeadServers() {
  for (auto it = links_.begin(); it != links_.end();) {
    if (secondsSince(it->second.lastHeard) <= options_.heartbeatTimeout) {
      ++it;
      continue;
    }
    log("server " + it->second.name + " missed its heartbeats for " + std::to_string(options_.heartbeatTimeout) +
        " s; its buckets go to the others");
    ++tallies_[it->second.name].record.timesLost;
    if (frame_) frame_->scheduler->lose(it->second.id);
    it = links_.erase(it);
  }
}

void Dispatcher::handOutBuckets() {
  if (!frame_) return;
  std::vector<std::pair<const std::string*, Link*>> asking;
  std::vector<BucketScheduler::Ask> asks;
  for (auto& [identity, link] : links_)
    if (link.credit() > 0) {
      asking.push_back({&identity, &link});
      asks.push_back({link.id, link.credit(), link.threads});
    }
  const auto given = frame_->scheduler->handOut(asks);
  for (size_t i = 0; i < asking.size(); ++i) {
    if (given[i].empty()) continue;
    wire::Envelope e;
    auto* request = e.mutable_bucket_request();
    for (int b : given[i]) request->add_buckets(uint32_t(b));
    size_t& told = frame_->finishedTold[asking[i].second->id];
    request->mutable_finished()->Add(frame_->finished.begin() + ptrdiff_t(told), frame_->finished.end());
    told = frame_->finished.size();
    request->set_scene_hash(package_.scene.hash());
    request->set_frame(frame_->plan->index);
    asking[i].second->requestsSent += uint64_t(given[i].size());
    send(*asking[i].first, e);
  }
}

void Dispatcher::waitForServers(size_t wanted, const std::string& why) {
  if (links_.size() >= wanted) return;
  log(why + ": waiting up to " + std::to_string(int(options_.serverTimeout)) + " s for " + std::to_string(wanted) +
      " server(s) (" + std::to_string(links_.size()) + " connected)");
  const auto start = Clock::now();
  while (links_.size() < wanted) {
    if (secondsSince(start) > options_.serverTimeout)
      throw FarmFailure("no render servers after " + std::to_string(int(options_.serverTimeout)) +
                        " s (--server-timeout); giving up");
    pump(100);
  }
}

void Dispatcher::renderFrame(const FramePlan& plan, bool last) {
  ActiveFrame f;
  f.plan = &plan;
  f.context = std::make_unique<FrameLayout>(plan.options);
  const Camera& camera = f.context->camera;
  const int buckets = f.context->layout.count();
  // The images are written while tiles arrive: rows go out as they
  // complete, encoded on a thread of their own. Not for a small frame: its
  // encoding takes less than the thread's start and its own memory arena
  // (150 page faults for an empty 64x64 frame).
  constexpr int64_t kSmallFramePixels = 256 * 256;
  const PixelRect crop = camera.cropRect();
  const bool small = int64_t(crop.width()) * int64_t(crop.height()) <= kSmallFramePixels;
  f.displays = std::make_unique<DisplayStreams>(
      plan.options, plan.frameNumber, options_.output, camera.xResolution(), camera.yResolution(), crop, sink_,
      small ? DisplayStreams::Writer::Caller : DisplayStreams::Writer::OwnThread);
  f.displays->observe([this](DisplayStreams::Event event, Clock::time_point s, Clock::time_point e) {
    timeline_.busy(timelineKind(event), s, e);
  });
  f.film = std::make_unique<Film>(camera.xResolution(), camera.yResolution(), f.context->layout, f.context->wantDepth,
                                  plan.options.exposureGain, plan.options.exposureGamma, *f.displays);
  f.film->setImager(plan.options.imager, &sink_);
  // Tiles journaled by a killed run of this dispatcher.
  std::vector<bool> done(size_t(buckets), false);
  int resumed = 0;
  for (const wire::Tile& t : journaled_[plan.index]) {
    std::string error;
    auto tile = tileFromWire(t, &error);
    const int b = tile ? tile->bucket : -1;
    if (!tile || b >= buckets || done[size_t(b)] || !(tile->rect == f.context->layout.tileRect(b))) continue;
    if (f.film->add(std::move(*tile))) {
      done[size_t(b)] = true;
      f.finished.push_back(uint32_t(b));
      ++resumed;
    }
  }
  journaled_.erase(plan.index);
  if (resumed)
    log("resumed " + std::to_string(resumed) + " of " + std::to_string(buckets) + " buckets from " + journalPath_);
  f.scheduler = std::make_unique<BucketScheduler>(
      f.context->layout.columns(), f.context->layout.rows(), done,
      double(f.context->layout.bucketWidth()) / double(f.context->layout.bucketHeight()));
  // The journal of a killed run is appended to: what was resumed is in it.
  if (!journal_) journal_ = std::make_unique<TileJournal>(journalPath_, options_.syncImages);
  frame_ = std::move(f);
  for (auto& [identity, answer] : files_.startFrame(package_.scene.hash(), plan.index, plan.textureDirectories))
    sendFileAnswer(identity, answer);

  const auto start = Clock::now();
  if (options_.progress) bar_ = std::make_unique<ProgressBar>("frame " + std::to_string(plan.frameNumber));
  std::optional<Clock::time_point> alone;
  handOutBuckets();  // before the first wait: a short frame does not wait a poll timeout to start
  while (!frame_->scheduler->complete()) {
    if (links_.empty()) {
      if (!alone) {
        alone = Clock::now();
        log("no render servers connected; waiting up to " + std::to_string(int(options_.serverTimeout)) +
            " s for servers to come back (the journal " + journalPath_ + " keeps the finished tiles)");
      } else if (secondsSince(*alone) > options_.serverTimeout) {
        throw FarmFailure("no render servers for " + std::to_string(int(options_.serverTimeout)) +
                          " s (--server-timeout); giving up. Run again with --resume to continue the frame.");
      }
    } else {
      alone.reset();
    }
    pump(20);
    if (bar_)
      bar_->update(buckets - frame_->scheduler->remaining(), buckets,
                   "| " + std::to_string(links_.size()) + " servers");
  }
  if (bar_) {
    bar_->update(buckets, buckets, "| " + std::to_string(links_.size()) + " servers");
    bar_->finish();
    bar_.reset();
  }
  FrameRecord record{plan.frameNumber, 0, buckets, {}};
  {
    // The writer finishes the last rows (and the files are renamed into place).
    FarmTimeline::Busy busy(timeline_, "wait for writer");
    record.images = frame_->displays->commit();
  }
  if (!last) journal_->frameWritten(package_.scene.hash(), plan.index, record.images);
  const BucketLayout& layout = frame_->context->layout;
  timeline_.frame(plan.frameNumber, layout.columns(), layout.rows(), start, Clock::now());
  frame_.reset();
  record.wallSeconds = secondsSince(start);
  if (!options_.quiet)
    std::cerr << "reyes-dispatch: frame " << plan.frameNumber << " rendered in " << record.wallSeconds << " s on "
              << links_.size() << " servers\n";
  frames_.push_back(std::move(record));
}

// --resume: a frame the killed run wrote, whose images are all still there
// at the sizes it wrote, is not rendered again.
bool Dispatcher::alreadyWritten(const FramePlan& plan) {
  auto it = written_.find(plan.index);
  if (it == written_.end()) return false;
  const wire::JournalRecord& record = it->second;
  for (int k = 0; k < record.images_size(); ++k) {
    std::error_code ec;
    const uintmax_t size = std::filesystem::file_size(record.images(k), ec);
    if (ec || (k < record.image_sizes_size() && size != record.image_sizes(k))) return false;
  }
  if (!journal_) journal_ = std::make_unique<TileJournal>(journalPath_, options_.syncImages);
  journal_->rememberWritten(record);
  log("frame " + std::to_string(plan.frameNumber) + " was written by the killed run; not rendered again");
  return true;
}

FarmStats Dispatcher::stats(double wall) const {
  FarmStats s;
  s.input = options_.input;
  s.wallSeconds = wall;
  s.dispatcherCpuSeconds = processCpuSeconds();
  s.frames = frames_;
  s.timeline = timeline_.record();
  for (const auto& [name, tally] : tallies_) {
    ServerRecord r = tally.record;
    r.cpuSeconds = tally.last.cpu_seconds() - tally.first.cpu_seconds();
    r.wallSeconds = tally.last.wall_seconds() - tally.first.wall_seconds();
    r.loadSortSeconds = tally.last.load_sort_seconds() - tally.first.load_sort_seconds();
    r.gridsDiced = tally.last.grids_diced() - tally.first.grids_diced();
    r.micropolygons = tally.last.micropolygons() - tally.first.micropolygons();
    r.involuntarySwitches = tally.last.involuntary_switches() - tally.first.involuntary_switches();
    r.bucketsRendered = tally.last.buckets() - tally.first.buckets();
    s.servers.push_back(r);
  }
  return s;
}

int Dispatcher::run() {
  int code = 0;
  try {
    // Local servers connect first, while this process reads the scene.
    bindSockets();
    // Images are flushed to the disk only on --sync: the journal keeps each
    // written image's size, and --resume re-renders a frame whose image a
    // power cut left short.
    setImageSync(options_.syncImages);
    // The image is encoded on the cores local servers leave free.
    const int cores = usableCores();
    setImageEncodeThreads(cores - options_.localServers * std::max(1, options_.serverThreads));
    if (localServers_) localServers_->connect(localEndpoint_);
    {
      FarmTimeline::Busy busy(timeline_, "parse");
      ParseLimits limits;
      limits.maxArrayBytes = options_.maxArrayBytes;
      package_ = packageScene(options_.input, sink_, limits, options_.curveKeysDir);
    }
    if (options_.resume) {
      for (auto& record : readJournal(journalPath_)) {
        if (record.scene_hash() != package_.scene.hash()) continue;
        if (record.frame_written())
          written_[record.frame()] = record;
        else
          journaled_[record.frame()].push_back(std::move(*record.mutable_tile()));
      }
    } else {
      std::remove(journalPath_.c_str());
    }
    if (!package_.frames.empty()) waitForServers(size_t(std::max(1, options_.minServers)), "starting");
    for (const FramePlan& plan : package_.frames) {
      files_.endFrame();  // questions for this frame wait until it starts
      try {
        // Textures and shadow maps the RIB makes before this frame (from
        // the images of the frames before it), shipped with the scene.
        if (std::any_of(package_.textures.begin(), package_.textures.end(),
                        [&](const TexturePlan& t) { return t.beforeFrame == plan.index; })) {
          FarmTimeline::Busy busy(timeline_, "make textures");
          makePlannedTextures(package_, plan.index, /*keepUpToDate=*/options_.resume);
          sceneBytes_.clear();  // the scene sent from now on is the new one
        }
      } catch (const RibError& e) {
        sink_.report(e.diagnostic());
        code = 1;
      }
      if (alreadyWritten(plan)) continue;
      try {
        renderFrame(plan, &plan == &package_.frames.back());
      } catch (const RibError& e) {
        sink_.report(e.diagnostic());
        code = 1;
      } catch (const FarmFailure&) {
        throw;
      } catch (const zmq::error_t&) {
        throw;
      } catch (const std::exception& e) {
        // A frame that cannot be set up or written, as the reyes command reports it.
        if (bar_) bar_->finish();
        bar_.reset();
        frame_.reset();
        sink_.report({Severity::Severe, plan.worldEndLoc, "WorldEnd", e.what()});
        code = 1;
      }
    }
    if (!package_.readable) code = 1;
    // Every frame is written: the journal has done its job.
    if (code == 0) {
      journal_.reset();
      std::remove(journalPath_.c_str());
    }
  } catch (const FarmFailure& e) {
    if (bar_) bar_->finish();
    std::cerr << "reyes-dispatch: " << e.what() << std::endl;
    code = 1;
  } catch (const std::exception& e) {
    if (bar_) bar_->finish();
    std::cerr << "reyes-dispatch: " << e.what() << std::endl;
    code = 2;
  }
  sink_.reportHeldBack();
  if (!options_.statsPath.empty() && !writeFarmStats(options_.statsPath, stats(secondsSince(started_)))) {
    std::cerr << "reyes-dispatch: cannot write " << options_.statsPath << "\n";
    if (code == 0) code = 1;
  }
  return code;
}

}  // namespace

int runDispatch(const DispatchOptions& options) {
  // Forked first, while this process has one thread and no ZeroMQ socket;
  // stopped after the dispatcher has closed its sockets.
  std::unique_ptr<LocalServers> localServers;
  if (options.localServers > 0) {
    ServerOptions server;
    server.threads = std::max(1, options.serverThreads);
    server.maxArrayBytes = options.maxArrayBytes;
    server.curveKeysDir = options.curveKeysDir;
    server.quiet = true;  // their joins and scenes are the dispatcher's to report; errors still print
    try {
      localServers = std::make_unique<LocalServers>(options.localServers, server);
    } catch (const std::exception& e) {
      std::cerr << "reyes-dispatch: " << e.what() << std::endl;
      return 2;
    }
  }
  Dispatcher dispatcher(options, localServers.get());
  return dispatcher.run();
}

}  // namespace reyes::farm
