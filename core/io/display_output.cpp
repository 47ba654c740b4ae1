#include "core/io/display_output.h"

#include <algorithm>
#include <limits>
#include <stdexcept>

#include "core/film/frame_name.h"
#include "core/scene/camera.h"
#include "core/io/image_buffer.h"
#include "core/io/image_format.h"
#include "core/io/quantize.h"
#include "core/util/quote.h"

namespace reyes {

namespace {

// Rows are queued for the writer at most this many bands ahead: a slow disk
// holds the renderer back instead of growing the queue. Not before the
// writer's first band is written: until then it is loading the format's
// writer library (milliseconds, more on a busy machine), a fixed cost the render
// would otherwise stall behind, and the rows rendered meanwhile are few.
constexpr size_t kMaxQueuedChunks = 8;
// The most rows one write takes from the queue: enough blocks for the
// writer's threads, and a bound on the memory a burst of rows takes (a
// farm can complete half the image at once).
constexpr int kMaxRowsPerWrite = 128;

// The display's channels over rows [y0, y1) of the crop.
ImageBuffer channelsFor(const std::vector<std::string>& channels, const PixelRect& crop, int xres, int yres, int y0,
                        int y1, const float* rgba, const float* depth) {
  ImageBuffer out;
  out.width = crop.width(), out.height = y1 - y0;
  out.channels = channels;
  out.x = crop.x0;
  out.y = y0;
  out.fullWidth = xres;
  out.fullHeight = yres;
  const size_t pixels = size_t(out.width) * size_t(out.height);
  if (channels == std::vector<std::string>{"R", "G", "B", "A"}) {  // the usual: a copy
    out.pixels.assign(rgba, rgba + pixels * 4);
    return out;
  }
  out.pixels.resize(pixels * channels.size());
  for (size_t c = 0; c < channels.size(); ++c) {
    const std::string& name = channels[c];
    const int k = name == "R" ? 0 : name == "G" ? 1 : name == "B" ? 2 : name == "A" ? 3 : -1;
    for (size_t p = 0; p < pixels; ++p)
      out.pixels[p * channels.size() + c] = k >= 0 ? rgba[p * 4 + size_t(k)] : depth ? depth[p] : 0.0f;
  }
  return out;
}

// The matrices a depth map keeps: camera from world, and from world to the
// image's [-1, 1] square (x right, y up), the screen window included.
void depthMapMatrices(const Options& options, DepthMap& map) {
  const Camera camera(options);
  const glm::vec3 origin = camera.rasterFromCamera({0.0f, 0.0f, 1.0f});
  const double sx = 2.0 * camera.xScale() / camera.xResolution(), ox = 2.0 * origin.x / camera.xResolution() - 1.0;
  const double sy = -2.0 * camera.yScale() / camera.yResolution(), oy = 1.0 - 2.0 * origin.y / camera.yResolution();
  glm::dmat4 screenFromCamera(0.0);  // glm: [column][row]
  screenFromCamera[0][0] = sx;
  screenFromCamera[1][1] = sy;
  if (camera.perspective()) {
    screenFromCamera[2][0] = ox;
    screenFromCamera[2][1] = oy;
    screenFromCamera[2][3] = 1.0;  // w = z
  } else {
    screenFromCamera[3][0] = ox;
    screenFromCamera[3][1] = oy;
    screenFromCamera[3][3] = 1.0;
  }
  screenFromCamera[2][2] = 1.0;
  const glm::dmat4 screenFromWorld = screenFromCamera * options.cameraFromWorld;
  for (int k = 0; k < 16; ++k) {
    map.worldToCamera[size_t(k)] = float((&options.cameraFromWorld[0][0])[k]);
    map.worldToScreen[size_t(k)] = float((&screenFromWorld[0][0])[k]);
  }
}

}  // namespace

DisplayStreams::DisplayStreams(const Options& options, int frame, const std::string& overridePath, int xResolution,
                               int yResolution, const PixelRect& crop, DiagnosticSink& sink, Writer writer)
    : xres_(xResolution), yres_(yResolution), crop_(crop) {
  std::vector<DisplaySpec> displays = options.displays;
  if (displays.empty()) displays.push_back({"ri.tif", "file", "rgba", {}});
  if (!overridePath.empty()) displays = {{overridePath, "file", displays.front().mode, displays.front().params}};
  for (const DisplaySpec& display : displays) {
    Display d;
    d.path = expandFrameNumber(display.name, frame);
    d.mode = display.mode;
    d.channels = channelNamesForMode(display.mode);
    if (display.type == "framebuffer")
      sink.warnOnce("framebuffer", {}, "Display",
                    "no framebuffer device here: writing " + quote(d.path) + " as an image file instead");
    if (display.type == "zfile" || display.type == "shadow") {
      d.depthMap = true;
      d.shadowTexture = display.type == "shadow";
      d.map.width = xResolution;
      d.map.height = yResolution;
      d.map.depth.assign(size_t(xResolution) * size_t(yResolution), std::numeric_limits<float>::infinity());
      depthMapMatrices(options, d.map);
      displays_.push_back(std::move(d));
      continue;
    }
    ImageBuffer header;
    header.width = crop.width();
    header.height = crop.height();
    header.x = crop.x0;
    header.y = crop.y0;
    header.fullWidth = xResolution;
    header.fullHeight = yResolution;
    header.channels = d.channels;
    const ImageFormat format = imageFormatFor(display.type, d.path);
    // OpenEXR holds the linear floats; integer formats follow Quantize.
    const bool floats = format == ImageFormat::OpenEXR;
    const QuantizeSpec none{0, 0, 0, 0};
    d.stream = std::make_unique<ImageStream>(
        d.path, format, header,
        quantizeForChannels(d.channels, floats ? none : options.colorQuantize, floats ? none : options.depthQuantize),
        imageWriteOptionsFrom(display.params));
    displays_.push_back(std::move(d));
  }
  if (writer == Writer::OwnThread) writer_ = std::thread([this] { writeLoop(); });
}

DisplayStreams::~DisplayStreams() { stop(); }

void DisplayStreams::stop() {
  {
    std::lock_guard lock(mutex_);
    finished_ = true;
  }
  changed_.notify_all();
  if (writer_.joinable()) writer_.join();
}

void DisplayStreams::rows(int y0, int y1, const float* rgba, const float* depth) {
  if (!writer_.joinable()) {  // Writer::Caller
    if (error_) return;
    const auto start = std::chrono::steady_clock::now();
    try {
      write(y0, y1, rgba, depth);
    } catch (...) {
      error_ = std::current_exception();
      return;
    }
    if (observer_) observer_(Event::Wrote, start, std::chrono::steady_clock::now());
    return;
  }
  const size_t pixels = size_t(crop_.width()) * size_t(std::max(0, y1 - y0));
  Chunk chunk;
  {
    std::lock_guard lock(mutex_);
    if (!spare_.empty()) {
      chunk = std::move(spare_.back());
      spare_.pop_back();
    }
  }
  chunk.y0 = y0, chunk.y1 = y1;
  chunk.rgba.assign(rgba, rgba + pixels * 4);
  if (depth)
    chunk.depth.assign(depth, depth + pixels);
  else
    chunk.depth.clear();
  std::unique_lock lock(mutex_);
  auto room = [&] { return !wroteBand_ || queue_.size() < kMaxQueuedChunks || error_; };
  if (!room()) {
    const auto start = std::chrono::steady_clock::now();
    changed_.wait(lock, room);
    if (observer_) observer_(Event::WaitedForWriter, start, std::chrono::steady_clock::now());
  }
  if (error_) return;  // commit() reports it
  queue_.push_back(std::move(chunk));
  lock.unlock();
  changed_.notify_all();
}

void DisplayStreams::writeLoop() {
  for (;;) {
    Chunk chunk;
    {
      std::unique_lock lock(mutex_);
      changed_.wait(lock, [&] { return !queue_.empty() || finished_; });
      if (queue_.empty()) return;
      chunk = std::move(queue_.front());
      queue_.pop_front();
      // The bands waiting behind it go in the same write, up to a bound: a
      // writer whose format compresses blocks of rows on several threads
      // (OpenEXR) gets several blocks at once. The file's bytes are the
      // same either way.
      while (!queue_.empty() && queue_.front().y0 == chunk.y1 &&
             queue_.front().depth.empty() == chunk.depth.empty() &&
             queue_.front().y1 - chunk.y0 <= kMaxRowsPerWrite) {
        Chunk& next = queue_.front();
        chunk.rgba.insert(chunk.rgba.end(), next.rgba.begin(), next.rgba.end());
        chunk.depth.insert(chunk.depth.end(), next.depth.begin(), next.depth.end());
        chunk.y1 = next.y1;
        spare_.push_back(std::move(next));
        queue_.pop_front();
      }
    }
    changed_.notify_all();
    try {
      const auto start = std::chrono::steady_clock::now();
      write(chunk.y0, chunk.y1, chunk.rgba.data(), chunk.depth.empty() ? nullptr : chunk.depth.data());
      if (observer_) observer_(Event::Wrote, start, std::chrono::steady_clock::now());
      std::lock_guard lock(mutex_);
      wroteBand_ = true;
      if (spare_.size() < kMaxQueuedChunks) spare_.push_back(std::move(chunk));
    } catch (...) {
      std::lock_guard lock(mutex_);
      error_ = std::current_exception();
      queue_.clear();
      changed_.notify_all();
      return;
    }
  }
}

void DisplayStreams::write(int y0, int y1, const float* rgba, const float* depth) {
  for (Display& d : displays_) {
    if (d.depthMap) {
      if (!depth) continue;
      const size_t w = size_t(crop_.width());
      for (int y = y0; y < y1; ++y)
        std::copy_n(depth + size_t(y - y0) * w, w, &d.map.depth[size_t(y) * size_t(d.map.width) + size_t(crop_.x0)]);
      continue;
    }
    d.stream->write(channelsFor(d.channels, crop_, xres_, yres_, y0, y1, rgba, depth));
  }
}

std::vector<std::string> DisplayStreams::commit() {
  stop();
  if (error_) std::rethrow_exception(error_);
  std::vector<std::string> written;
  for (Display& d : displays_) {
    if (d.depthMap) {
      std::string error;
      if (!textureModule().writeDepthMap(d.map, d.path, d.shadowTexture, &error)) throw std::runtime_error(error);
    } else {
      d.stream->commit();
    }
    written.push_back(d.path);
  }
  return written;
}

std::vector<std::string> writeDisplays(const FilmImage& image, const Options& options, int frame,
                                       const std::string& overridePath, DiagnosticSink& sink) {
  DisplayStreams streams(options, frame, overridePath, image.xResolution, image.yResolution, image.crop, sink,
                         DisplayStreams::Writer::Caller);
  if (image.crop.height() > 0)
    streams.rows(image.crop.y0, image.crop.y1, image.rgba.data(), image.depth.empty() ? nullptr : image.depth.data());
  return streams.commit();
}

}  // namespace reyes
