#pragma once
// A ZeroMQ ZAP handler (RFC 27) on its own thread: accepts a CURVE client
// only if its public key is in the allowed set, and logs every refusal.
// Create it before binding the socket it guards, in the same context.
#include <atomic>
#include <functional>
#include <set>
#include <string>
#include <thread>

namespace zmq {
class context_t;
}

namespace reyes::farm {

class ZapAuthenticator {
 public:
  using Log = std::function<void(const std::string&)>;
  ZapAuthenticator(zmq::context_t& context, std::set<std::string> allowedZ85Keys, Log log);
  ~ZapAuthenticator();
  ZapAuthenticator(const ZapAuthenticator&) = delete;
  ZapAuthenticator& operator=(const ZapAuthenticator&) = delete;

 private:
  void run(void* socket);

  std::set<std::string> allowed_;
  Log log_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

}  // namespace reyes::farm
