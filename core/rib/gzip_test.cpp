// gzip-compressed RIB: inflated by magic bytes for the main file and
// archives; corrupt, truncated and oversized streams are refused with the
// byte offset where reading stopped.
#include "core/rib/gzip.h"

#include <gtest/gtest.h>
#include <zlib.h>

#include "core/rib/memory_filesystem.h"
#include "core/rib/parser.h"

namespace reyes {
namespace {

// What `gzip` writes, through zlib's deflate with the gzip wrapper.
std::string gzipped(std::string_view text) {
  z_stream z{};
  EXPECT_EQ(deflateInit2(&z, 9, Z_DEFLATED, 16 + MAX_WBITS, 8, Z_DEFAULT_STRATEGY), Z_OK);
  std::string out(deflateBound(&z, uLong(text.size())) + 32, '\0');
  z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(text.data()));
  z.avail_in = uInt(text.size());
  z.next_out = reinterpret_cast<Bytef*>(out.data());
  z.avail_out = uInt(out.size());
  EXPECT_EQ(deflate(&z, Z_FINISH), Z_STREAM_END);
  out.resize(z.total_out);
  deflateEnd(&z);
  return out;
}

class RecordingHandler : public RequestHandler {
 public:
  void handle(Request& r) override { names.push_back(r.name); }
  std::vector<std::string> names;
};

TEST(Gzip, RecognisedByMagicBytes) {
  EXPECT_TRUE(isGzip(gzipped("Sphere 1 -1 1 360\n")));
  EXPECT_FALSE(isGzip("Sphere 1 -1 1 360\n"));
  EXPECT_FALSE(isGzip("\x1f"));
}

TEST(Gzip, InflatesWhatDeflateWrote) {
  std::string text;
  for (int i = 0; i < 10000; ++i) text += "Translate " + std::to_string(i) + " 0 0\n";
  InflateResult r = inflateGzip(gzipped(text), size_t(1) << 30);
  EXPECT_EQ(r.error, "");
  EXPECT_EQ(r.text, text);
}

TEST(Gzip, ConcatenatedMembersAreOneStream) {
  InflateResult r = inflateGzip(gzipped("WorldBegin\n") + gzipped("WorldEnd\n"), 1000);
  EXPECT_EQ(r.error, "");
  EXPECT_EQ(r.text, "WorldBegin\nWorldEnd\n");
}

TEST(Gzip, MainFileAndArchivesAreInflated) {
  MemoryFileSystem files;
  files.add("main.rib.gz", gzipped("WorldBegin\nReadArchive \"part.rib.gz\"\nWorldEnd\n"));
  files.add("part.rib.gz", gzipped("Sphere 1 -1 1 360\n"));
  RecordingHandler handler;
  DiagnosticSink sink;
  ASSERT_TRUE(parseRibFile("main.rib.gz", handler, sink, files));
  EXPECT_EQ(sink.errorCount(), 0);
  EXPECT_EQ(handler.names, (std::vector<std::string>{"WorldBegin", "Sphere", "WorldEnd"}));
}

TEST(Gzip, LocationsAreInTheInflatedText) {
  MemoryFileSystem files;
  files.add("a.rib.gz", gzipped("WorldBegin\n  Sphere 1 [1e999]\n"));
  RecordingHandler handler;
  DiagnosticSink sink;
  ASSERT_TRUE(parseRibFile("a.rib.gz", handler, sink, files));
  ASSERT_EQ(sink.all().size(), 1u);
  EXPECT_EQ(sink.all()[0].loc.toString(), "a.rib.gz:2:13");
}

std::string firstError(const std::string& bytes, size_t maxInflated = size_t(1) << 30) {
  MemoryFileSystem files;
  files.add("x.rib", bytes);
  RecordingHandler handler;
  DiagnosticSink sink;
  ParseLimits limits;
  limits.maxInflatedBytes = maxInflated;
  EXPECT_FALSE(parseRibFile("x.rib", handler, sink, files, limits));
  EXPECT_TRUE(handler.names.empty());
  return sink.all().empty() ? "" : sink.all()[0].loc.toString() + ": " + sink.all()[0].message;
}

TEST(Gzip, TruncatedStreamNamesWhereItEnds) {
  std::string whole = gzipped("WorldBegin\nSphere 1 -1 1 360\nWorldEnd\n");
  std::string cut = whole.substr(0, whole.size() - 12);
  EXPECT_EQ(firstError(cut), "x.rib:1:1: truncated gzip stream: it ends at byte " + std::to_string(cut.size()) +
                                 " of " + std::to_string(cut.size()) + " before its last block");
}

TEST(Gzip, CorruptDataNamesTheByteOffset) {
  std::string bytes = gzipped("WorldBegin\nSphere 1 -1 1 360\nWorldEnd\n");
  bytes[3] = char(0xe0);  // reserved header flag bits
  std::string message = firstError(bytes);
  EXPECT_NE(message.find("corrupt gzip data at byte"), std::string::npos) << message;

  std::string crc = gzipped("WorldBegin\nWorldEnd\n");
  crc[crc.size() - 6] ^= 0x55;  // the CRC-32 in the trailer
  message = firstError(crc);
  EXPECT_NE(message.find("corrupt gzip data at byte"), std::string::npos) << message;
  EXPECT_NE(message.find("incorrect data check"), std::string::npos) << message;
}

TEST(Gzip, TrailingGarbageIsRefused) {
  std::string bytes = gzipped("WorldBegin\n");
  size_t end = bytes.size();
  EXPECT_EQ(firstError(bytes + "junk"), "x.rib:1:1: trailing bytes after the gzip stream at byte " +
                                            std::to_string(end) + " of " + std::to_string(end + 4));
}

TEST(Gzip, DecompressionBombIsRefusedAtTheLimit) {
  std::string bomb = gzipped(std::string(size_t(8) << 20, ' '));  // 8 MiB of spaces, ~8 KB compressed
  EXPECT_LT(bomb.size(), 20000u);
  std::string message = firstError(bomb, size_t(1) << 20);
  EXPECT_NE(message.find("inflates to more than 1048576 bytes"), std::string::npos) << message;
}

TEST(Gzip, ExactlyAtTheLimitIsAccepted) {
  std::string text(1000, ' ');
  text += "WorldBegin\n";
  InflateResult r = inflateGzip(gzipped(text), text.size());
  EXPECT_EQ(r.error, "");
  EXPECT_EQ(r.text, text);
}

}  // namespace
}  // namespace reyes
