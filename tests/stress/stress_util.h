#pragma once
// Helpers shared by the numerical stress cases: render RIB text, read pixels,
// and compare images. Every case asserts something about the image or the run.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "core/render/render_rib.h"

namespace reyes::stress {

// One rendered frame with what the run reported.
struct Rendered {
  FilmImage image;
  RenderStats stats;
  std::vector<Diagnostic> diagnostics;
  int warnings = 0, errors = 0;

  int width() const { return image.crop.width(); }
  int height() const { return image.crop.height(); }
  float channel(int x, int y, int c) const { return image.rgba[(size_t(y) * width() + x) * 4 + c]; }
  float alpha(int x, int y) const { return channel(x, y, 3); }
  // The diagnostics whose message contains `text`.
  int count(const std::string& text) const {
    return int(std::count_if(diagnostics.begin(), diagnostics.end(),
                             [&](const Diagnostic& d) { return d.message.find(text) != std::string::npos; }));
  }
};

inline Rendered render(const std::string& rib, int threads = 2) {
  DiagnosticSink sink;
  RibRenderResult r = renderRibText(rib, sink, threads);
  Rendered out;
  out.diagnostics = sink.all();
  out.warnings = sink.warningCount();
  out.errors = sink.errorCount();
  EXPECT_TRUE(r.readable);
  EXPECT_EQ(r.frames.size(), 1u) << rib;
  if (!r.frames.empty()) {
    out.image = std::move(r.frames[0].image);
    out.stats = r.frames[0].stats;
  }
  return out;
}

// Number of channel values that are NaN or Inf.
inline int nonFiniteValues(const FilmImage& image) {
  return int(std::count_if(image.rgba.begin(), image.rgba.end(), [](float v) { return !std::isfinite(v); }));
}

inline double meanAlpha(const FilmImage& image) {
  double sum = 0;
  for (size_t k = 3; k < image.rgba.size(); k += 4) sum += image.rgba[k];
  return sum / double(image.rgba.size() / 4);
}

// The largest absolute difference of any channel of any pixel.
inline double maxDifference(const FilmImage& a, const FilmImage& b) {
  EXPECT_EQ(a.rgba.size(), b.rgba.size());
  double worst = 0;
  for (size_t k = 0; k < std::min(a.rgba.size(), b.rgba.size()); ++k)
    worst = std::max(worst, double(std::abs(a.rgba[k] - b.rgba[k])));
  return worst;
}

inline double meanDifference(const FilmImage& a, const FilmImage& b) {
  double sum = 0;
  for (size_t k = 0; k < std::min(a.rgba.size(), b.rgba.size()); ++k) sum += std::abs(a.rgba[k] - b.rgba[k]);
  return sum / double(std::max<size_t>(1, a.rgba.size()));
}

inline std::string fmt(double v) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.17g", v);
  return buffer;
}

}  // namespace reyes::stress
