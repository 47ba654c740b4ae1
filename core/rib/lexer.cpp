#include "core/rib/lexer.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>

#include "core/rib/short_decimal.h"
#include "core/util/quote.h"

namespace reyes {

namespace {

bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v'; }
bool isDigit(char c) { return c >= '0' && c <= '9'; }
bool isIdentifierStart(char c) { return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || c == '_'; }
bool isIdentifierChar(char c) { return isIdentifierStart(c) || isDigit(c); }
// What may follow a number or a name without a space (a binary token too).
bool isDelimiter(char c) {
  return c == '\0' || isSpace(c) || c == '[' || c == ']' || c == '"' || c == '#' || static_cast<unsigned char>(c) >= 0x80;
}

bool equalsIgnoringCase(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i) {
    char x = a[i], y = b[i];
    if (x >= 'A' && x <= 'Z') x = char(x - 'A' + 'a');
    if (y >= 'A' && y <= 'Z') y = char(y - 'A' + 'a');
    if (x != y) return false;
  }
  return true;
}

// from_chars reports both overflow and total underflow as out of range. A
// value below the smallest double is harmless (it is zero); one above the
// largest is not. Decide by the decimal exponent of the leading digit.
bool underflowsToZero(std::string_view text) {
  long long leadingDigitPosition = 0;  // 1 for "1", 0 for "0.1", -2 for "0.001"
  bool seenNonZero = false, afterPoint = false;
  size_t i = 0;
  for (; i < text.size() && text[i] != 'e' && text[i] != 'E'; ++i) {
    char c = text[i];
    if (c == '.') {
      afterPoint = true;
    } else if (isDigit(c)) {
      if (!seenNonZero && c != '0') seenNonZero = true;
      if (seenNonZero && !afterPoint) ++leadingDigitPosition;
      if (!seenNonZero && afterPoint) --leadingDigitPosition;
    }
  }
  if (!seenNonZero) return true;
  long long exponent = 0;
  bool negative = false;
  if (i < text.size()) {
    ++i;
    if (i < text.size() && (text[i] == '+' || text[i] == '-')) negative = text[i++] == '-';
    for (; i < text.size() && isDigit(text[i]); ++i)
      if (exponent < 1000000000) exponent = exponent * 10 + (text[i] - '0');
  }
  if (negative) exponent = -exponent;
  return leadingDigitPosition + exponent <= 0;
}

std::string describeByte(char c) {
  auto u = static_cast<unsigned char>(c);
  char buffer[32];
  if (u >= 0x21 && u < 0x7f)
    std::snprintf(buffer, sizeof buffer, "'%c'", c);
  else
    std::snprintf(buffer, sizeof buffer, "byte 0x%02x", unsigned(u));
  return buffer;
}

}  // namespace

Lexer::Lexer(std::string_view text, std::shared_ptr<const std::string> file,
             std::shared_ptr<const FileLoc> includedFrom, size_t maxStringBytes)
    : text_(text), file_(std::move(file)), includedFrom_(std::move(includedFrom)), maxStringBytes_(maxStringBytes) {
  // A UTF-8 byte order mark written by some editors.
  if (text_.substr(0, 3) == "\xEF\xBB\xBF") pos_ = lineStart_ = 3;
}

FileLoc Lexer::locHere() const {
  FileLoc loc;
  loc.file = file_;
  loc.line = line_;
  loc.column = int(pos_ - lineStart_) + 1;
  loc.includedFrom = includedFrom_;
  return loc;
}

void Lexer::setLocHere(FileLoc& loc) const {
  // Assigning a shared_ptr costs an atomic increment and decrement even when
  // it points where it already did, as it does for nearly every token.
  if (loc.file != file_) loc.file = file_;
  if (loc.includedFrom != includedFrom_) loc.includedFrom = includedFrom_;
  loc.line = line_;
  loc.column = int(pos_ - lineStart_) + 1;
}

void Lexer::advance() {
  if (text_[pos_] == '\n') {
    ++line_;
    lineStart_ = pos_ + 1;
  }
  ++pos_;
}

void Lexer::skipSpaceAndComments() {
  while (!atEnd()) {
    char c = peek();
    if (isSpace(c)) {
      advance();
    } else if (c == '#') {  // also "##" structural comments
      while (!atEnd() && peek() != '\n') ++pos_;
    } else {
      return;
    }
  }
}

Token Lexer::error(FileLoc loc, std::string message) {
  failed_ = true;
  Token t;
  t.kind = Token::Kind::Error;
  t.loc = std::move(loc);
  t.text = std::move(message);
  return t;
}

Token Lexer::next() {
  Token t;
  next(t);
  return t;
}

void Lexer::next(Token& t) {
  t.number = 0;
  t.text.clear();
  t.problem.clear();
  if (inBinaryArray_ && !failed_) return nextInBinaryArray(t);
  char c;
  while (true) {
    if (!failed_) skipSpaceAndComments();
    setLocHere(t.loc);
    if (failed_) return fail(t, t.loc, "the text cannot be read past an earlier error");
    if (atEnd()) {
      t.kind = Token::Kind::End;
      return;
    }
    c = peek();
    if (static_cast<unsigned char>(c) < 0x80) break;
    if (lexBinary(t)) return;  // else a definition: read on
  }
  if (c == '"') return lexString(t);
  if (c == '[' || c == ']') {
    t.kind = c == '[' ? Token::Kind::ArrayBegin : Token::Kind::ArrayEnd;
    advance();
    return;
  }
  if (isDigit(c) || c == '.' || c == '+' || c == '-') return lexNumber(t);
  if (isIdentifierStart(c)) return lexIdentifier(t);
  fail(t, t.loc, "unexpected character " + describeByte(c));
}

