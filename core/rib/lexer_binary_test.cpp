// Binary RIB (RISpec 3.2 Appendix C) in the lexer: each encoding against the
// value the specification gives it, mixing with ASCII, and malformed streams
// refused with their byte offset.
#include <gtest/gtest.h>

#include <vector>

#include "core/rib/binary_rib_test_util.h"
#include "core/rib/lexer.h"
#include "core/rib/memory_filesystem.h"
#include "core/rib/parser.h"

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

std::string bytes(std::initializer_list<int> values) {
  std::string s;
  for (int v : values) s += char(v);
  return s;
}

double number(std::string_view text) {
  auto t = lexAll(text);
  EXPECT_EQ(t.size(), 2u);
  EXPECT_EQ(t[0].kind, Token::Kind::Number) << t[0].text;
  EXPECT_EQ(t[0].problem, "");
  return t[0].number;
}

std::string error(std::string_view text) {
  auto t = lexAll(text);
  EXPECT_EQ(t.back().kind, Token::Kind::Error);
  return t.back().loc.toString() + ": " + t.back().text;
}

TEST(BinaryRib, IntegersAreSignedBigEndian) {
  EXPECT_EQ(number(bytes({0200, 0x05})), 5);
  EXPECT_EQ(number(bytes({0200, 0xff})), -1);
  EXPECT_EQ(number(bytes({0201, 0x01, 0x00})), 256);
  EXPECT_EQ(number(bytes({0202, 0x80, 0x00, 0x00})), -8388608);
  EXPECT_EQ(number(bytes({0203, 0x7f, 0xff, 0xff, 0xff})), 2147483647);
}

TEST(BinaryRib, FixedPointHasDBytesAfterThePoint) {
  EXPECT_EQ(number(bytes({0205, 0x01, 0x80})), 1.5);               // b.b
  EXPECT_EQ(number(bytes({0204, 0x40})), 0.25);                    // .b
  EXPECT_EQ(number(bytes({0211, 0x01, 0x40})), 1.25 / 256);        // ._b: d = 2, 2 bytes
  EXPECT_EQ(number(bytes({0207, 0xff, 0xff, 0xfe, 0x80})), -1.5);  // bbb.b
  EXPECT_EQ(number(bytes({0217, 0x01, 0x80, 0x00, 0x00})), 1.5);   // b.bbb
}

TEST(BinaryRib, FloatsAndDoubles) {
  EXPECT_EQ(number(bytes({0244, 0x3f, 0xc0, 0x00, 0x00})), 1.5);
  EXPECT_EQ(number(bytes({0245, 0x40, 0x09, 0x21, 0xfb, 0x54, 0x44, 0x2d, 0x18})), 3.141592653589793);
  auto t = lexAll(bytes({0244, 0x7f, 0x80, 0x00, 0x00}));
  EXPECT_EQ(t[0].kind, Token::Kind::Number);
  EXPECT_NE(t[0].problem, "") << "infinity is a value the request refuses";
}

TEST(BinaryRib, StringsShortAndLong) {
  auto t = lexAll(bytes({0223}) + "abc" + bytes({0240, 20}) + "twenty bytes of text" + bytes({0220}));
  ASSERT_EQ(t.size(), 4u);
  EXPECT_EQ(t[0].kind, Token::Kind::String);
  EXPECT_EQ(t[0].text, "abc");
  EXPECT_EQ(t[1].text, "twenty bytes of text");
  EXPECT_EQ(t[2].kind, Token::Kind::String);
  EXPECT_EQ(t[2].text, "");
  // Newlines inside binary strings are bytes, not lines.
  t = lexAll(bytes({0222, '\n', '\n'}) + " Sphere");
  EXPECT_EQ(t[1].loc.line, 1);
}

