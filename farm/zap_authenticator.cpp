#include "farm/zap_authenticator.h"

#include <memory>
#include <vector>
#include <zmq.hpp>

namespace reyes::farm {

ZapAuthenticator::ZapAuthenticator(zmq::context_t& context, std::set<std::string> allowedZ85Keys, Log log)
    : allowed_(std::move(allowedZ85Keys)), log_(std::move(log)) {
  // Bind here, not on the thread, so the handler exists before any handshake.
  auto socket = std::make_shared<zmq::socket_t>(context, zmq::socket_type::rep);
  socket->set(zmq::sockopt::linger, 0);
  socket->bind("inproc://zeromq.zap.01");
  thread_ = std::thread([this, socket] { run(socket.get()); });
}

ZapAuthenticator::~ZapAuthenticator() {
  stop_ = true;
  thread_.join();
}

void ZapAuthenticator::run(void* raw) {
  auto& socket = *static_cast<zmq::socket_t*>(raw);
  while (!stop_) {
    zmq::pollitem_t item{socket.handle(), 0, ZMQ_POLLIN, 0};
    if (zmq::poll(&item, 1, std::chrono::milliseconds(100)) <= 0) continue;
    std::vector<zmq::message_t> request;
    do {
      zmq::message_t part;
      if (!socket.recv(part)) break;
      request.push_back(std::move(part));
    } while (socket.get(zmq::sockopt::rcvmore));
    // version, request id, domain, address, routing id, mechanism, credentials...
    std::string status = "400", text = "refused";
    std::string address = request.size() > 3 ? request[3].to_string() : "?";
    if (request.size() >= 7 && request[5].to_string() == "CURVE" && request[6].size() == 32) {
      char z85[41];
      zmq_z85_encode(z85, static_cast<const uint8_t*>(request[6].data()), 32);
      if (allowed_.count(z85)) {
        status = "200";
        text = "OK";
      } else {
        log_("refused a connection from " + address + ": CURVE public key " + z85 + " is not listed");
      }
    } else {
      log_("refused a connection from " + address + ": not a CURVE handshake");
    }
    const std::string requestId = request.size() > 1 ? request[1].to_string() : "";
    socket.send(zmq::buffer(std::string("1.0")), zmq::send_flags::sndmore);
    socket.send(zmq::buffer(requestId), zmq::send_flags::sndmore);
    socket.send(zmq::buffer(status), zmq::send_flags::sndmore);
    socket.send(zmq::buffer(text), zmq::send_flags::sndmore);
    socket.send(zmq::buffer(std::string()), zmq::send_flags::sndmore);
    socket.send(zmq::buffer(std::string()), zmq::send_flags::none);
  }
}

}  // namespace reyes::farm