size_t Lexer::bytesBefore(char c) const {
  const size_t at = text_.find(c, pos_);
  return (at == std::string_view::npos ? text_.size() : at) - std::min(pos_, text_.size());
}

size_t Lexer::arrayCapacityHint() const { return inBinaryArray_ ? binaryArrayLeft_ : bytesBefore(']') / 2 + 1; }

void Lexer::lexString(Token& t) {
  t.kind = Token::Kind::String;
  advance();  // opening quote
  std::string& out = t.text;
  auto append = [&](char c) {
    if (out.size() < maxStringBytes_)
      out.push_back(c);
    else if (t.problem.empty())
      t.problem = "string longer than " + std::to_string(maxStringBytes_) + " bytes";
  };
  while (true) {
    if (atEnd()) return fail(t, t.loc, "unterminated string (missing closing '\"')");
    char c = peek();
    if (c == '"') {
      advance();
      return;
    }
    if (c != '\\') {
      // The characters up to the next quote or backslash stand for themselves.
      // One plain loop finds them and counts lines (find_first_of costs a
      // memchr per character).
      size_t end = pos_;
      for (; end < text_.size() && text_[end] != '"' && text_[end] != '\\'; ++end)
        if (text_[end] == '\n') ++line_, lineStart_ = end + 1;
      std::string_view run = text_.substr(pos_, end - pos_);
      pos_ = end;
      size_t room = maxStringBytes_ - std::min(out.size(), maxStringBytes_);
      out.append(run.substr(0, room));
      if (run.size() > room) append(run[room]);  // reports the overflow
      continue;
    }
    advance();  // backslash
    if (atEnd()) return fail(t, t.loc, "unterminated string (missing closing '\"')");
    char e = peek();
    switch (e) {
      case 'n': append('\n'); advance(); break;
      case 't': append('\t'); advance(); break;
      case 'r': append('\r'); advance(); break;
      case 'b': append('\b'); advance(); break;
      case 'f': append('\f'); advance(); break;
      case '\n': advance(); break;  // line continuation
      case '\r':
        advance();
        if (!atEnd() && peek() == '\n') advance();
        break;
      default:
        if (e >= '0' && e <= '7') {
          int value = 0;
          for (int digits = 0; digits < 3 && !atEnd() && peek() >= '0' && peek() <= '7'; ++digits) {
            value = value * 8 + (peek() - '0');
            advance();
          }
          append(char(value & 0xff));
        } else {
          append(e);  // \\, \" and any other escaped character stand for themselves
          advance();
        }
    }
  }
}

void Lexer::lexNumber(Token& t) {
  t.kind = Token::Kind::Number;
  // Most numbers are short decimals: the same value for a fraction of the work.
  double value;
  size_t shortLength = readShortDecimal(text_.substr(pos_), value);
  if (shortLength && isDelimiter(peek(shortLength))) {
    t.number = value;
    pos_ += shortLength;
    return;
  }
  size_t start = pos_;
  if (peek() == '+' || peek() == '-') ++pos_;
  size_t mantissaDigits = 0;
  while (isDigit(peek())) ++pos_, ++mantissaDigits;
  if (peek() == '.') {
    ++pos_;
    while (isDigit(peek())) ++pos_, ++mantissaDigits;
  }
  if (mantissaDigits == 0) {
    pos_ = start;
    return fail(t, t.loc, "unexpected character " + describeByte(peek()));
  }
  if (peek() == 'e' || peek() == 'E') {
    size_t exponentStart = pos_;
    ++pos_;
    if (peek() == '+' || peek() == '-') ++pos_;
    if (!isDigit(peek())) {
      pos_ = exponentStart;
      return fail(t, t.loc, "malformed number: exponent without digits");
    }
    while (isDigit(peek())) ++pos_;
  }
  if (!isDelimiter(peek())) {
    std::string_view seen = text_.substr(start, pos_ - start + 1);
    return fail(t, t.loc, "malformed number " + quote(seen));
  }
  std::string_view digits = text_.substr(start, pos_ - start);
  std::string_view parsed = digits[0] == '+' ? digits.substr(1) : digits;
  auto [end, ec] = std::from_chars(parsed.data(), parsed.data() + parsed.size(), t.number);
  if (ec == std::errc::result_out_of_range) {
    if (underflowsToZero(parsed))
      t.number = 0.0;
    else
      t.problem = "number " + clipped(digits) + " is out of range (not finite)";
  } else if (ec != std::errc() || end != parsed.data() + parsed.size()) {
    return fail(t, t.loc, "malformed number " + quote(digits));
  }
  if (t.problem.empty() && !std::isfinite(t.number)) t.problem = "number " + clipped(digits) + " is not finite";
}

void Lexer::lexIdentifier(Token& t) {
  t.kind = Token::Kind::Identifier;
  size_t start = pos_;
  while (isIdentifierChar(peek())) ++pos_;
  if (!isDelimiter(peek())) {
    return fail(t, locHere(),
                "unexpected character " + describeByte(peek()) + " after " + quote(text_.substr(start, pos_ - start)));
  }
  t.text.assign(text_.substr(start, pos_ - start));
  // Some writers print non-finite floats as words; they are values, not requests.
  // string_view constants: their lengths are known without strlen on every identifier.
  static constexpr std::string_view kNonFiniteWords[] = {"nan", "inf", "infinity"};
  for (std::string_view word : kNonFiniteWords)
    if (equalsIgnoringCase(t.text, word)) {
      t.kind = Token::Kind::Number;
      t.problem = "number " + t.text + " is not finite";
      t.number = 0;
      break;
    }
}

}  // namespace reyes
