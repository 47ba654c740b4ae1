#pragma once
// Writes a frame's Display requests: each display's channels (by its mode),
// quantized as the Quantize options say, through core/io.
#include <string>
#include <vector>

#include "core/film/film.h"
#include "core/scene/options.h"
#include "core/util/diagnostics.h"

namespace reyes {

// Returns the files written. `overridePath` (may be empty) replaces every
// display with one file of the primary display's mode. Throws on a write error.
std::vector<std::string> writeDisplays(const FilmImage& image, const Options& options, int frame,
                                       const std::string& overridePath, DiagnosticSink& sink);

}  // namespace reyes
