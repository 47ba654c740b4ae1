// The binary encoding of RIB (RISpec 3.2, Appendix C): every byte from 0200
// (0x80) up starts an encoded token. Numbers are big-endian; a 1-4 byte
// integer or fixed-point number is signed two's complement.
//
//   0200 + 4d + w  value (w+1 bytes), d of them after the binary point
//   0220 + w       string of w bytes (w < 16)
//   0240 + l       length (l+1 bytes), string of that length
//   0244 / 0245    IEEE float / double
//   0246 code      a request defined by 0314
//   0310 + l       length (l+1 bytes), that many IEEE floats: an array
//   0314 code str  defines request `code` as the request named `str`
//   0315 + w       token (w+1 bytes), string: defines a string
//   0317 + w       token (w+1 bytes): a defined string
//   others         reserved
// A truncated or undefined token is an Error naming its byte offset.
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>

#include "core/rib/lexer.h"
#include "core/util/quote.h"

namespace reyes {

namespace {

std::string hexByte(unsigned value) {
  char buffer[8];
  std::snprintf(buffer, sizeof buffer, "0x%02x", value & 0xffu);
  return buffer;
}

bool isRequestName(std::string_view name) {
  if (name.empty()) return false;
  for (size_t i = 0; i < name.size(); ++i) {
    const char c = name[i];
    const bool letter = (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || c == '_';
    if (!letter && !(i > 0 && c >= '0' && c <= '9')) return false;
  }
  return true;
}

}  // namespace

void Lexer::failBinary(Token& t, size_t at, const std::string& message) {
  fail(t, t.loc, "binary RIB: " + message + " (at byte " + std::to_string(at) + ")");
}

bool Lexer::readUnsigned(Token& t, size_t bytes, const char* what, uint64_t& value) {
  if (text_.size() - pos_ < bytes) {
    failBinary(t, pos_,
               std::string("truncated ") + what + ": needs " + std::to_string(bytes) + " byte" +
                   (bytes == 1 ? "" : "s") + ", " + std::to_string(text_.size() - pos_) + " remain");
    return false;
  }
  value = 0;
  for (size_t i = 0; i < bytes; ++i) value = (value << 8) | static_cast<unsigned char>(text_[pos_ + i]);
  pos_ += bytes;
  return true;
}

void Lexer::setNumber(Token& t, double value, const char* what) {
  t.kind = Token::Kind::Number;
  t.number = value;
  if (!std::isfinite(value)) {
    t.number = 0;
    t.problem = std::string("binary ") + what + " is not finite";
  }
}

bool Lexer::readBinaryString(Token& t, size_t length) {
  if (text_.size() - pos_ < length) {
    failBinary(t, pos_,
               "truncated string: needs " + std::to_string(length) + " bytes, " + std::to_string(text_.size() - pos_) +
                   " remain");
    return false;
  }
  t.kind = Token::Kind::String;
  // Bytes may be anything, newlines included: they do not count as lines.
  if (length > maxStringBytes_) {
    t.text.assign(text_.substr(pos_, maxStringBytes_));
    t.problem = "string longer than " + std::to_string(maxStringBytes_) + " bytes";
  } else {
    t.text.assign(text_.substr(pos_, length));
  }
  pos_ += length;
  return true;
}

bool Lexer::readDefinitionString(Token& t, const char* what) {
  skipSpaceAndComments();
  const size_t at = pos_;
  const auto c = static_cast<unsigned char>(peek());
  if (!atEnd() && c == '"') {
    lexString(t);
    return t.kind == Token::Kind::String;
  }
  if (!atEnd() && ((c >= 0220 && c <= 0243) || c == 0317 || c == 0320)) {
    lexBinary(t);
    if (t.kind == Token::Kind::Error) return false;
    if (t.problem.empty()) return true;
    failBinary(t, at, std::string(what) + ": " + t.problem);
    return false;
  }
  failBinary(t, at,
             std::string(what) + " without its string (" + (atEnd() ? "end of the text" : hexByte(c)) +
                 " where the string should be)");
  return false;
}

void Lexer::nextInBinaryArray(Token& t) {
  setLocHere(t.loc);
  if (binaryArrayLeft_ == 0) {
    inBinaryArray_ = false;
    t.kind = Token::Kind::ArrayEnd;
    return;
  }
  --binaryArrayLeft_;
  // Its length was checked against the bytes left when the array began.
  uint32_t bits = 0;
  for (int i = 0; i < 4; ++i) bits = (bits << 8) | static_cast<unsigned char>(text_[pos_ + i]);
  pos_ += 4;
  setNumber(t, std::bit_cast<float>(bits), "float");
}

bool Lexer::lexBinary(Token& t) {
  const size_t start = pos_;
  const unsigned code = static_cast<unsigned char>(text_[pos_++]);
  uint64_t value = 0;
  if (code <= 0217) {  // integer or fixed-point
    const size_t bytes = (code & 3u) + 1, fraction = (code >> 2) & 3u;
    if (!readUnsigned(t, bytes, fraction ? "fixed-point number" : "integer", value)) return true;
    // Sign-extend from `bytes` bytes.
    const int64_t signedValue = int64_t(value << (64 - 8 * bytes)) >> (64 - 8 * bytes);
    setNumber(t, std::ldexp(double(signedValue), -8 * int(fraction)), "number");
    return true;
  }
  if (code <= 0237) {
    readBinaryString(t, code - 0220);
    return true;
  }
  if (code <= 0243) {
    if (!readUnsigned(t, code - 0240 + 1, "string length", value)) return true;
    readBinaryString(t, size_t(value));
    return true;
  }
  if (code == 0244) {
    if (!readUnsigned(t, 4, "float", value)) return true;
    setNumber(t, std::bit_cast<float>(uint32_t(value)), "float");
    return true;
  }
  if (code == 0245) {
    if (!readUnsigned(t, 8, "double", value)) return true;
    setNumber(t, std::bit_cast<double>(value), "double");
    return true;
  }
  if (code == 0246) {
    if (!readUnsigned(t, 1, "encoded request", value)) return true;
    const std::string& name = encodedRequests_[value];
    if (name.empty()) {
      failBinary(t, start, "request code " + std::to_string(value) + " is used before it is defined (0314)");
      return true;
    }
    t.kind = Token::Kind::Identifier;
    t.text = name;
    return true;
  }
  if (code >= 0310 && code <= 0313) {
    if (!readUnsigned(t, code - 0310 + 1, "float array length", value)) return true;
    const size_t left = text_.size() - pos_;
    if (value > left / 4) {
      failBinary(t, start,
                 "truncated float array: " + std::to_string(value) + " floats need " + std::to_string(value * 4) +
                     " bytes, " + std::to_string(left) + " remain");
      return true;
    }
    t.kind = Token::Kind::ArrayBegin;
    inBinaryArray_ = true;
    binaryArrayLeft_ = size_t(value);
    return true;
  }
  if (code == 0314) {
    if (!readUnsigned(t, 1, "request definition", value)) return true;
    const unsigned requestCode = unsigned(value);
    if (!readDefinitionString(t, "request definition")) return true;
    if (!isRequestName(t.text)) {
      failBinary(t, start, "request definition names no request: " + quote(t.text));
      return true;
    }
    encodedRequests_[requestCode] = std::move(t.text);
    t.text.clear();
    return false;
  }
  if (code == 0315 || code == 0316) {
    if (!readUnsigned(t, code - 0315 + 1, "string definition", value)) return true;
    const auto token = uint32_t(value);
    if (!readDefinitionString(t, "string definition")) return true;
    // Bounded in all, or 65536 definitions of the longest string would be.
    auto [it, added] = encodedStrings_.try_emplace(token);
    encodedStringBytes_ = encodedStringBytes_ - it->second.size() + t.text.size();
    if (encodedStringBytes_ > maxStringBytes_) {
      failBinary(t, start, "defined strings take more than " + std::to_string(maxStringBytes_) + " bytes");
      return true;
    }
    it->second = std::move(t.text);
    t.text.clear();
    return false;
  }
  if (code == 0317 || code == 0320) {
    if (!readUnsigned(t, code - 0317 + 1, "defined string reference", value)) return true;
    auto it = encodedStrings_.find(uint32_t(value));
    if (it == encodedStrings_.end()) {
      failBinary(t, start, "string " + std::to_string(value) + " is used before it is defined (0315)");
      return true;
    }
    t.kind = Token::Kind::String;
    t.text = it->second;
    return true;
  }
  failBinary(t, start, "reserved byte " + hexByte(code));
  return true;
}

}  // namespace reyes
