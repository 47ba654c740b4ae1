#pragma once
// The RIB parser: tokens to requests, handed one at a time to a
// RequestHandler. It handles ReadArchive itself (through a FileSystem) and
// knows nothing else of RenderMan.
//
// Errors: a RibError thrown by the handler for one request is reported to the
// sink and parsing goes on with the next request, as RenderMan's default error
// handler does. So are bad values that leave the text readable (a non-finite
// number, an array mixing numbers and strings, a value over the size limits).
// A syntax error that leaves the text unreadable (unterminated string or
// array, stray ']', unexpected character, values before any request, binary
// RIB, corrupt gzip) is reported with its file:line:col and ends the parse: the functions
// return false. Nothing is printed or thrown.
#include <cstddef>
#include <string>
#include <string_view>

#include "core/rib/filesystem.h"
#include "core/rib/request_handler.h"
#include "core/util/diagnostics.h"

namespace reyes {

// Bounds that keep hostile input from exhausting memory or time.
struct ParseLimits {
  // The memory one request's values may take as parsed: 8 bytes a number in
  // an array, a string's bytes plus its header, and a Value (about 140
  // bytes) for each value or array, which is what a flood of bare numbers costs.
  size_t maxArrayBytes = size_t(1) << 30;
  size_t maxStringBytes = size_t(64) << 20;  // bytes in one string
  int maxArchiveDepth = 64;                  // ReadArchive nesting
  size_t maxArchiveReads = size_t(1) << 20;  // ReadArchive requests in one parse
  size_t maxInflatedBytes = size_t(4) << 30;  // one gzip-compressed file, decompressed
};

// Parses the file at `path`, read through `files`.
bool parseRibFile(const std::string& path, RequestHandler& handler, DiagnosticSink& sink, FileSystem& files,
                  const ParseLimits& limits = {});

// Parses `text`; `name` is its file name in diagnostics, and relative
// ReadArchive paths are resolved from its directory.
bool parseRibString(std::string_view text, const std::string& name, RequestHandler& handler, DiagnosticSink& sink,
                    FileSystem& files, const ParseLimits& limits = {});

}  // namespace reyes
