#pragma once
// The dispatcher's view of a RIB: it parses the file itself, through a
// FileSystem that records every file the parser reads (the RIB and its
// archives), so it can ship exactly those to the servers, and keeps each
// frame's options to build the Film and write the images.
#include <string>
#include <vector>

#include "core/rib/parser.h"
#include "core/scene/options.h"
#include "core/util/diagnostics.h"
#include "farm/protocol.h"

namespace reyes::farm {

struct FramePlan {
  uint32_t index = 0;   // which WorldEnd of the RIB, from 0 (what servers are asked for)
  int frameNumber = 0;  // FrameBegin n, for image names
  Options options;
  FileLoc worldEndLoc;
};

struct ScenePackage {
  wire::Scene scene;  // every file read, with their hashes and the scene hash
  std::vector<FramePlan> frames;
  bool readable = true;  // no syntax error stopped the parse
};

// `path` "-" reads standard input. Throws std::runtime_error when the file
// cannot be read, or when the scene reads a file of `withheldDirectory` (the
// dispatcher's CURVE keys: never shipped, whatever path or link names them).
ScenePackage packageScene(const std::string& path, DiagnosticSink& sink, const ParseLimits& limits = {},
                          const std::string& withheldDirectory = {});

}  // namespace reyes::farm
