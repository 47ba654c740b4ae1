// Loads a scene as a render server does (parse + RI, FrameContext,
// PreparedScene) and renders nothing: the work every farm server repeats.
// load_benchmark.py runs it under callgrind and reports instructions per phase.
//
//     load_bench scene.rib
#include <fstream>
#include <iostream>
#include <sstream>
#include <vector>

#include "core/render/frame_context.h"
#include "core/render/prepared_scene.h"
#include "core/ri/context.h"
#include "core/rib/memory_filesystem.h"
#include "core/rib/parser.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: load_bench scene.rib\n";
    return 2;
  }
  std::ifstream in(argv[1], std::ios::binary);
  if (!in) {
    std::cerr << "load_bench: cannot read " << argv[1] << "\n";
    return 2;
  }
  std::stringstream buffer;
  buffer << in.rdbuf();
  const std::string text = buffer.str();

  reyes::MemoryFileSystem files;
  files.add(argv[1], text);
  reyes::DiagnosticSink sink;
  std::vector<reyes::Scene> frames;
  reyes::RiContext ri(sink, [&](reyes::Scene& scene) { frames.push_back(std::move(scene)); });
  reyes::parseRibString(text, argv[1], ri, sink, files);

  for (const reyes::Scene& scene : frames) {
    reyes::FrameContext frame(scene.options, scene.frameNumber, sink);
    reyes::RenderStats stats;
    reyes::PreparedScene prepared(scene, frame, stats);
    std::cout << "frame " << scene.frameNumber << ": " << scene.surfaces.size() << " surfaces, " << stats.culled
              << " culled\n";
  }
  std::cout << sink.errorCount() << " errors, " << sink.warningCount() << " warnings\n";
  return 0;
}