TEST(BinaryRib, FloatArraysReadAsArrays) {
  auto t = lexAll(bytes({0310, 2, 0x3f, 0x80, 0, 0, 0xc0, 0, 0, 0}) + "]");
  ASSERT_EQ(t.size(), 6u);
  EXPECT_EQ(t[0].kind, Token::Kind::ArrayBegin);
  EXPECT_EQ(t[1].number, 1.0);
  EXPECT_EQ(t[2].number, -2.0);
  EXPECT_EQ(t[3].kind, Token::Kind::ArrayEnd);
  EXPECT_EQ(t[4].kind, Token::Kind::ArrayEnd) << "the ASCII ']' after it is a token of its own";
  t = lexAll(bytes({0311, 0, 0}));
  ASSERT_EQ(t.size(), 3u);
  EXPECT_EQ(t[0].kind, Token::Kind::ArrayBegin);
  EXPECT_EQ(t[1].kind, Token::Kind::ArrayEnd);
}

TEST(BinaryRib, DefinedRequestsAndStrings) {
  auto t = lexAll(bytes({0314, 7, 0226}) + "Sphere" + bytes({0246, 7, 0315, 0, 0223}) + "abc" +
                  bytes({0317, 0, 0316, 1, 2}) + " \"ascii\"" + bytes({0320, 1, 2}) + "Sphere" + bytes({0246, 7}));
  ASSERT_EQ(t.size(), 6u);
  EXPECT_EQ(t[0].kind, Token::Kind::Identifier);
  EXPECT_EQ(t[0].text, "Sphere");
  EXPECT_EQ(t[1].kind, Token::Kind::String);
  EXPECT_EQ(t[1].text, "abc");
  EXPECT_EQ(t[2].text, "ascii");
  EXPECT_EQ(t[3].kind, Token::Kind::Identifier) << "an ASCII name right after a binary token";
  EXPECT_EQ(t[4].text, "Sphere");
}

TEST(BinaryRib, MixedWithAsciiInOneRequest) {
  auto t = lexAll("Sphere 1" + bytes({0200, 0xff}) + "1 [2" + bytes({0244, 0x40, 0x40, 0, 0}) + "]");
  ASSERT_EQ(t.size(), 9u);
  EXPECT_EQ(t[0].text, "Sphere");
  EXPECT_EQ(t[1].number, 1);
  EXPECT_EQ(t[2].number, -1);
  EXPECT_EQ(t[3].number, 1);
  EXPECT_EQ(t[5].number, 2);
  EXPECT_EQ(t[6].number, 3);
  EXPECT_EQ(t[7].kind, Token::Kind::ArrayEnd);
}

TEST(BinaryRib, MalformedStreamsNameTheByteOffset) {
  EXPECT_EQ(error("WorldBegin " + bytes({0201, 1})),
            "t.rib:1:12: binary RIB: truncated integer: needs 2 bytes, 1 remain (at byte 12)");
  EXPECT_EQ(error(bytes({0244, 1, 2})), "t.rib:1:1: binary RIB: truncated float: needs 4 bytes, 2 remain (at byte 1)");
  EXPECT_EQ(error(bytes({0225}) + "ab"),
            "t.rib:1:1: binary RIB: truncated string: needs 5 bytes, 2 remain (at byte 1)");
  EXPECT_EQ(error(bytes({0243, 0x7f, 0xff, 0xff, 0xff}) + "x"),
            "t.rib:1:1: binary RIB: truncated string: needs 2147483647 bytes, 1 remain (at byte 5)");
  EXPECT_EQ(
      error("X " + bytes({0313, 0x10, 0, 0, 0, 1, 2, 3, 4})),
      "t.rib:1:3: binary RIB: truncated float array: 268435456 floats need 1073741824 bytes, 4 remain (at byte 2)");
  EXPECT_EQ(error(bytes({0246, 9})),
            "t.rib:1:1: binary RIB: request code 9 is used before it is defined (0314) (at byte 0)");
  EXPECT_EQ(error(bytes({0317, 3})), "t.rib:1:1: binary RIB: string 3 is used before it is defined (0315) (at byte 0)");
  EXPECT_EQ(error(bytes({'\n', 0250})), "t.rib:2:1: binary RIB: reserved byte 0xa8 (at byte 1)");
  EXPECT_EQ(error(bytes({0377})), "t.rib:1:1: binary RIB: reserved byte 0xff (at byte 0)");
  EXPECT_EQ(
      error(bytes({0314, 1, 0200, 1})),
      "t.rib:1:1: binary RIB: request definition without its string (0x80 where the string should be) (at byte 2)");
  EXPECT_EQ(error(bytes({0314, 1, 0223}) + "a b"),
            "t.rib:1:1: binary RIB: request definition names no request: \"a b\" (at byte 0)");
  EXPECT_EQ(error(bytes({0315})),
            "t.rib:1:1: binary RIB: truncated string definition: needs 1 byte, 0 remain (at byte 1)");
}

