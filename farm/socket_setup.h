#pragma once
// Socket options both farm programs set: message size limit, no lingering,
// quick reconnects and, with --curve-keys, CURVE encryption.
#include <cstdint>

#include "farm/curve_keys.h"

namespace zmq {
class socket_t;
}

namespace reyes::farm {

// Options common to every farm socket; oversized messages are dropped by
// libzmq (it closes that connection) before they are buffered.
void setCommonOptions(zmq::socket_t& socket, int64_t maxMessageBytes);
// The dispatcher: CURVE server; the ZAP handler decides who gets in.
void setCurveServer(zmq::socket_t& socket, const DispatcherKeys& keys);
// A render server: CURVE client that only talks to the dispatcher's key.
void setCurveClient(zmq::socket_t& socket, const ServerKeys& keys);

}  // namespace reyes::farm
