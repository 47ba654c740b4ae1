#pragma once
// RIB tokenizer: ASCII (comments, strings with C escapes, arrays, numbers
// and request names) and the binary encoding of RISpec 3.2 Appendix C
// (lexer_binary.cpp), mixed freely in one stream.
#include <array>
#include <cstddef>
#include <memory>
#include <string>
#include <string_view>
#include <unordered_map>

#include "core/rib/token.h"

namespace reyes {

class Lexer {
 public:
  // `text` must outlive the lexer. `file` names it in every FileLoc;
  // `includedFrom` is the ReadArchive location that brought it in, if any.
  Lexer(std::string_view text, std::shared_ptr<const std::string> file,
        std::shared_ptr<const FileLoc> includedFrom = nullptr, size_t maxStringBytes = size_t(64) << 20);

  // The next token; Kind::End at the end of the text (and forever after), or
  // Kind::Error when the text cannot be tokenized further.
  Token next();
  // The same, written over `t`: a parser reading into one Token keeps its
  // strings' buffers and file names instead of building a Token per token.
  void next(Token& t);
  // Bytes from here to the next `c` (or to the end of the text).
  size_t bytesBefore(char c) const;
  // After an ArrayBegin: at most how many values the array can hold (a
  // binary array says; an ASCII one's text up to its ']' holds at most one
  // number per two bytes).
  size_t arrayCapacityHint() const;

 private:
  FileLoc locHere() const;
  // Sets `loc` to here; its file names are only assigned when they differ.
  void setLocHere(FileLoc& loc) const;
  bool atEnd() const { return pos_ >= text_.size(); }
  char peek(size_t ahead = 0) const { return pos_ + ahead < text_.size() ? text_[pos_ + ahead] : '\0'; }
  void advance();  // one byte, counting lines
  void skipSpaceAndComments();
  Token error(FileLoc loc, std::string message);
  void fail(Token& t, FileLoc loc, std::string message) { t = error(std::move(loc), std::move(message)); }
  // Each fills in `t`, whose loc is already set (an Error token when the text is malformed).
  void lexString(Token& t);
  void lexNumber(Token& t);
  void lexIdentifier(Token& t);

  // Binary RIB (lexer_binary.cpp). lexBinary reads one encoded token at a
  // byte >= 0x80; it returns false after a definition, which yields no token.
  bool lexBinary(Token& t);
  void nextInBinaryArray(Token& t);
  // Reads `bytes` bytes as a big-endian unsigned integer; false if truncated.
  bool readUnsigned(Token& t, size_t bytes, const char* what, uint64_t& value);
  bool readBinaryString(Token& t, size_t length);
  // The string operand of a definition: ASCII, binary or a defined string.
  bool readDefinitionString(Token& t, const char* what);
  void failBinary(Token& t, size_t at, const std::string& message);
  void setNumber(Token& t, double value, const char* what);

  // Binary RIB state: defined requests and strings, and the floats left in
  // the binary array being read.
  std::array<std::string, 256> encodedRequests_;
  std::unordered_map<uint32_t, std::string> encodedStrings_;
  size_t encodedStringBytes_ = 0;
  bool inBinaryArray_ = false;
  size_t binaryArrayLeft_ = 0;

  std::string_view text_;
  std::shared_ptr<const std::string> file_;
  std::shared_ptr<const FileLoc> includedFrom_;
  size_t maxStringBytes_;
  size_t pos_ = 0;
  int line_ = 1;
  size_t lineStart_ = 0;
  bool failed_ = false;
};

}  // namespace reyes
