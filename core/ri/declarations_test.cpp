#include "core/ri/declarations.h"

#include <gtest/gtest.h>

#include "core/ri/param_builder.h"
#include "core/ri/test_harness.h"
#include "core/rib/parser.h"

namespace reyes {
namespace {

using testing::RiRun;

// The parameter list of the first request in `text`.
struct Built {
  ParamList params;
  std::vector<Diagnostic> diagnostics;
  std::string error;
};

Built build(const std::string& text, const DeclarationTable& table = DeclarationTable(),
            UndeclaredParams undeclared = UndeclaredParams::WarnAndSkip) {
  struct First : RequestHandler {
    Request request;
    bool seen = false;
    void handle(Request& r) override {
      if (!seen) request = r;
      seen = true;
    }
  } first;
  DiagnosticSink sink;
  MemoryFileSystem files;
  parseRibString(text, "t.rib", first, sink, files);
  Built b;
  try {
    b.params = buildParamList(first.request, 0, table, sink, undeclared);
  } catch (const RibError& e) {
    b.error = e.diagnostic().format();
  }
  b.diagnostics = sink.all();
  return b;
}

TEST(Declarations, StandardNamesArePredeclared) {
  DeclarationTable table;
  struct Case {
    const char* name;
    StorageClass storage;
    ParamType type;
    int arraySize;
  } cases[] = {{"P", StorageClass::Vertex, ParamType::Point, 1},     {"Pw", StorageClass::Vertex, ParamType::HPoint, 1},
               {"Pz", StorageClass::Vertex, ParamType::Float, 1},    {"N", StorageClass::Varying, ParamType::Normal, 1},
               {"Np", StorageClass::Uniform, ParamType::Normal, 1},  {"Cs", StorageClass::Varying, ParamType::Color, 1},
               {"Os", StorageClass::Varying, ParamType::Color, 1},   {"s", StorageClass::Varying, ParamType::Float, 1},
               {"st", StorageClass::Varying, ParamType::Float, 2},   {"Kd", StorageClass::Uniform, ParamType::Float, 1},
               {"from", StorageClass::Uniform, ParamType::Point, 1}, {"lightcolor", StorageClass::Uniform, ParamType::Color, 1},
               {"fov", StorageClass::Uniform, ParamType::Float, 1},  {"width", StorageClass::Varying, ParamType::Float, 1},
               {"constantwidth", StorageClass::Constant, ParamType::Float, 1},
               {"texturename", StorageClass::Uniform, ParamType::String, 1}};
  for (const Case& c : cases) {
    const Declaration* d = table.find(c.name);
    ASSERT_TRUE(d) << c.name;
    EXPECT_EQ(d->storage, c.storage) << c.name;
    EXPECT_EQ(d->type, c.type) << c.name;
    EXPECT_EQ(d->arraySize, c.arraySize) << c.name;
  }
  EXPECT_FALSE(table.find("foo"));
  EXPECT_FALSE(DeclarationTable(DeclarationTable::Empty{}).find("P"));
}

TEST(ParamBuilder, ValuesAreTypedByTheirDeclarations) {
  Built b = build("Req \"P\" [0 0 0 1 1 1] \"Kd\" 0.5 \"texturename\" \"wood.tx\" \"st\" [0 0 1 1]");
  ASSERT_TRUE(b.error.empty()) << b.error;
  const auto& p = b.params.params();
  ASSERT_EQ(p.size(), 4u);
  EXPECT_EQ(p[0].name, "P");
  EXPECT_EQ(p[0].decl.type, ParamType::Point);
  EXPECT_EQ(p[0].elements(), 2u);
  EXPECT_EQ(p[0].loc.toString(), "t.rib:1:5");
  EXPECT_EQ(p[1].numbers, std::vector<double>{0.5});
  EXPECT_EQ(p[2].strings, std::vector<std::string>{"wood.tx"});
  EXPECT_EQ(p[3].elements(), 2u);
}

TEST(ParamBuilder, InlineDeclarations) {
  EXPECT_EQ(build("Req \"uniform Kd\" 1").error,
            "t.rib:1:5: error: Req: \"uniform Kd\" is not a valid inline declaration (expected e.g. \"uniform float Kd\")");
  Built ok = build(
      "Req \"uniform float Kd\" 1 \"varying color Cs\" [1 0 0 0 1 0] \"vertex point Q\" [1 2 3] \"float[2] foo\" "
      "[1 2 3 4] \"constant string label\" [\"x\"] \"uniform matrix M\" [1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1]");
  ASSERT_TRUE(ok.error.empty()) << ok.error;
  const auto& p = ok.params.params();
  ASSERT_EQ(p.size(), 6u);
  EXPECT_EQ(p[0].name, "Kd");
  EXPECT_EQ(p[1].name, "Cs");
  EXPECT_EQ(p[1].decl.storage, StorageClass::Varying);
  EXPECT_EQ(p[1].elements(), 2u);
  EXPECT_EQ(p[2].name, "Q");
  EXPECT_EQ(p[2].decl.storage, StorageClass::Vertex);
  EXPECT_EQ(p[3].name, "foo");
  EXPECT_EQ(p[3].decl.arraySize, 2);
  EXPECT_EQ(p[3].elements(), 2u);
  EXPECT_EQ(p[4].decl.storage, StorageClass::Constant);
  EXPECT_EQ(p[4].strings, std::vector<std::string>{"x"});
  EXPECT_EQ(p[5].decl.type, ParamType::Matrix);
}

TEST(ParamBuilder, ValueCountsMustBeAMultipleOfTheComponents) {
  EXPECT_EQ(build("Polygon \"P\" [0 0 0 1 1]").error,
            "t.rib:1:9: error: Polygon: parameter \"P\" (vertex point) needs a multiple of 3 values, got 5");
  EXPECT_EQ(build("Req \"float[2] foo\" [1 2 3]").error,
            "t.rib:1:5: error: Req: parameter \"foo\" (uniform float[2]) needs a multiple of 2 values, got 3");
  EXPECT_TRUE(build("Req \"P\" []").error.empty()) << "zero values are a multiple; the factories judge the count";
}

TEST(ParamBuilder, TypeMismatches) {
  EXPECT_EQ(build("Req \"Kd\" \"high\"").error,
            "t.rib:1:5: error: Req: parameter \"Kd\" (uniform float) expects numbers, got a string");
  EXPECT_EQ(build("Req \"texturename\" 3").error,
            "t.rib:1:5: error: Req: parameter \"texturename\" (uniform string) expects strings, got a number");
  EXPECT_EQ(build("Req \"integer n\" 2.5").error,
            "t.rib:1:5: error: Req: parameter \"n\" (uniform integer) expects integers, got 2.5");
  EXPECT_EQ(build("Req 3 4").error, "t.rib:1:5: error: Req: expected a parameter name (a string), got a number");
  EXPECT_EQ(build("Req \"Kd\"").error, "t.rib:1:5: error: Req: parameter \"Kd\" has no value");
  EXPECT_EQ(build("Req \"bogus type x\" 1").error,
            "t.rib:1:5: error: Req: \"bogus type x\" is not a valid inline declaration (expected e.g. \"uniform float "
            "Kd\")");
}

TEST(ParamBuilder, UndeclaredNamesWarnAndAreSkipped) {
  Built b = build("Req \"foo\" 1 \"Kd\" 2");
  ASSERT_TRUE(b.error.empty());
  ASSERT_EQ(b.params.params().size(), 1u);
  EXPECT_EQ(b.params.params()[0].name, "Kd");
  ASSERT_EQ(b.diagnostics.size(), 1u);
  EXPECT_EQ(b.diagnostics[0].format(),
            "t.rib:1:5: warning: Req: parameter \"foo\" is not declared; ignored (Declare it, or write its type: "
            "\"uniform float foo\")");
}

TEST(ParamBuilder, UndeclaredNamesCanBeInferred) {
  Built b = build("Req \"quality\" 90 \"compression\" \"lzw\"", DeclarationTable(), UndeclaredParams::InferType);
  ASSERT_TRUE(b.diagnostics.empty());
  EXPECT_EQ(b.params.getFloat("quality", 0), 90);
  EXPECT_EQ(b.params.getString("compression", ""), "lzw");
}

TEST(ParamBuilder, RepeatedNamesKeepTheLast) {
  Built b = build("Req \"Kd\" 1 \"Kd\" 2");
  ASSERT_EQ(b.params.params().size(), 1u);
  EXPECT_EQ(b.params.getFloat("Kd", 0), 2);
  ASSERT_EQ(b.diagnostics.size(), 1u);
  EXPECT_EQ(b.diagnostics[0].format(), "t.rib:1:12: warning: Req: parameter \"Kd\" given twice; the last one is used");
}

TEST(DeclareRequest, DeclaresForTheRestOfTheSession) {
  RiRun run("Declare \"mycolor\" \"varying color\"\nDeclare \"v\" \"float\"\nDeclare \"n\" \"uniform integer[3]\"\n");
  EXPECT_TRUE(run.errors().empty()) << run.firstError();
  const Declaration* c = run.ri().declarations().find("mycolor");
  ASSERT_TRUE(c);
  EXPECT_EQ(c->storage, StorageClass::Varying);
  EXPECT_EQ(c->type, ParamType::Color);
  const Declaration* v = run.ri().declarations().find("v");
  ASSERT_TRUE(v);
  EXPECT_EQ(v->storage, StorageClass::Uniform);
  EXPECT_EQ(run.ri().declarations().find("n")->arraySize, 3);
}

TEST(DeclareRequest, RedeclaringChangesTheType) {
  RiRun run("Declare \"Kd\" \"uniform color\"\nSurface \"matte\" \"Kd\" 1\n");
  EXPECT_EQ(run.firstError(),
            "t.rib:2:17: error: Surface: parameter \"Kd\" (uniform color) needs a multiple of 3 values, got 1");
}

TEST(DeclareRequest, Errors) {
  RiRun run("Declare \"x\" \"banana\"\nDeclare \"x\"\nDeclare \"x\" \"float y\"\nDeclare \"a b\" \"float\"\n"
            "Declare 1 \"float\"\n");
  std::vector<std::string> expected = {
      "t.rib:1:13: error: Declare: \"banana\" is not a declaration (expected e.g. \"uniform float\")",
      "t.rib:2:1: error: Declare: missing a declaration",
      "t.rib:3:13: error: Declare: the declaration \"float y\" names another parameter than \"x\"",
      "t.rib:4:1: error: Declare: invalid parameter name \"a b\"",
      "t.rib:5:9: error: Declare: expected a parameter name (a string), got a number",
  };
  EXPECT_EQ(run.errors(), expected);
}

}  // namespace
}  // namespace reyes
