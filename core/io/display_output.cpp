#include "core/io/display_output.h"

#include "core/film/frame_name.h"
#include "core/io/image_buffer.h"
#include "core/io/image_format.h"
#include "core/io/image_writer.h"
#include "core/io/quantize.h"

namespace reyes {

namespace {

ImageBuffer channelsFor(const FilmImage& image, const std::string& mode) {
  ImageBuffer out(image.crop.width(), image.crop.height(), channelNamesForMode(mode));
  out.x = image.crop.x0;
  out.y = image.crop.y0;
  out.fullWidth = image.xResolution;
  out.fullHeight = image.yResolution;
  const size_t pixels = size_t(out.width) * size_t(out.height);
  for (size_t c = 0; c < out.channels.size(); ++c) {
    const std::string& name = out.channels[c];
    const int rgba = name == "R" ? 0 : name == "G" ? 1 : name == "B" ? 2 : name == "A" ? 3 : -1;
    for (size_t p = 0; p < pixels; ++p) {
      float v = 0;
      if (rgba >= 0)
        v = image.rgba[p * 4 + size_t(rgba)];
      else if (!image.depth.empty())
        v = image.depth[p];
      out.pixels[p * out.channels.size() + c] = v;
    }
  }
  return out;
}

}  // namespace

std::vector<std::string> writeDisplays(const FilmImage& image, const Options& options, int frame,
                                       const std::string& overridePath, DiagnosticSink& sink) {
  std::vector<DisplaySpec> displays = options.displays;
  if (displays.empty()) displays.push_back({"ri.tif", "file", "rgba", {}});
  if (!overridePath.empty()) displays = {{overridePath, "file", displays.front().mode, displays.front().params}};

  std::vector<std::string> written;
  for (const DisplaySpec& display : displays) {
    const std::string path = expandFrameNumber(display.name, frame);
    if (display.type == "framebuffer")
      sink.warnOnce("framebuffer", {}, "Display",
                    "no framebuffer device here: writing \"" + path + "\" as an image file instead");
    const ImageBuffer buffer = channelsFor(image, display.mode);
    // OpenEXR holds the linear floats; integer formats follow Quantize.
    const bool floats = imageFormatFor(display.type, path) == ImageFormat::OpenEXR;
    const QuantizeSpec none{0, 0, 0, 0};
    writeImage(path, display.type, buffer,
               quantizeForChannels(buffer.channels, floats ? none : options.colorQuantize,
                                   floats ? none : options.depthQuantize),
               imageWriteOptionsFrom(display.params));
    written.push_back(path);
  }
  return written;
}

}  // namespace reyes
