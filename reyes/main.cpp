// reyes: the single-node renderer. Reads a RIB file (or stdin), renders every
// frame with threads and writes the images its Display requests name.
#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <iterator>
#include <optional>
#include <sstream>
#include <string>
#include <thread>

#include "core/io/display_output.h"
#include "core/io/image_writer.h"
#include "core/util/json_string.h"
#include "core/util/process_time.h"
#include "core/render/frame_renderer.h"
#include "core/ri/context.h"
#include "core/rib/filesystem.h"
#include "core/rib/parser.h"
#include "reyes/progress_bar.h"
#include "core/util/usable_cores.h"

namespace {

using Clock = std::chrono::steady_clock;

struct FrameReport {
  int frame;
  double seconds;       // render and write
  double writeSeconds;  // of which: writing the images
  reyes::RenderStats stats;
  std::vector<std::string> images;
};

bool writeStats(const std::string& path, const std::string& input, int threads, double wall, double cpu,
                double parseSeconds, const std::vector<FrameReport>& frames, int errors, int warnings) {
  reyes::RenderStats total;
  for (auto& f : frames) total.merge(f.stats);
  std::ostringstream out;
  out << "{\n  \"input\": " << reyes::jsonString(input) << ",\n  \"threads\": " << threads << ",\n  \"wall_seconds\": " << wall
      << ",\n  \"cpu_seconds\": " << cpu << ",\n  \"peak_memory_bytes\": " << reyes::peakMemoryKiB() * 1024L
      << ",\n  \"parse_seconds\": " << parseSeconds << ",\n  \"errors\": " << errors
      << ",\n  \"warnings\": " << warnings << ",\n  \"totals\": " << total.toJson(2) << ",\n  \"frames\": [";
  for (size_t i = 0; i < frames.size(); ++i) {
    out << (i ? ",\n" : "\n") << "    {\"frame\": " << frames[i].frame << ", \"seconds\": " << frames[i].seconds
        << ", \"write_seconds\": " << frames[i].writeSeconds << ", \"images\": [";
    for (size_t k = 0; k < frames[i].images.size(); ++k) out << (k ? ", " : "") << reyes::jsonString(frames[i].images[k]);
    out << "],\n     \"stats\": " << frames[i].stats.toJson(5) << "}";
  }
  out << "\n  ]\n}\n";
  const std::string tmp = path + ".tmp";
  {
    std::ofstream file(tmp);
    if (!(file << out.str())) return false;
  }
  return std::rename(tmp.c_str(), path.c_str()) == 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"reyes: render a RenderMan RIB scene with the REYES algorithm"};
  std::string input;
  std::string outputOverride;
  int threads = 0;
  bool progress = false, quiet = false, syncImages = false;
  std::string statsPath;
  reyes::ParseLimits limits;
  app.add_option("scene", input, "RIB file to render ('-' reads standard input)")->required();
  app.add_option("-o,--output", outputOverride, "write the image here instead of the Display's file (.exr .tif .png)");
  app.add_option("--threads", threads, "render threads (default: all cores)")->check(CLI::Range(0, 1024));
  app.add_flag("--progress", progress, "show a progress bar on stderr");
  app.add_option("--stats", statsPath, "write render statistics to this JSON file");
  app.add_option("--max-array-bytes", limits.maxArrayBytes,
                 "refuse a request whose arrays and values take more memory than this (default 1G; K, M, G suffixes)")
      ->transform(CLI::AsSizeValue(false));
  app.add_flag("--sync", syncImages,
               "flush each image to the disk before it replaces its file, so it survives a power cut (10-30 ms per image)");
  app.add_flag("-q,--quiet", quiet, "print errors only");
  CLI11_PARSE(app, argc, argv);

  const auto wallStart = Clock::now();
  const int cores = reyes::usableCores();
  if (threads <= 0) threads = cores;
  reyes::setImageEncodeThreads(cores - threads);
  reyes::setImageSync(syncImages);

