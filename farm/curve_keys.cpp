#include "farm/curve_keys.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>
#include <zmq.h>

#include <cerrno>
#include <cstring>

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

// Written to a temporary name and renamed. A secret's file is created with
// mode 0600 (O_EXCL: never an older file's mode), so no moment exists when
// another user could read it.
void writeText(const fs::path& path, const std::string& text, bool secret) {
  const fs::path tmp = path.string() + ".tmp";
  unlink(tmp.c_str());
  const int fd = open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, secret ? 0600 : 0644);
  if (fd < 0) throw std::runtime_error("cannot create " + tmp.string() + ": " + std::strerror(errno));
  const std::string line = text + "\n";
  const bool written = write(fd, line.data(), line.size()) == ssize_t(line.size()) && fsync(fd) == 0;
  close(fd);
  if (!written) {
    unlink(tmp.c_str());
    throw std::runtime_error("cannot write " + tmp.string());
  }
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
