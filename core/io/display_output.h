#pragma once
// Writes a frame's Display requests: each display's channels (by its mode),
// quantized as the Quantize options say, through core/io.
#include <chrono>
#include <condition_variable>
#include <deque>
#include <exception>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "core/film/film.h"
#include "core/io/image_writer.h"
#include "core/scene/options.h"
#include "core/texture/texture_module.h"
#include "core/util/diagnostics.h"

namespace reyes {

// The frame's images, written while it renders: a streaming Film hands rows
// over as they complete, and a thread of this object encodes and compresses
// them into each display's file while the buckets below are rendered.
// Nothing is visible until commit() renames the files into place; destroyed
// before that, it leaves nothing behind.
class DisplayStreams final : public FilmRows {
 public:
  // `overridePath` (may be empty) replaces every display with one file of the
  // primary display's mode. Opens every file; throws on a bad display.
  // Writer::Caller encodes each band in rows(), on the caller's thread: a
  // render asked to use one thread gets no second one (nor its memory arena,
  // hundreds of page faults on a small frame).
  enum class Writer { OwnThread, Caller };
  DisplayStreams(const Options& options, int frame, const std::string& overridePath, int xResolution,
                 int yResolution, const PixelRect& crop, DiagnosticSink& sink, Writer writer = Writer::OwnThread);
  ~DisplayStreams() override;

  // What the farm's timeline is told: a band encoded and written (on the
  // writer thread; the first one loads the format's writer library), or
  // rows() waiting for a writer that is behind (on the caller's thread).
  enum class Event { Wrote, WaitedForWriter };
  using Observer = std::function<void(Event, std::chrono::steady_clock::time_point start,
                                      std::chrono::steady_clock::time_point end)>;
  // Set it before the first rows().
  void observe(Observer observer) { observer_ = std::move(observer); }

  void rows(int y0, int y1, const float* rgba, const float* depth) override;
  // After the last row: waits for the writer and returns the files written.
  // Throws the first write error.
  std::vector<std::string> commit();

 private:
  struct Chunk {
    int y0, y1;
    std::vector<float> rgba, depth;
  };
  struct Display {
    std::string path, mode;
    std::vector<std::string> channels;
    std::unique_ptr<ImageStream> stream;
    // Display "zfile" and "shadow": the depth kept whole, written at commit()
    // through the texture module with the camera's matrices.
    bool depthMap = false, shadowTexture = false;
    DepthMap map;
  };
  void writeLoop();
  // Encodes rows [y0, y1) into every display. Throws the write's error.
  void write(int y0, int y1, const float* rgba, const float* depth);
  void stop();

  int xres_, yres_;
  PixelRect crop_;
  std::vector<Display> displays_;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<Chunk> queue_;
  std::vector<Chunk> spare_;  // written chunks, their memory kept for the next rows()
  bool finished_ = false;  // no more rows will come
  std::exception_ptr error_;
  bool wroteBand_ = false;  // the writer has written a band: the image module is loaded
  Observer observer_;
  std::thread writer_;
};

// The whole image at once. Returns the files written; throws on a write error.
std::vector<std::string> writeDisplays(const FilmImage& image, const Options& options, int frame,
                                       const std::string& overridePath, DiagnosticSink& sink);

}  // namespace reyes
