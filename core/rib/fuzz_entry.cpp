#include "core/rib/fuzz_entry.h"

#include <string_view>

#include "core/rib/memory_filesystem.h"
#include "core/rib/parser.h"

namespace reyes {

ParseLimits fuzzParseLimits() {
  ParseLimits limits;
  limits.maxArrayBytes = limits.maxStringBytes = size_t(1) << 20;
  limits.maxArchiveDepth = 8;
  limits.maxArchiveReads = 64;
  limits.maxInflatedBytes = size_t(4) << 20;
  return limits;
}

int fuzzRibBytes(const uint8_t* data, size_t size) {
  try {
    std::string_view text(reinterpret_cast<const char*>(data), size);
    // The input may ReadArchive itself: that exercises the nesting limits.
    MemoryFileSystem files;
    files.add("fuzz.rib", std::string(text));
    NullRequestHandler handler;
    DiagnosticSink sink;
    parseRibString(text, "fuzz.rib", handler, sink, files, fuzzParseLimits());
  } catch (...) {
    // Only memory exhaustion could get here; a fuzzer reports it on its own.
  }
  return 0;
}

}  // namespace reyes
