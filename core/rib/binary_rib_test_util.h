#pragma once
// For tests: writes RIB in the binary encoding of RISpec 3.2 Appendix C,
// written from the specification's table independently of the lexer, and
// the same requests as ASCII, so a test can render both.
#include <bit>
#include <cmath>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace reyes::test {

class BinaryRibWriter {
 public:
  // A request: encoded (0246) after its first use defines it (0314).
  BinaryRibWriter& request(const std::string& name) {
    ascii_ += "\n" + name;
    auto it = requestCodes_.find(name);
    if (it == requestCodes_.end()) {
      it = requestCodes_.emplace(name, int(requestCodes_.size())).first;
      binary_ += char(0314);
      binary_ += char(it->second);
      anyString(name);
    }
    binary_ += char(0246);
    binary_ += char(it->second);
    return *this;
  }
  // A number, as the shortest exact encoding: integer, fixed point or float.
  BinaryRibWriter& number(double value) {
    ascii_ += ' ';  // (not " " + ...: GCC 12 warns falsely about that, -Wrestrict)
    ascii_ += asciiNumber(value);
    for (int fraction = 0; fraction <= 2; ++fraction) {
      const double scaled = std::ldexp(value, 8 * fraction);
      if (scaled != std::floor(scaled)) continue;
      for (int bytes = std::max(1, fraction); bytes <= 4; ++bytes) {
        const double limit = std::ldexp(1.0, 8 * bytes - 1);
        if (scaled >= -limit && scaled < limit) {
          binary_ += char(0200 + 4 * fraction + (bytes - 1));
          bigEndian(uint64_t(int64_t(scaled)), bytes);
          return *this;
        }
      }
    }
    binary_ += char(0244);
    bigEndian(std::bit_cast<uint32_t>(float(value)), 4);
    return *this;
  }
  // A number as a 64-bit IEEE double (0245).
  BinaryRibWriter& doubleNumber(double value) {
    ascii_ += ' ';  // (not " " + ...: GCC 12 warns falsely about that, -Wrestrict)
    ascii_ += asciiNumber(value);
    binary_ += char(0245);
    bigEndian(std::bit_cast<uint64_t>(value), 8);
    return *this;
  }
  // A string: defined once (0315) and referred to (0317) when it repeats.
  BinaryRibWriter& string(const std::string& s) {
    ascii_ += " \"" + s + "\"";
    auto it = stringTokens_.find(s);
    if (it != stringTokens_.end()) {
      binary_ += char(0317);
      binary_ += char(it->second);
      return *this;
    }
    if (stringTokens_.size() < 256) {
      const int token = int(stringTokens_.size());
      stringTokens_.emplace(s, token);
      binary_ += char(0315);
      binary_ += char(token);
      anyString(s);
      binary_ += char(0317);
      binary_ += char(token);
    } else {
      anyString(s);
    }
    return *this;
  }
  // A float array (0310 + l).
  BinaryRibWriter& floats(const std::vector<double>& values) {
    ascii_ += " [";
    for (double v : values) {
      ascii_ += ' ';
      ascii_ += asciiNumber(v);
    }
    ascii_ += " ]";
    const size_t n = values.size();
    const int lengthBytes = n < 256 ? 1 : n < 65536 ? 2 : 4;
    binary_ += char(0310 + lengthBytes - 1);
    bigEndian(n, lengthBytes);
    for (double v : values) bigEndian(std::bit_cast<uint32_t>(float(v)), 4);
    return *this;
  }
  // A string array: ASCII inside the binary stream, as the spec allows.
  BinaryRibWriter& strings(const std::vector<std::string>& values) {
    std::string text = " [";
    for (const std::string& s : values) text += " \"" + s + "\"";
    text += " ]";
    ascii_ += text;
    binary_ += text;
    return *this;
  }

  const std::string& ascii() const { return ascii_; }
  const std::string& binary() const { return binary_; }

 private:
  static std::string asciiNumber(double v) {
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, "%.17g", v);
    return buffer;
  }
  void bigEndian(uint64_t value, int bytes) {
    for (int i = bytes - 1; i >= 0; --i) binary_ += char((value >> (8 * i)) & 0xff);
  }
  void shortString(const std::string& s) {
    binary_ += char(0220 + s.size());
    binary_ += s;
  }
  void anyString(const std::string& s) {
    if (s.size() < 16) return shortString(s);
    const int lengthBytes = s.size() < 256 ? 1 : s.size() < 65536 ? 2 : 4;
    binary_ += char(0240 + lengthBytes - 1);
    bigEndian(s.size(), lengthBytes);
    binary_ += s;
  }

  std::string ascii_, binary_;
  std::map<std::string, int> requestCodes_, stringTokens_;
};

}  // namespace reyes::test
