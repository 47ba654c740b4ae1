#pragma once
// RiImager: an imager shader runs on the filtered image, one row of pixels
// at a time, before exposure and quantization (RISpec 3.2, section 4.1.3).
// It sees P = (x + 0.5, y + 0.5, 0), the pixel's centre in raster space; Ci,
// the premultiplied colour; Oi = alpha = the pixel's alpha. What it leaves in
// Ci and alpha is the pixel (Oi is not stored: the image has one alpha).
#include "core/util/diagnostics.h"

namespace reyes {

class ImagerShader;

// rgba: `width` pixels (4 floats each) of row y, starting at column x0. The
// shader's run-time errors go to `sink` if given.
void applyImager(const ImagerShader& imager, int x0, int y, int width, float* rgba, DiagnosticSink* sink);

}  // namespace reyes
