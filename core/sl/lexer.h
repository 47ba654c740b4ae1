#pragma once
// Tokens of preprocessed Shading Language source. The preprocessor's line
// markers (`#line 12 "file.sl"`) are read here, so every token knows the file,
// line and column it came from, through #include.
#include <memory>
#include <string>
#include <vector>

#include "core/util/fileloc.h"

namespace reyes::sl {

enum class Tok { End, Ident, Number, String, Punct };

struct Token {
  Tok kind = Tok::End;
  std::string text;   // identifier, punctuation, or the string's contents
  double number = 0;  // Tok::Number
  FileLoc loc;
};

// Throws SlError on a malformed token (an unterminated string, a stray byte).
std::vector<Token> lexSl(const std::string& preprocessed, const std::string& fileName);

}  // namespace reyes::sl
