#include "farm/socket_setup.h"

#include <zmq.hpp>

namespace reyes::farm {

void setCommonOptions(zmq::socket_t& socket, int64_t maxMessageBytes) {
  socket.set(zmq::sockopt::linger, 0);
  socket.set(zmq::sockopt::maxmsgsize, maxMessageBytes);
  // A server retries at once after losing its dispatcher (the next frame's
  // dispatcher binds within a few milliseconds), then backs off, doubling
  // the wait to once a second. ZeroMQ adds up to one interval at random to
  // each wait: at 10 ms a farm of short frames waited 10-20 ms a frame.
  socket.set(zmq::sockopt::reconnect_ivl, 1);
  socket.set(zmq::sockopt::reconnect_ivl_max, 1000);
  socket.set(zmq::sockopt::sndhwm, 10000);
  socket.set(zmq::sockopt::rcvhwm, 10000);
}

void setCurveServer(zmq::socket_t& socket, const DispatcherKeys& keys) {
  socket.set(zmq::sockopt::zap_domain, "reyes-farm");
  socket.set(zmq::sockopt::curve_server, 1);
  socket.set(zmq::sockopt::curve_secretkey, keys.own.secretKey);
}

void setCurveClient(zmq::socket_t& socket, const ServerKeys& keys) {
  socket.set(zmq::sockopt::curve_serverkey, keys.dispatcherPublicKey);
  socket.set(zmq::sockopt::curve_publickey, keys.own.publicKey);
  socket.set(zmq::sockopt::curve_secretkey, keys.own.secretKey);
}

}  // namespace reyes::farm