  reyes::DiagnosticSink sink([quiet](const reyes::Diagnostic& d) {
    if (quiet && d.severity < reyes::Severity::Error) return;
    std::cerr << d.format() << "\n";
  });

  std::vector<FrameReport> frames;
  bool writeFailed = false;
  double renderSeconds = 0;
  auto renderOne = [&](reyes::Scene& scene) {
    const auto start = Clock::now();
    FrameReport report{scene.frameNumber, 0, 0, {}, {}};
    try {
      reyes::FrameContext frame(scene.options, scene.frameNumber, sink);
      reyes::RenderSettings settings;
      settings.threads = threads;
      reyes::ProgressBar bar("frame " + std::to_string(scene.frameNumber));
      if (progress) settings.progress = [&bar](int done, int total) { bar.update(done, total); };
      // The images are written while the frame renders; what is left after
      // the last bucket is the write's tail.
      reyes::DisplayStreams displays(scene.options, scene.frameNumber, outputOverride, frame.camera.xResolution(),
                                     frame.camera.yResolution(), frame.camera.cropRect(), sink,
                                     threads == 1 ? reyes::DisplayStreams::Writer::Caller
                                                  : reyes::DisplayStreams::Writer::OwnThread);
      reyes::renderFrame(scene, frame, settings, report.stats, displays);
      if (progress) bar.finish();
      // ErrorHandler "abort": an error while rendering leaves no image.
      if (sink.aborted()) throw std::runtime_error("ErrorHandler \"abort\": no image is written after an error");
      const auto writeStart = Clock::now();
      report.images = displays.commit();
      report.writeSeconds = std::chrono::duration<double>(Clock::now() - writeStart).count();
    } catch (const reyes::RibError& e) {
      sink.report(e.diagnostic());
      writeFailed = true;
    } catch (const std::exception& e) {
      sink.report({reyes::Severity::Severe, scene.worldEndLoc, "WorldEnd", e.what()});
      writeFailed = true;
    }
    report.seconds = std::chrono::duration<double>(Clock::now() - start).count();
    renderSeconds += report.seconds;
    frames.push_back(std::move(report));
  };

  reyes::RiContext ri(sink, renderOne);
  // Procedurals read archives when a bucket first reaches them, while the frame renders.
  const auto disk = std::make_shared<reyes::LocalFileSystem>();
  reyes::LocalFileSystem& files = *disk;
  ri.setProceduralInput(disk, limits);
  const auto parseStart = Clock::now();
  bool readable;
  if (input == "-") {
    std::string text((std::istreambuf_iterator<char>(std::cin)), std::istreambuf_iterator<char>());
    readable = reyes::parseRibString(text, "<stdin>", ri, sink, files, limits);
  } else {
    // Read once: a scene may be a 60 MB file.
    const std::optional<std::string> text = files.read(input);
    if (!text) {
      std::cerr << "reyes: cannot read " << input << "\n";
      return 2;
    }
    readable = reyes::parseRibString(*text, input, ri, sink, files, limits);
  }
  sink.reportHeldBack();
  const double parseSeconds = std::chrono::duration<double>(Clock::now() - parseStart).count() - renderSeconds;
  const double wall = std::chrono::duration<double>(Clock::now() - wallStart).count();

  if (!quiet)
    for (auto& f : frames)
      std::cerr << "reyes: frame " << f.frame << (f.images.empty() ? " failed after " : " rendered in ") << f.seconds
                << " s (" << f.stats.micropolygons << " micropolygons)\n";
  if (!statsPath.empty() && !writeStats(statsPath, input, threads, wall, reyes::processCpuSeconds(), parseSeconds,
                                        frames, sink.errorCount(), sink.warningCount())) {
    std::cerr << "reyes: cannot write " << statsPath << "\n";
    return 1;
  }
  if (!readable) return 1;
  if (writeFailed) return 1;
  return 0;
}
