#pragma once
// Frame options (RiFormat, RiProjection, RiPixelSamples, RiDisplay, ...).
#include <cmath>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "core/scene/params.h"
#include "core/scene/sample_kind.h"

namespace reyes {

class ImagerShader;  // core/shading/shader.h

struct DisplaySpec {
  std::string name;  // file name (frame number not yet expanded), leading '+' removed
  std::string type;  // "file", "tiff", "openexr", "png", "framebuffer", ...
  std::string mode;  // "rgb", "rgba", "z", "rgbaz", "a", "rgbz"
  ParamList params;
};

struct QuantizeSpec {
  float one = 255, min = 0, max = 255, ditherAmplitude = 0.5f;  // one == 0: floats
};

struct Options {
  int xResolution = 640, yResolution = 480;
  float pixelAspectRatio = 1;
  std::optional<float> frameAspectRatio;
  // left, right, bottom, top; unset: derived from the frame aspect ratio.
  std::optional<std::vector<float>> screenWindow;
  float cropWindow[4] = {0, 1, 0, 1};  // xmin, xmax, ymin, ymax (NDC)

  std::string projection = "orthographic";   // "perspective" or "orthographic"
  float fov = 90;                            // degrees, perspective only
  float nearClip = 1e-10f, farClip = 1e30f;  // RI_EPSILON, RI_INFINITY
  float shutterOpen = 0, shutterClose = 0;
  // DepthOfField fstop focallength focaldistance; an infinite f-stop (the
  // default, and DepthOfField with no arguments) is a pinhole.
  float fStop = INFINITY, focalLength = 0, focalDistance = 0;
  // Set at WorldEnd: some primitive of the world moves (a motion block or a
  // moving transformation). Without it a frame takes no time samples.
  bool motionBlocks = false;

  int xSamples = 2, ySamples = 2;
  // Option "sampling" "pattern" and "seed": which pattern places the samples,
  // and a seed mixed into the per-pixel scrambling (0 keeps the frame's own).
  SampleKind samplePattern = SampleKind::CorrelatedMultiJitter;
  uint32_t sampleSeed = 0;
  // Option "sampling" "patterns": how many scrambled patterns the pixels
  // choose from; 0: SamplePattern::patternsFor() decides.
  uint32_t samplePatterns = 0;
  std::string filter = "gaussian";
  float filterXWidth = 2, filterYWidth = 2;
  float exposureGain = 1, exposureGamma = 1;
  QuantizeSpec colorQuantize;              // "rgba"
  QuantizeSpec depthQuantize{0, 0, 0, 0};  // "z": floats
  std::vector<DisplaySpec> displays;       // first is the primary
  std::string hider = "hidden";
  ParamList hiderParams;

  // Option "searchpath" "shader": where Surface and LightSource look for
  // compiled or source shaders (empty: the RIB's directory, then the standard library).
  std::string shaderSearchPath;
  // Imager: run on every pixel of the filtered image, before exposure; null: none.
  std::shared_ptr<const ImagerShader> imager;

  int bucketWidth = 16, bucketHeight = 16;  // Option "limits" "bucketsize"
  int gridSize = 256;                       // Option "limits" "gridsize": max micropolygons per grid
  int eyeSplits = 10;                       // Option "limits" "eyesplits"
  float relativeDetail = 1;
  // Option "searchpath" "archive", expanded (expandSearchPath): where a
  // relative ReadArchive path is looked for, in order; "" is the including
  // file's directory. Empty: that alone.
  std::vector<std::string> archiveSearchPath;
  // Option "searchpath" "texture", expanded likewise ("" is the RIB's
  // directory; empty: that alone), and Option "limits" "texturememory" (KiB).
  std::vector<std::string> textureSearchPath;
  // Option "searchpath" "procedural", expanded likewise: where Procedural
  // "DynamicLoad" looks for a plug-in.
  std::vector<std::string> proceduralSearchPath;
  int64_t textureMemoryKiB = 256 * 1024;
  // Option "user": values a shader reads with option("user:NAME", v), as given.
  ParamList user;
  // The transform current at WorldBegin: depth maps record it (Display
  // "zfile" and "shadow").
  glm::dmat4 cameraFromWorld{1.0};
};

}  // namespace reyes
