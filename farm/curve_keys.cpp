#include "farm/curve_keys.h"

#include <sys/stat.h>
#include <zmq.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace reyes::farm {

namespace fs = std::filesystem;

bool curveAvailable() { return zmq_has("curve") != 0; }

CurveKeyPair generateCurveKeyPair() {
  char publicKey[41], secretKey[41];
  if (zmq_curve_keypair(publicKey, secretKey) != 0)
    throw std::runtime_error(std::string("cannot make a CURVE key pair: ") + zmq_strerror(zmq_errno()));
  return {publicKey, secretKey};
}

namespace {

void writeText(const fs::path& path, const std::string& text, bool secret) {
  const fs::path tmp = path.string() + ".tmp";
  {
    std::ofstream out(tmp);
    if (!(out << text << "\n")) throw std::runtime_error("cannot write " + tmp.string());
  }
  if (secret) chmod(tmp.c_str(), 0600);
  fs::rename(tmp, path);
}

bool isZ85Key(const std::string& key) {
  uint8_t binary[32];
  return key.size() == 40 && zmq_z85_decode(binary, key.c_str()) != nullptr;
}

}  // namespace

void writeCurveKeyPair(const std::string& dir, const std::string& name, const CurveKeyPair& pair) {
  fs::create_directories(dir);
  writeText(fs::path(dir) / (name + ".key_secret"), pair.secretKey, true);
  writeText(fs::path(dir) / (name + ".key"), pair.publicKey, false);
}

std::string readCurveKey(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read CURVE key file " + path);
  std::string key;
  in >> key;
  if (!isZ85Key(key)) throw std::runtime_error(path + " is not a CURVE key (40 characters of Z85 expected)");
  return key;
}

DispatcherKeys loadDispatcherKeys(const std::string& dir) {
  DispatcherKeys keys;
  keys.own.publicKey = readCurveKey((fs::path(dir) / "dispatcher.key").string());
  keys.own.secretKey = readCurveKey((fs::path(dir) / "dispatcher.key_secret").string());
  const fs::path servers = fs::path(dir) / "servers";
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(servers, ec))
    if (entry.path().extension() == ".key") keys.allowedServers.insert(readCurveKey(entry.path().string()));
  if (keys.allowedServers.empty())
    throw std::runtime_error("no server public keys in " + servers.string() + " (put servers' NAME.key files there)");
  return keys;
}

ServerKeys loadServerKeys(const std::string& dir) {
  ServerKeys keys;
  keys.own.publicKey = readCurveKey((fs::path(dir) / "server.key").string());
  keys.own.secretKey = readCurveKey((fs::path(dir) / "server.key_secret").string());
  keys.dispatcherPublicKey = readCurveKey((fs::path(dir) / "dispatcher.key").string());
  return keys;
}

}  // namespace reyes::farm
