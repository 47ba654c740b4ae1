#pragma once
// What the parser hands requests to. The parser knows no graphics state; the
// RenderMan interface (core/ri RiContext) is one handler, a RIB filter could
// be another.
#include <string>
#include <vector>

#include "core/rib/request.h"

namespace reyes {

class RequestHandler {
 public:
  virtual ~RequestHandler() = default;
  // Handles one request. Throws RibError to refuse it: the parser reports the
  // error and goes on with the next request. The handler may move values out
  // of `request` (a parameter list takes its arrays instead of copying them);
  // the parser reads nothing of it afterwards.
  virtual void handle(Request& request) = 0;
  // Called once when the top-level text was read to its end without a syntax
  // error, with the location just past its last byte (to report open blocks).
  virtual void endOfInput(const FileLoc& /*where*/) {}
  // Where a relative ReadArchive path is looked for (archiveCandidates in
  // filesystem.h), as the handler's state has it now; empty: beside the
  // including file.
  virtual std::vector<std::string> archiveSearchPath() const { return {}; }
};

// Accepts and ignores everything (syntax checks, fuzzing).
class NullRequestHandler : public RequestHandler {
 public:
  void handle(Request&) override {}
};

}  // namespace reyes
