#include "core/rib/lexer.h"

#include <gtest/gtest.h>

#include <vector>

namespace reyes {
namespace {

std::vector<Token> lexAll(std::string_view text) {
  Lexer lexer(text, std::make_shared<const std::string>("t.rib"));
  std::vector<Token> tokens;
  while (true) {
    tokens.push_back(lexer.next());
    if (tokens.back().kind == Token::Kind::End || tokens.back().kind == Token::Kind::Error) return tokens;
  }
}

Token single(std::string_view text) {
  auto tokens = lexAll(text);
  EXPECT_GE(tokens.size(), 1u);
  return tokens.front();
}

TEST(Lexer, RequestNamesNumbersStringsAndArrays) {
  auto t = lexAll("Sphere 1 -1 \"a\" [2 3]");
  ASSERT_EQ(t.size(), 9u);
  EXPECT_EQ(t[0].kind, Token::Kind::Identifier);
  EXPECT_EQ(t[0].text, "Sphere");
  EXPECT_EQ(t[1].kind, Token::Kind::Number);
  EXPECT_EQ(t[1].number, 1);
  EXPECT_EQ(t[2].number, -1);
  EXPECT_EQ(t[3].kind, Token::Kind::String);
  EXPECT_EQ(t[3].text, "a");
  EXPECT_EQ(t[4].kind, Token::Kind::ArrayBegin);
  EXPECT_EQ(t[5].number, 2);
  EXPECT_EQ(t[6].number, 3);
  EXPECT_EQ(t[7].kind, Token::Kind::ArrayEnd);
  EXPECT_EQ(t[8].kind, Token::Kind::End);
}

TEST(Lexer, EveryTokenKnowsItsLineAndColumn) {
  auto t = lexAll("Format 1 2\n  \tSphere [1\n 2]\n");
  ASSERT_EQ(t.size(), 9u);
  EXPECT_EQ(t[0].loc.toString(), "t.rib:1:1");
  EXPECT_EQ(t[1].loc.toString(), "t.rib:1:8");
  EXPECT_EQ(t[2].loc.toString(), "t.rib:1:10");
  EXPECT_EQ(t[3].loc.toString(), "t.rib:2:4");  // a tab is one column
  EXPECT_EQ(t[4].loc.toString(), "t.rib:2:11");
  EXPECT_EQ(t[5].loc.toString(), "t.rib:2:12");
  EXPECT_EQ(t[6].loc.toString(), "t.rib:3:2");
  EXPECT_EQ(t[7].loc.toString(), "t.rib:3:3");
  EXPECT_EQ(t[8].loc.toString(), "t.rib:4:1");
}

TEST(Lexer, NumberForms) {
  struct Case {
    const char* text;
    double value;
  } cases[] = {{"0", 0},       {"42", 42},         {"-7", -7},       {"+3", 3},     {".5", 0.5},
               {"-.5", -0.5},  {"5.", 5},          {"1e-3", 1e-3},   {"1.E5", 1e5}, {"2.5e+2", 250},
               {"-1E2", -100}, {"1e-400", 0},      {"0.000e999", 0}, {"007", 7},    {"3.14159", 3.14159}};
  for (const Case& c : cases) {
    Token t = single(c.text);
    EXPECT_EQ(t.kind, Token::Kind::Number) << c.text;
    EXPECT_TRUE(t.problem.empty()) << c.text << ": " << t.problem;
    EXPECT_DOUBLE_EQ(t.number, c.value) << c.text;
  }
}

TEST(Lexer, NonFiniteNumbersAreFlaggedAtTheirToken) {
  for (const char* text : {"1e999", "-1e400", "nan", "NaN", "inf", "-inf", "Infinity"}) {
    auto t = lexAll(std::string("  ") + text);
    if (std::string(text) == "-inf") {  // '-' must start a number
      EXPECT_EQ(t[0].kind, Token::Kind::Error) << text;
      continue;
    }
    EXPECT_EQ(t[0].kind, Token::Kind::Number) << text;
    EXPECT_FALSE(t[0].problem.empty()) << text;
    EXPECT_EQ(t[0].loc.toString(), "t.rib:1:3") << text;
  }
}

TEST(Lexer, MalformedNumbersAreSyntaxErrors) {
  for (const char* text : {"1.2.3", "1e", "1e+", "12abc", "-", "+", ".", "--1"}) {
    auto t = lexAll(text);
    EXPECT_EQ(t.back().kind, Token::Kind::Error) << text;
  }
}

TEST(Lexer, StringEscapes) {
  EXPECT_EQ(single(R"("a\nb")").text, "a\nb");
  EXPECT_EQ(single(R"("\t\r\b\f")").text, "\t\r\b\f");
  EXPECT_EQ(single(R"("back\\slash")").text, "back\\slash");
  EXPECT_EQ(single(R"("say \"hi\"")").text, "say \"hi\"");
  EXPECT_EQ(single(R"("\101\102C")").text, "ABC");
  EXPECT_EQ(single(R"("\0")").text, std::string(1, '\0'));
  EXPECT_EQ(single(R"("\1234")").text, "S4");  // at most three octal digits
  EXPECT_EQ(single("\"line\\\ncontinued\"").text, "linecontinued");
  EXPECT_EQ(single("\"line\\\r\ncontinued\"").text, "linecontinued");
  EXPECT_EQ(single(R"("\q")").text, "q");
  EXPECT_EQ(single(R"("# not a comment")").text, "# not a comment");
  EXPECT_EQ(single("\"\"").text, "");
}

TEST(Lexer, StringsMaySpanLinesAndLinesKeepCounting) {
  auto t = lexAll("\"a\nb\\\nc\" X");
  EXPECT_EQ(t[0].text, "a\nbc");
  EXPECT_EQ(t[1].text, "X");
  EXPECT_EQ(t[1].loc.toString(), "t.rib:3:4");
}

TEST(Lexer, CommentsRunToTheEndOfTheLine) {
  auto t = lexAll("##RenderMan RIB-Structure 1.0\n# comment \"unterminated\nSphere # [\n1");
  ASSERT_EQ(t.size(), 3u);
  EXPECT_EQ(t[0].text, "Sphere");
  EXPECT_EQ(t[0].loc.toString(), "t.rib:3:1");
  EXPECT_EQ(t[1].number, 1);
  EXPECT_EQ(t[1].loc.toString(), "t.rib:4:1");
}

TEST(Lexer, UnterminatedStringIsReportedAtItsQuote) {
  auto t = lexAll("Display \"x.tif\" \"file\n\n");
  EXPECT_EQ(t.back().kind, Token::Kind::Error);
  EXPECT_EQ(t.back().loc.toString(), "t.rib:1:17");
  EXPECT_NE(t.back().text.find("unterminated string"), std::string::npos);
}

TEST(Lexer, UnexpectedCharacters) {
  auto t = lexAll("Sphere 1 {");
  EXPECT_EQ(t.back().kind, Token::Kind::Error);
  EXPECT_EQ(t.back().loc.toString(), "t.rib:1:10");
  EXPECT_EQ(t.back().text, "unexpected character '{'");
}

TEST(Lexer, TruncatedBinaryRibIsAnError) {
  auto t = lexAll("WorldBegin\n\x81\x02");
  EXPECT_EQ(t.back().kind, Token::Kind::Error);
  EXPECT_EQ(t.back().loc.toString(), "t.rib:2:1");
  EXPECT_NE(t.back().text.find("binary RIB: truncated integer"), std::string::npos);
}

TEST(Lexer, AfterAnErrorOnlyErrors) {
  Lexer lexer("{ Sphere", std::make_shared<const std::string>("t.rib"));
  EXPECT_EQ(lexer.next().kind, Token::Kind::Error);
  EXPECT_EQ(lexer.next().kind, Token::Kind::Error);
}

TEST(Lexer, OverlongStringsAreFlaggedNotStored) {
  Lexer lexer("\"abcdefghij\" X", std::make_shared<const std::string>("t.rib"), nullptr, 4);
  Token t = lexer.next();
  EXPECT_EQ(t.kind, Token::Kind::String);
  EXPECT_EQ(t.text.size(), 4u);
  EXPECT_FALSE(t.problem.empty());
  EXPECT_EQ(lexer.next().text, "X");
}

TEST(Lexer, ByteOrderMarkIsSkipped) {
  auto t = lexAll("\xEF\xBB\xBFWorldBegin");
  EXPECT_EQ(t[0].text, "WorldBegin");
  EXPECT_EQ(t[0].loc.column, 1);
}

TEST(Lexer, TokensCarryTheIncludeChain) {
  auto from = std::make_shared<const FileLoc>(FileLoc{std::make_shared<const std::string>("main.rib"), 3, 1, nullptr});
  Lexer lexer("Sphere", std::make_shared<const std::string>("a.rib"), from);
  Token t = lexer.next();
  ASSERT_TRUE(t.loc.includedFrom);
  EXPECT_EQ(t.loc.includedFrom->toString(), "main.rib:3:1");
}

}  // namespace
}  // namespace reyes
