#pragma once
// For core/ri tests: runs RIB text through a RiContext and keeps what came out
// (the Scenes handed over at WorldEnd and the diagnostics, formatted).
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "core/ri/context.h"
#include "core/rib/memory_filesystem.h"
#include "core/rib/parser.h"

namespace reyes::testing {

struct RiRun {
  DiagnosticSink sink;
  std::vector<Scene> scenes;
  std::unique_ptr<RiContext> context;
  bool parsed = false;

  // closeAtEnd = false keeps the blocks still open at the end of the text
  // open, so a test can look at the state inside them.
  explicit RiRun(std::string_view text, bool closeAtEnd = true, MemoryFileSystem files = {}) {
    context = std::make_unique<RiContext>(sink, [this](Scene& s) { scenes.push_back(std::move(s)); });
    struct Forward : RequestHandler {
      RiContext& ri;
      bool closeAtEnd;
      Forward(RiContext& r, bool c) : ri(r), closeAtEnd(c) {}
      void handle(Request& r) override { ri.handle(r); }
      void endOfInput(const FileLoc& where) override {
        if (closeAtEnd) ri.endOfInput(where);
      }
      std::vector<std::string> archiveSearchPath() const override { return ri.archiveSearchPath(); }
    } forward(*context, closeAtEnd);
    parsed = parseRibString(text, "t.rib", forward, sink, files);
  }

  std::vector<std::string> withSeverity(Severity severity) const {
    std::vector<std::string> out;
    for (const Diagnostic& d : sink.all())
      if (d.severity == severity) out.push_back(d.format());
    return out;
  }
  std::vector<std::string> errors() const { return withSeverity(Severity::Error); }
  std::vector<std::string> warnings() const { return withSeverity(Severity::Warning); }
  std::string firstError() const {
    auto e = errors();
    return e.empty() ? "" : e.front();
  }
  std::string firstWarning() const {
    auto w = warnings();
    return w.empty() ? "" : w.front();
  }
  const RiContext& ri() const { return *context; }
};

}  // namespace reyes::testing