TEST(BinaryRib, DefinedStringsAreBoundedInAll) {
  std::string text;
  for (int token = 0; token < 3; ++token) text += bytes({0315, token, 0224}) + "abcd";
  Lexer lexer(text, std::make_shared<const std::string>("t.rib"), nullptr, 10);
  Token t = lexer.next();
  EXPECT_EQ(t.kind, Token::Kind::Error);
  EXPECT_EQ(t.text, "binary RIB: defined strings take more than 10 bytes (at byte 14)");
}

class Recorder : public RequestHandler {
 public:
  void handle(Request& r) override { requests.push_back(r); }
  std::vector<Request> requests;
};

TEST(BinaryRib, ParsesToTheSameRequestsAsAscii) {
  test::BinaryRibWriter w;
  w.request("WorldBegin").request("Color").floats({1, 0.5, 0.25});
  w.request("Sphere").number(1).number(-1).number(0.75).number(360);
  w.request("Sphere").number(1e-3).doubleNumber(-0.1).number(100000).number(-300.5);
  w.request("Surface").string("plastic").string("Kd").number(0.5).string("Kd").number(1);
  w.request("Polygon").string("P").floats({0, 0, 0, 1, 0, 0, 1, 1, 0});
  w.request("Declare").string("names").string("uniform string");
  w.request("Attribute").string("user").string("uniform string names").strings({"a", "b"});
  w.request("ShadingInterpolation").string("a string of twenty-five b");
  w.request("WorldEnd");
  auto parse = [](const std::string& text) {
    Recorder r;
    DiagnosticSink sink;
    MemoryFileSystem files;
    EXPECT_TRUE(parseRibString(text, "t.rib", r, sink, files));
    EXPECT_EQ(sink.errorCount(), 0);
    return r.requests;
  };
  auto ascii = parse(w.ascii()), binary = parse(w.binary());
  ASSERT_EQ(ascii.size(), 10u);
  ASSERT_EQ(binary.size(), ascii.size());
  for (size_t i = 0; i < ascii.size(); ++i) {
    EXPECT_EQ(binary[i].name, ascii[i].name);
    ASSERT_EQ(binary[i].values.size(), ascii[i].values.size()) << ascii[i].name;
    for (size_t v = 0; v < ascii[i].values.size(); ++v) {
      const Value &a = ascii[i].values[v], &b = binary[i].values[v];
      EXPECT_EQ(b.kind, a.kind);
      EXPECT_EQ(b.string, a.string);
      EXPECT_EQ(b.strings, a.strings);
      // Floats arrays are 32-bit: the ASCII text of a float array holds doubles.
      if (a.kind == Value::Kind::Number && i != 3) {
        EXPECT_EQ(b.number, a.number) << ascii[i].name << " " << v;
      }
      ASSERT_EQ(b.numbers.size(), a.numbers.size());
      for (size_t k = 0; k < a.numbers.size(); ++k) EXPECT_EQ(b.numbers[k], float(a.numbers[k]));
    }
  }
  EXPECT_EQ(binary[3].values[0].number, float(1e-3));
  EXPECT_EQ(binary[3].values[1].number, -0.1);
}

TEST(BinaryRib, ParserReportsBinaryErrorsWithTheByteOffset) {
  Recorder r;
  DiagnosticSink sink;
  MemoryFileSystem files;
  EXPECT_FALSE(parseRibString("WorldBegin\n" + bytes({0246, 4}), "t.rib", r, sink, files));
  ASSERT_EQ(sink.all().size(), 1u);
  EXPECT_EQ(sink.all()[0].format(),
            "t.rib:2:1: error: binary RIB: request code 4 is used before it is defined (0314) (at byte 11)");
}

}  // namespace
}  // namespace reyes
