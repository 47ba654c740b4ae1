#include "core/rib/parser.h"

#include <gtest/gtest.h>

#include "core/rib/memory_filesystem.h"

namespace reyes {
namespace {

class RecordingHandler : public RequestHandler {
 public:
  void handle(Request& r) override {
    if (r.name == "Fail") throw RibError(r.values.empty() ? r.loc : r.values[0].loc, "", "refused on purpose");
    if (r.name == "Crash") throw std::runtime_error("boom");
    requests.push_back(r);
  }
  void endOfInput(const FileLoc& where) override { end = where; }
  std::vector<Request> requests;
  FileLoc end;
};

struct Parsed {
  bool ok = false;
  std::vector<Request> requests;
  std::vector<Diagnostic> diagnostics;
  FileLoc end;
  // The first diagnostic as the user sees it.
  std::string first() const { return diagnostics.empty() ? "" : diagnostics.front().format(); }
};

Parsed parse(std::string_view text, const ParseLimits& limits = {}) {
  RecordingHandler handler;
  DiagnosticSink sink;
  MemoryFileSystem files;
  Parsed p;
  p.ok = parseRibString(text, "t.rib", handler, sink, files, limits);
  p.requests = handler.requests;
  p.diagnostics = sink.all();
  p.end = handler.end;
  return p;
}

TEST(Parser, RequestsEndAtTheNextName) {
  Parsed p = parse("Format 640 480 1\nDisplay \"a.tif\" \"file\" \"rgba\"\nWorldBegin WorldEnd");
  ASSERT_TRUE(p.ok);
  EXPECT_TRUE(p.diagnostics.empty());
  ASSERT_EQ(p.requests.size(), 4u);
  EXPECT_EQ(p.requests[0].name, "Format");
  ASSERT_EQ(p.requests[0].values.size(), 3u);
  EXPECT_EQ(p.requests[0].values[1].number, 480);
  EXPECT_EQ(p.requests[0].values[1].loc.toString(), "t.rib:1:12");
  EXPECT_EQ(p.requests[1].name, "Display");
  EXPECT_EQ(p.requests[1].loc.toString(), "t.rib:2:1");
  EXPECT_EQ(p.requests[1].values[2].string, "rgba");
  EXPECT_EQ(p.requests[2].name, "WorldBegin");
  EXPECT_TRUE(p.requests[2].values.empty());
  EXPECT_EQ(p.requests[3].loc.toString(), "t.rib:3:12");
}

TEST(Parser, ArraysOfNumbersAndStrings) {
  Parsed p = parse("Req [1 2 3] [\"a\" \"b\"] [] \"x\" 4");
  ASSERT_TRUE(p.ok);
  ASSERT_EQ(p.requests.size(), 1u);
  const auto& v = p.requests[0].values;
  ASSERT_EQ(v.size(), 5u);
  EXPECT_EQ(v[0].kind, Value::Kind::NumberArray);
  EXPECT_EQ(v[0].numbers, (std::vector<double>{1, 2, 3}));
  EXPECT_EQ(v[0].loc.toString(), "t.rib:1:5");
  EXPECT_EQ(v[1].kind, Value::Kind::StringArray);
  EXPECT_EQ(v[1].strings, (std::vector<std::string>{"a", "b"}));
  EXPECT_TRUE(v[2].isEmptyArray());
  EXPECT_TRUE(v[2].isStringy() && v[2].isNumeric());
  EXPECT_EQ(v[3].kind, Value::Kind::String);
  EXPECT_EQ(v[4].kind, Value::Kind::Number);
}

TEST(Parser, EndOfInputIsSignalledWithTheEndLocation) {
  Parsed p = parse("WorldBegin\nWorldEnd\n");
  ASSERT_TRUE(p.ok);
  EXPECT_EQ(p.end.toString(), "t.rib:3:1");
}

TEST(Parser, EmptyAndCommentOnlyTextsAreValid) {
  EXPECT_TRUE(parse("").ok);
  EXPECT_TRUE(parse("# nothing\n## here\n").ok);
}

TEST(Parser, HandlerErrorsAreReportedAndParsingContinues) {
  Parsed p = parse("Fail 1\nSphere 1 -1 1 360\nFail \"x\"\nWorldEnd");
  ASSERT_TRUE(p.ok);
  ASSERT_EQ(p.requests.size(), 2u);
  EXPECT_EQ(p.requests[0].name, "Sphere");
  EXPECT_EQ(p.requests[1].name, "WorldEnd");
  ASSERT_EQ(p.diagnostics.size(), 2u);
  // The request name is filled in when the thrower left it empty.
  EXPECT_EQ(p.diagnostics[0].format(), "t.rib:1:6: error: Fail: refused on purpose");
  EXPECT_EQ(p.diagnostics[1].format(), "t.rib:3:6: error: Fail: refused on purpose");
}

TEST(Parser, OtherExceptionsFromTheHandlerAreReportedToo) {
  Parsed p = parse("Crash\nWorldEnd");
  ASSERT_TRUE(p.ok);
  ASSERT_EQ(p.requests.size(), 1u);
  EXPECT_EQ(p.first(), "t.rib:1:1: error: Crash: internal error: boom");
}

TEST(Parser, NonFiniteNumbersRefuseTheirRequestOnly) {
  Parsed p = parse("Sphere 1 -1 1e999 360\nTranslate 0 [nan 1] 2\nWorldEnd");
  ASSERT_TRUE(p.ok);
  ASSERT_EQ(p.requests.size(), 1u);
  EXPECT_EQ(p.requests[0].name, "WorldEnd");
  ASSERT_EQ(p.diagnostics.size(), 2u);
  EXPECT_EQ(p.diagnostics[0].format(), "t.rib:1:13: error: Sphere: number 1e999 is out of range (not finite)");
  EXPECT_EQ(p.diagnostics[1].format(), "t.rib:2:14: error: Translate: number nan is not finite");
}

TEST(Parser, MixedArraysRefuseTheirRequestOnly) {
  Parsed p = parse("Color [1 \"red\" 0]\nWorldEnd");
  ASSERT_TRUE(p.ok);
  ASSERT_EQ(p.requests.size(), 1u);
  EXPECT_EQ(p.first(), "t.rib:1:10: error: Color: an array cannot mix numbers and strings");
}

struct SyntaxCase {
  const char* text;
  const char* diagnostic;
};

TEST(Parser, SyntaxErrorsStopTheParseWithTheirLocation) {
  SyntaxCase cases[] = {
      {"Sphere 1 -1 1 360 ]", "t.rib:1:19: error: ']' without a matching '['"},
      {"] Sphere", "t.rib:1:1: error: ']' without a matching '['"},
      {"1 2 Sphere", "t.rib:1:1: error: values before any request"},
      {"\"P\" [1] WorldBegin", "t.rib:1:1: error: values before any request"},
      {"Display \"a.tif\n", "t.rib:1:9: error: unterminated string (missing closing '\"')"},
      {"Polygon \"P\" [0 0 0\n1 1 1\nWorldEnd",
       "t.rib:1:13: error: unterminated array: '[' is not closed before \"WorldEnd\" at t.rib:3:1"},
      {"Polygon \"P\" [0 0 0", "t.rib:1:13: error: unterminated array: '[' is not closed at the end of the file"},
      {"Basis [1 [2]]", "t.rib:1:10: error: arrays cannot be nested"},
      {"WorldBegin\n  @", "t.rib:2:3: error: unexpected character '@'"},
      {"Sphere 1 2 3x", "t.rib:1:12: error: malformed number \"3x\""},
      {"WorldBegin \x80", "t.rib:1:12: error: binary RIB: truncated integer: needs 1 byte, 0 remain (at byte 12)"},
  };
  for (const SyntaxCase& c : cases) {
    Parsed p = parse(c.text);
    EXPECT_FALSE(p.ok) << c.text;
    EXPECT_EQ(p.first(), c.diagnostic) << c.text;
    EXPECT_EQ(p.end.line, 0) << "no endOfInput after a syntax error: " << c.text;
  }
}

TEST(Parser, RequestsBeforeASyntaxErrorAreHandled) {
  Parsed p = parse("WorldBegin\nSphere 1 -1 1 360\nSphere [1 2");
  EXPECT_FALSE(p.ok);
  ASSERT_EQ(p.requests.size(), 2u);
  EXPECT_EQ(p.requests[1].name, "Sphere");
}

TEST(Parser, RequestsOverTheMemoryLimitAreRefusedWithoutStoringThem) {
  ParseLimits limits;
  limits.maxArrayBytes = sizeof(Value) * 2 + 1 + 4 * sizeof(double);  // "P" and an array of four
  Parsed p = parse("Polygon \"P\" [1 2 3 4 5]\nPoints \"P\" [1 2 3 4]\nWorldEnd", limits);
  ASSERT_TRUE(p.ok);
  ASSERT_EQ(p.requests.size(), 2u);
  EXPECT_EQ(p.requests[0].name, "Points");
  EXPECT_EQ(p.first(), "t.rib:1:1: error: Polygon: its values take more than " + std::to_string(limits.maxArrayBytes) +
                           " bytes of memory (the limit for one request, --max-array-bytes); refused");
}

TEST(Parser, BareValuesCountAgainstTheMemoryLimit) {
  // Outside an array each number is a Value of its own: a flood of them is
  // what costs the most memory per byte of text.
  ParseLimits limits;
  limits.maxArrayBytes = sizeof(Value) * 5;
  Parsed p = parse("Req 1 2 3 4 5\nReq 1 2 3 4 5 6\nWorldEnd", limits);
  ASSERT_TRUE(p.ok);
  ASSERT_EQ(p.requests.size(), 2u);
  EXPECT_EQ(p.requests[0].values.size(), 5u);
  EXPECT_EQ(p.first().substr(0, 30), "t.rib:2:1: error: Req: its val");
}

TEST(Parser, StringsOverTheLimitAreRefused) {
  ParseLimits limits;
  limits.maxStringBytes = 3;
  Parsed p = parse("Surface \"plastic\"\nSurface \"abc\"", limits);
  ASSERT_TRUE(p.ok);
  ASSERT_EQ(p.requests.size(), 1u);
  EXPECT_EQ(p.requests[0].values[0].string, "abc");
  EXPECT_EQ(p.first(), "t.rib:1:9: error: Surface: string longer than 3 bytes");
}

TEST(Parser, GarbageReturnsFalse) {
  const std::string garbage[] = {std::string("\x00\x01\x02\xff\xfe", 5), "%!PS-Adobe-3.0\n", "{}{}{}",
                                 "\x89PNG\r\n\x1a\n", "<?xml version=\"1.0\"?>", "Sphere 1 2 [3 4"};
  for (const std::string& g : garbage) {
    Parsed p = parse(g);
    EXPECT_FALSE(p.ok) << g;
    EXPECT_EQ(p.diagnostics.size(), 1u) << g;
  }
}

TEST(Parser, MissingFileIsReported) {
  RecordingHandler handler;
  DiagnosticSink sink;
  MemoryFileSystem files;
  EXPECT_FALSE(parseRibFile("nowhere.rib", handler, sink, files));
  ASSERT_EQ(sink.errorCount(), 1);
  EXPECT_EQ(sink.all()[0].format(), "nowhere.rib: error: cannot read the file");
}

TEST(Parser, LocalFileSystemReadsFiles) {
  std::string path = ::testing::TempDir() + "/parser_test_local.rib";
  {
    FILE* f = std::fopen(path.c_str(), "wb");
    ASSERT_TRUE(f);
    std::fputs("WorldBegin\nWorldEnd\n", f);
    std::fclose(f);
  }
  RecordingHandler handler;
  DiagnosticSink sink;
  LocalFileSystem files;
  EXPECT_TRUE(parseRibFile(path, handler, sink, files));
  ASSERT_EQ(handler.requests.size(), 2u);
  EXPECT_EQ(*handler.requests[1].loc.file, path);
  EXPECT_FALSE(files.read(::testing::TempDir()).has_value()) << "a directory is not a file";
  std::remove(path.c_str());
}

}  // namespace
}  // namespace reyes
