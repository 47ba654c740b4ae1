#include "farm/endpoint_policy.h"

#include <arpa/inet.h>

namespace reyes::farm {

namespace {

bool startsWith(const std::string& s, const char* prefix) { return s.rfind(prefix, 0) == 0; }

// The host of "tcp://HOST:PORT" (a connect endpoint may name a source first:
// "tcp://SRC;HOST:PORT"); brackets of an IPv6 address removed.
std::string tcpHost(const std::string& endpoint) {
  std::string rest = endpoint.substr(6);
  if (const size_t semicolon = rest.rfind(';'); semicolon != std::string::npos) rest = rest.substr(semicolon + 1);
  const size_t colon = rest.rfind(':');
  std::string host = colon == std::string::npos ? rest : rest.substr(0, colon);
  if (host.size() >= 2 && host.front() == '[' && host.back() == ']') host = host.substr(1, host.size() - 2);
  return host;
}

}  // namespace

bool isLoopbackEndpoint(const std::string& endpoint) {
  if (startsWith(endpoint, "ipc://") || startsWith(endpoint, "inproc://")) return true;
  if (!startsWith(endpoint, "tcp://")) return false;
  const std::string host = tcpHost(endpoint);
  if (host == "localhost" || host == "lo") return true;
  in_addr v4{};
  if (inet_pton(AF_INET, host.c_str(), &v4) == 1) return (ntohl(v4.s_addr) >> 24) == 127;
  in6_addr v6{};
  if (inet_pton(AF_INET6, host.c_str(), &v6) == 1) return IN6_IS_ADDR_LOOPBACK(&v6);
  return false;
}

std::string endpointRefusal(const std::string& program, const std::string& option, const std::string& endpoint,
                            bool haveCurveKeys, bool insecure) {
  if (haveCurveKeys || insecure || isLoopbackEndpoint(endpoint)) return {};
  return program + ": refusing " + option + " " + endpoint +
         " without --curve-keys: other machines can reach it, and scenes and tiles would cross the network "
         "unencrypted and unauthenticated. Give --curve-keys DIR (see reyes-keygen), use a loopback address "
         "(tcp://127.0.0.1:PORT), or pass --insecure on a network you trust.";
}

}  // namespace reyes::farm
