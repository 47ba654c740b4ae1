#include "core/sl/lexer.h"

#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <map>

#include "core/sl/error.h"

namespace reyes::sl {

namespace {

class Lexer {
 public:
  Lexer(const std::string& src, const std::string& fileName) : src_(src), given_(fileName) {
    std::error_code ec;
    absolute_ = std::filesystem::absolute(fileName, ec).lexically_normal().string();
    setFile(fileName);
  }

  std::vector<Token> run() {
    std::vector<Token> out;
    while (true) {
      skipSpaceAndDirectives();
      if (pos_ >= src_.size()) break;
      out.push_back(next());
    }
    Token end;
    end.loc = here();
    out.push_back(end);
    return out;
  }

 private:
  const std::string& src_;
  std::string given_, absolute_;
  size_t pos_ = 0;
  int line_ = 1, column_ = 1;
  bool atLineStart_ = true;
  std::shared_ptr<const std::string> file_;
  std::map<std::string, std::shared_ptr<const std::string>> files_;

  // The preprocessor names the main file by its absolute path; messages name
  // it as it was given.
  void setFile(std::string name) {
    if (name == absolute_) name = given_;
    auto& f = files_[name];
    if (!f) f = std::make_shared<const std::string>(name);
    file_ = f;
  }
  FileLoc here() const {
    FileLoc l;
    l.file = file_;
    l.line = line_;
    l.column = column_;
    return l;
  }
  char peek(size_t k = 0) const { return pos_ + k < src_.size() ? src_[pos_ + k] : '\0'; }
  void advance() {
    if (src_[pos_] == '\n') {
      ++line_;
      column_ = 1;
      atLineStart_ = true;
    } else {
      ++column_;
      if (!std::isspace((unsigned char)src_[pos_])) atLineStart_ = false;
    }
    ++pos_;
  }

  // `#line N "file"` or `# N "file"` from the preprocessor; other directives
  // (#pragma) are skipped.
  void directive() {
    size_t end = src_.find('\n', pos_);
    if (end == std::string::npos) end = src_.size();
    std::string text = src_.substr(pos_ + 1, end - pos_ - 1);
    size_t i = 0;
    while (i < text.size() && std::isspace((unsigned char)text[i])) ++i;
    if (text.compare(i, 4, "line") == 0) i += 4;
    while (i < text.size() && std::isspace((unsigned char)text[i])) ++i;
    int newLine = -1;
    if (i < text.size() && std::isdigit((unsigned char)text[i])) {
      newLine = std::atoi(text.c_str() + i);
      while (i < text.size() && std::isdigit((unsigned char)text[i])) ++i;
      size_t q = text.find('"', i);
      if (q != std::string::npos) {
        size_t q2 = text.find('"', q + 1);
        if (q2 != std::string::npos) setFile(text.substr(q + 1, q2 - q - 1));
      }
    }
    pos_ = end;
    if (pos_ < src_.size()) ++pos_;  // the newline
    if (newLine >= 0) {
      line_ = newLine;
    } else {
      ++line_;
    }
    column_ = 1;
    atLineStart_ = true;
  }

  void skipSpaceAndDirectives() {
    while (pos_ < src_.size()) {
      char c = peek();
      if (c == '#' && atLineStart_) {
        directive();
      } else if (std::isspace((unsigned char)c)) {
        advance();
      } else if (c == '/' && peek(1) == '/') {
        while (pos_ < src_.size() && peek() != '\n') advance();
      } else if (c == '/' && peek(1) == '*') {
        FileLoc start = here();
        advance();
        advance();
        while (pos_ < src_.size() && !(peek() == '*' && peek(1) == '/')) advance();
        if (pos_ >= src_.size()) throw SlError(start, "unterminated comment");
        advance();
        advance();
      } else {
        break;
      }
    }
  }

  Token next() {
    Token t;
    t.loc = here();
    char c = peek();
    if (std::isalpha((unsigned char)c) || c == '_') {
      t.kind = Tok::Ident;
      while (std::isalnum((unsigned char)peek()) || peek() == '_') {
        t.text += peek();
        advance();
      }
      return t;
    }
    if (std::isdigit((unsigned char)c) || (c == '.' && std::isdigit((unsigned char)peek(1)))) {
      t.kind = Tok::Number;
      const char* begin = src_.c_str() + pos_;
      char* endp = nullptr;
      t.number = std::strtod(begin, &endp);
      size_t len = size_t(endp - begin);
      for (size_t k = 0; k < len; ++k) advance();
      // C-style suffixes (1.0f) are accepted.
      if (peek() == 'f' || peek() == 'F') advance();
      t.text = std::string(begin, len);
      return t;
    }
    if (c == '"') {
      t.kind = Tok::String;
      advance();
      while (true) {
        if (pos_ >= src_.size() || peek() == '\n') throw SlError(t.loc, "unterminated string");
        char d = peek();
        if (d == '"') {
          advance();
          break;
        }
        if (d == '\\') {
          advance();
          char e = peek();
          switch (e) {
            case 'n': t.text += '\n'; break;
            case 't': t.text += '\t'; break;
            case '\\': t.text += '\\'; break;
            case '"': t.text += '"'; break;
            default: t.text += '\\'; t.text += e; break;
          }
          if (pos_ < src_.size()) advance();
          continue;
        }
        t.text += d;
        advance();
      }
      return t;
    }
    static const char* two[] = {"==", "!=", "<=", ">=", "&&", "||", "+=", "-=", "*=", "/=", "++", "--"};
    for (const char* p : two)
      if (c == p[0] && peek(1) == p[1]) {
        t.kind = Tok::Punct;
        t.text = p;
        advance();
        advance();
        return t;
      }
    static const std::string one = "+-*/^.<>=!?:;,(){}[]";
    if (one.find(c) != std::string::npos) {
      t.kind = Tok::Punct;
      t.text = std::string(1, c);
      advance();
      return t;
    }
    std::string shown = std::isprint((unsigned char)c) ? std::string(1, c) : "\\x" + std::to_string((unsigned char)c);
    throw SlError(t.loc, "unexpected character '" + shown + "'");
  }
};

}  // namespace

std::vector<Token> lexSl(const std::string& preprocessed, const std::string& fileName) {
  return Lexer(preprocessed, fileName).run();
}

}  // namespace reyes::sl
