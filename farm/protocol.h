#pragma once
// Framing of the farm's messages: one protobuf Envelope per ZeroMQ message,
// stamped with the protocol version. Decoding refuses what is oversized,
// unparsable, of another version or without a body, with a reason to log.
#include <cstddef>
#include <string>

#include "farm.pb.h"

namespace reyes::farm {

namespace wire = reyes::farm::v1;

// Bump when a peer of the previous version could misread a message.
// Version 2 batches bucket requests and tiles.
constexpr uint32_t kProtocolVersion = 2;

// Largest message each side accepts (also ZMQ_MAXMSGSIZE on its socket).
constexpr int64_t kMaxDispatcherMessageBytes = int64_t(64) << 20;  // tiles, hellos
constexpr int64_t kMaxServerMessageBytes = int64_t(1) << 30;       // scenes

// Bucket requests a server holds at once, per render thread: one batch
// rendering while the last is answered. The dispatcher never grants more,
// whatever free slots a server claims. A server's threads are batch work
// (server/batch_scheduling.h): its thread that sends a batch waits for the
// core while the render thread works through what is queued (and gets it
// at once when the queue runs dry). At 16 (batches of 8 buckets of about
// 1 ms) render threads ran out of work: on 2 cores, interleaved rounds of 2 servers took 12-15%
// less wall time at 32, on the heavy frame at half size and on the sphere
// frame, and the same at 8 servers; 64 gave no more.
constexpr uint32_t kBucketSlotsPerThread = 32;
// Threads a hello may claim.
constexpr uint32_t kMaxServerThreads = 4096;

struct Decoded {
  bool ok = false;
  bool versionMismatch = false;  // parsed, but another protocol version
  wire::Envelope envelope;
  std::string error;  // why it was refused
};

// Serializes `envelope` with `version` (the current one unless a test says otherwise).
std::string encode(wire::Envelope& envelope, uint32_t version = kProtocolVersion);
// `expectedVersion` is the one this process speaks (tests may pretend another).
Decoded decode(const void* data, size_t size, size_t maxBytes, uint32_t expectedVersion = kProtocolVersion);

// "tile", "hello", ...: the body's name for logs.
std::string bodyName(const wire::Envelope& envelope);

}  // namespace reyes::farm
