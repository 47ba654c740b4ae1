#pragma once
// CURVE key files for the farm. A key is 40 characters of Z85 text on one line.
//
// Layout of a --curve-keys DIR:
//   dispatcher.key, dispatcher.key_secret   the dispatcher's pair (secret on the dispatcher only)
//   servers/*.key                           public keys of the servers the dispatcher accepts
//   server.key, server.key_secret           a server's own pair (on that server)
// A server needs dispatcher.key, server.key and server.key_secret; the
// dispatcher needs dispatcher.key, dispatcher.key_secret and servers/.
// `reyes-keygen DIR NAME` writes DIR/NAME.key and DIR/NAME.key_secret.
#include <set>
#include <string>

namespace reyes::farm {

struct CurveKeyPair {
  std::string publicKey;  // Z85
  std::string secretKey;  // Z85
};

struct DispatcherKeys {
  CurveKeyPair own;
  std::set<std::string> allowedServers;  // Z85 public keys
};

struct ServerKeys {
  CurveKeyPair own;
  std::string dispatcherPublicKey;
};

// zmq_has("curve"): libzmq was built with CURVE support.
bool curveAvailable();
CurveKeyPair generateCurveKeyPair();
// Writes DIR/NAME.key and DIR/NAME.key_secret (mode 0600). Throws on failure.
void writeCurveKeyPair(const std::string& dir, const std::string& name, const CurveKeyPair& pair);
// Reads one key file; throws std::runtime_error naming the file when it is not a key.
std::string readCurveKey(const std::string& path);

DispatcherKeys loadDispatcherKeys(const std::string& dir);
ServerKeys loadServerKeys(const std::string& dir);

}  // namespace reyes::farm
