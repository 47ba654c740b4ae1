// ReadArchive is handled by the parser: relative paths, the include chain in
// every location, nesting limits.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>

#include "core/rib/filesystem.h"
#include "core/rib/memory_filesystem.h"
#include "core/rib/parser.h"

namespace reyes {
namespace {

class RecordingHandler : public RequestHandler {
 public:
  void handle(Request& r) override { requests.push_back(r); }
  std::vector<Request> requests;
};

TEST(ResolveArchivePath, RelativeToTheIncludingFilesDirectory) {
  EXPECT_EQ(resolveArchivePath("scenes/main.rib", "parts/a.rib"), "scenes/parts/a.rib");
  EXPECT_EQ(resolveArchivePath("scenes/parts/a.rib", "../b.rib"), "scenes/b.rib");
  EXPECT_EQ(resolveArchivePath("main.rib", "a.rib"), "a.rib");
  EXPECT_EQ(resolveArchivePath("/data/main.rib", "./a.rib"), "/data/a.rib");
  EXPECT_EQ(resolveArchivePath("scenes/main.rib", "/abs/a.rib"), "/abs/a.rib");
}

TEST(ArchiveSearchPath, AtIsTheDefaultAndAmpersandThePreviousPath) {
  EXPECT_EQ(expandSearchPath("@", {}), std::vector<std::string>{""});
  EXPECT_EQ(expandSearchPath("/lib:@::rel", {}), (std::vector<std::string>{"/lib", "", "rel"}));
  EXPECT_EQ(expandSearchPath("/new:&", {"/a", "/b"}), (std::vector<std::string>{"/new", "/a", "/b"}));
  EXPECT_EQ(expandSearchPath("&:/new", {}), (std::vector<std::string>{"", "/new"})) << "no previous path: the default";
}

TEST(ArchiveSearchPath, CandidatesInOrder) {
  EXPECT_EQ(archiveCandidates("scenes/main.rib", "a.rib", {}), std::vector<std::string>{"scenes/a.rib"});
  EXPECT_EQ(archiveCandidates("scenes/main.rib", "a.rib", {"/lib", "", "rel/"}),
            (std::vector<std::string>{"/lib/a.rib", "scenes/a.rib", "rel/a.rib"}));
  EXPECT_EQ(archiveCandidates("scenes/main.rib", "/abs/a.rib", {"/lib"}), std::vector<std::string>{"/abs/a.rib"});
  EXPECT_EQ(archiveCandidates("main.rib", "a.rib", {"", "."}), std::vector<std::string>{"a.rib"}) << "once each";
}

TEST(ReadArchive, RequestsOfTheArchiveComeInPlaceWithTheirIncludeChain) {
  MemoryFileSystem files;
  files.add("scenes/main.rib", "WorldBegin\nReadArchive \"parts/a.rib\"\nWorldEnd\n");
  files.add("scenes/parts/a.rib", "Color 1 0 0\n  ReadArchive \"../b.rib\"\n");
  files.add("scenes/b.rib", "\nSphere 1 -1 1 360\n");
  RecordingHandler handler;
  DiagnosticSink sink;
  ASSERT_TRUE(parseRibFile("scenes/main.rib", handler, sink, files));
  EXPECT_EQ(sink.errorCount(), 0);
  ASSERT_EQ(handler.requests.size(), 4u);
  EXPECT_EQ(handler.requests[0].name, "WorldBegin");
  EXPECT_EQ(handler.requests[1].name, "Color");
  EXPECT_EQ(handler.requests[2].name, "Sphere");
  EXPECT_EQ(handler.requests[3].name, "WorldEnd");

  const FileLoc& sphere = handler.requests[2].loc;
  EXPECT_EQ(sphere.toString(), "scenes/b.rib:2:1");
  ASSERT_TRUE(sphere.includedFrom);
  EXPECT_EQ(sphere.includedFrom->toString(), "scenes/parts/a.rib:2:3");
  ASSERT_TRUE(sphere.includedFrom->includedFrom);
  EXPECT_EQ(sphere.includedFrom->includedFrom->toString(), "scenes/main.rib:2:1");
  EXPECT_FALSE(sphere.includedFrom->includedFrom->includedFrom);
  EXPECT_FALSE(handler.requests[3].loc.includedFrom);
}

TEST(ReadArchive, DiagnosticsShowTheChain) {
  MemoryFileSystem files;
  files.add("main.rib", "ReadArchive \"a.rib\"\n");
  files.add("a.rib", "Sphere 1 [1e999]\n");
  RecordingHandler handler;
  DiagnosticSink sink;
  ASSERT_TRUE(parseRibFile("main.rib", handler, sink, files));
  ASSERT_EQ(sink.errorCount(), 1);
  EXPECT_EQ(sink.all()[0].format(),
            "a.rib:1:11: error: Sphere: number 1e999 is out of range (not finite)\n"
            "  included from main.rib:1:1");
}

TEST(ReadArchive, MissingArchiveIsAnErrorAndParsingContinues) {
  MemoryFileSystem files;
  files.add("dir/main.rib", "ReadArchive \"missing.rib\"\nWorldEnd\n");
  RecordingHandler handler;
  DiagnosticSink sink;
  ASSERT_TRUE(parseRibFile("dir/main.rib", handler, sink, files));
  ASSERT_EQ(handler.requests.size(), 1u);
  ASSERT_EQ(sink.errorCount(), 1);
  EXPECT_EQ(sink.all()[0].format(), "dir/main.rib:1:1: error: ReadArchive: cannot read archive \"dir/missing.rib\"");
}

TEST(ReadArchive, ArgumentMustBeAString) {
  MemoryFileSystem files;
  RecordingHandler handler;
  DiagnosticSink sink;
  ASSERT_TRUE(parseRibString("ReadArchive 3\nReadArchive", "m.rib", handler, sink, files));
  ASSERT_EQ(sink.errorCount(), 2);
  EXPECT_EQ(sink.all()[0].format(), "m.rib:1:1: error: ReadArchive: expected a file name (a string), got a number");
  EXPECT_EQ(sink.all()[1].format(), "m.rib:2:1: error: ReadArchive: expected a file name");
}

TEST(ReadArchive, RecursionIsBounded) {
  MemoryFileSystem files;
  files.add("loop.rib", "ReadArchive \"loop.rib\"\n");
  RecordingHandler handler;
  DiagnosticSink sink;
  ParseLimits limits;
  limits.maxArchiveDepth = 5;
  ASSERT_TRUE(parseRibFile("loop.rib", handler, sink, files, limits));
  ASSERT_EQ(sink.errorCount(), 1);
  Diagnostic d = sink.all()[0];
  EXPECT_EQ(d.message, "archives nested deeper than 5 levels (does \"loop.rib\" include itself?)");
  int chain = 0;
  for (auto from = d.loc.includedFrom; from; from = from->includedFrom) ++chain;
  EXPECT_EQ(chain, 5);
}

TEST(ReadArchive, TotalReadsAreBounded) {
  // Each level reads the next twice: without a total bound this is 2^depth reads.
  MemoryFileSystem files;
  files.add("twice.rib", "ReadArchive \"twice.rib\"\nReadArchive \"twice.rib\"\n");
  RecordingHandler handler;
  DiagnosticSink sink;
  ParseLimits limits;
  limits.maxArchiveReads = 100;
  ASSERT_TRUE(parseRibFile("twice.rib", handler, sink, files, limits));
  EXPECT_GT(sink.errorCount(), 0);
  EXPECT_LT(sink.errorCount(), 300);
}

TEST(ReadArchive, SyntaxErrorInAnArchiveEndsTheParse) {
  MemoryFileSystem files;
  files.add("main.rib", "ReadArchive \"bad.rib\"\nWorldEnd\n");
  files.add("bad.rib", "Sphere ]\n");
  RecordingHandler handler;
  DiagnosticSink sink;
  EXPECT_FALSE(parseRibFile("main.rib", handler, sink, files));
  EXPECT_TRUE(handler.requests.empty());
  ASSERT_EQ(sink.errorCount(), 1);
  EXPECT_EQ(sink.all()[0].format(),
            "bad.rib:1:8: error: ']' without a matching '['\n  included from main.rib:1:1");
}

TEST(ReadArchive, FromTheLocalDisk) {
  namespace fs = std::filesystem;
  fs::path dir = fs::path(::testing::TempDir()) / "read_archive_test";
  fs::create_directories(dir / "sub");
  auto write = [](const fs::path& p, const char* text) {
    FILE* f = std::fopen(p.c_str(), "wb");
    ASSERT_TRUE(f);
    std::fputs(text, f);
    std::fclose(f);
  };
  write(dir / "main.rib", "ReadArchive \"sub/part.rib\"\n");
  write(dir / "sub" / "part.rib", "Sphere 1 -1 1 360\n");
  RecordingHandler handler;
  DiagnosticSink sink;
  LocalFileSystem files;
  ASSERT_TRUE(parseRibFile((dir / "main.rib").string(), handler, sink, files));
  EXPECT_EQ(sink.errorCount(), 0);
  ASSERT_EQ(handler.requests.size(), 1u);
  EXPECT_EQ(*handler.requests[0].loc.file, (dir / "sub" / "part.rib").string());
  fs::remove_all(dir);
}

}  // namespace
}  // namespace reyes
