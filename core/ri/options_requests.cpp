// Frame options: camera, image, display and renderer limits. They may change
// only outside the world block; FrameBegin/FrameEnd save and restore them.
#include <algorithm>
#include <cfloat>
#include <cmath>

#include "core/ri/context.h"
#include "core/ri/number_format.h"
#include "core/ri/request_args.h"
#include "core/util/quote.h"

namespace reyes {

namespace {
constexpr int kMaxResolution = 32768;
constexpr long long kMaxPixels = 1LL << 27;
constexpr int kMaxPixelSamples = 256;
constexpr int kMaxSamplePatterns = 16384;

float toFloat(double x) { return float(glm::clamp(x, double(-FLT_MAX), double(FLT_MAX))); }
}  // namespace

// Format xresolution yresolution pixelaspectratio
void RiContext::format(RequestArgs& args) {
  const auto v = args.numbers<3>();
  args.expectEnd();
  for (int i = 0; i < 2; ++i)
    if (v[i] != std::floor(v[i])) args.fail("resolution " + formatNumber(v[i]) + " is not an integer; ignored");
  double x = v[0], y = v[1];
  if (x <= 0 || y <= 0)
    args.fail("resolution " + formatNumber(x) + "x" + formatNumber(y) + " is not positive; ignored");
  if (x > kMaxResolution || y > kMaxResolution || x * y > double(kMaxPixels))
    args.fail("resolution " + formatNumber(x) + "x" + formatNumber(y) + " is too large (at most " +
              std::to_string(kMaxResolution) + " per side and " + std::to_string(kMaxPixels) +
              " pixels); ignored");
  if (v[2] == 0) args.fail("pixel aspect ratio 0; ignored");
  options_.xResolution = int(x);
  options_.yResolution = int(y);
  // The RI specification: a negative pixel aspect ratio asks for the default.
  options_.pixelAspectRatio = v[2] < 0 ? 1.0f : toFloat(v[2]);
}

// FrameAspectRatio ratio
void RiContext::frameAspectRatio(RequestArgs& args) {
  double ratio = args.number();
  args.expectEnd();
  if (!(ratio > 0)) args.fail("the frame aspect ratio must be positive, got " + formatNumber(ratio));
  options_.frameAspectRatio = toFloat(ratio);
}

// ScreenWindow left right bottom top
void RiContext::screenWindow(RequestArgs& args) {
  const auto v = args.numbers<4>();
  args.expectEnd();
  if (v[0] == v[1] || v[2] == v[3]) args.fail("the screen window is empty; ignored");
  options_.screenWindow = std::vector<float>{toFloat(v[0]), toFloat(v[1]), toFloat(v[2]), toFloat(v[3])};
}

// CropWindow xmin xmax ymin ymax (NDC, clamped to [0, 1])
void RiContext::cropWindow(RequestArgs& args) {
  auto v = args.numbers<4>();
  args.expectEnd();
  for (double& x : v) x = glm::clamp(x, 0.0, 1.0);
  if (!(v[0] < v[1]) || !(v[2] < v[3])) args.fail("the crop window is empty; ignored");
  for (int i = 0; i < 4; ++i) options_.cropWindow[i] = float(v[i]);
}

// Projection "perspective" "fov" f | "orthographic"
void RiContext::projection(RequestArgs& args) {
  std::string name = args.choice("projection", {"perspective", "orthographic"});
  ParamList params = args.params();
  double fov = 90;
  if (name == "perspective") {
    fov = params.getFloat("fov", 90);
    if (!(fov > 0 && fov < 180)) args.fail("fov must be between 0 and 180 degrees, got " + formatNumber(fov));
  }
  warnUnusedParams(params, args.name(), "Projection " + quote(name), sink_);
  options_.projection = name;
  options_.fov = float(fov);
  // The RI specification: what was current becomes part of the screen
  // transformation, which Options cannot hold, and camera space starts here.
  if (ctm_ != glm::dmat4(1.0))
    sink_.warning(args.loc(), args.name(),
                  "the transformation given before Projection is dropped (write camera transformations after it)");
  ctm_ = glm::dmat4(1.0);
  ctmMotion_ = {};
}

// Clipping near far
void RiContext::clipping(RequestArgs& args) {
  const auto v = args.numbers<2>();
  args.expectEnd();
  if (!(v[0] >= 1e-10) || !(v[1] > v[0]))
    args.fail("expected 1e-10 <= near < far, got near " + formatNumber(v[0]) + " and far " + formatNumber(v[1]));
  options_.nearClip = toFloat(v[0]);
  options_.farClip = toFloat(v[1]);
}

// Shutter opentime closetime
void RiContext::shutter(RequestArgs& args) {
  const auto v = args.numbers<2>();
  args.expectEnd();
  if (v[1] < v[0]) args.fail("the shutter closes before it opens; ignored");
  options_.shutterOpen = toFloat(v[0]);
  options_.shutterClose = toFloat(v[1]);
}

// DepthOfField fstop focallength focaldistance, or no arguments: a pinhole.
void RiContext::depthOfField(RequestArgs& args) {
  if (args.atEnd()) {
    options_.fStop = INFINITY;
    return;
  }
  const auto v = args.numbers<3>();
  args.expectEnd();
  if (!(v[0] > 0)) args.fail("the f-stop must be positive, got " + formatNumber(v[0]) + "; ignored");
  if (!(v[1] > 0) || !std::isfinite(v[1]))
    args.fail("the focal length must be positive, got " + formatNumber(v[1]) + "; ignored");
  if (!(v[2] > 0) || !std::isfinite(v[2]))
    args.fail("the focal distance must be positive, got " + formatNumber(v[2]) + "; ignored");
  options_.fStop = toFloat(v[0]);
  options_.focalLength = toFloat(v[1]);
  options_.focalDistance = toFloat(v[2]);
}

// PixelSamples xsamples ysamples
void RiContext::pixelSamples(RequestArgs& args) {
  const auto v = args.numbers<2>();
  args.expectEnd();
  for (double s : v)
    if (!(s >= 1 && s <= kMaxPixelSamples))
      args.fail("samples per pixel must be between 1 and " + std::to_string(kMaxPixelSamples) + ", got " +
                formatNumber(s));
  options_.xSamples = int(std::lround(v[0]));
  options_.ySamples = int(std::lround(v[1]));
}

// PixelFilter "name" xwidth ywidth
void RiContext::pixelFilter(RequestArgs& args) {
  std::string name = args.choice("filter", {"box", "triangle", "catmull-rom", "separable-catmull-rom", "gaussian",
                                            "sinc", "mitchell"});
  const auto width = args.numbers<2>();
  args.expectEnd();
  for (double w : width)
    if (!(w > 0 && w <= 64)) args.fail("filter widths must be in (0, 64], got " + formatNumber(w));
  options_.filter = name;
  options_.filterXWidth = float(width[0]);
  options_.filterYWidth = float(width[1]);
}

// Exposure gain gamma
void RiContext::exposure(RequestArgs& args) {
  const auto v = args.numbers<2>();
  args.expectEnd();
  if (!(v[0] >= 0)) args.fail("the exposure gain must not be negative");
  if (!(v[1] > 0)) args.fail("the exposure gamma must be positive");
  options_.exposureGain = toFloat(v[0]);
  options_.exposureGamma = toFloat(v[1]);
}

// Quantize "rgba"|"z" one min max ditheramplitude
void RiContext::quantize(RequestArgs& args) {
  std::string type = args.choice("quantize type", {"rgba", "z"});
  const auto v = args.numbers<4>();
  args.expectEnd();
  if (v[0] < 0 || v[3] < 0) args.fail("one and the dither amplitude must not be negative");
  if (v[1] > v[2]) args.fail("min is above max; ignored");
  QuantizeSpec q{toFloat(v[0]), toFloat(v[1]), toFloat(v[2]), toFloat(v[3])};
  (type == "rgba" ? options_.colorQuantize : options_.depthQuantize) = q;
}

// Display "name" "type" "mode" ...parameterlist...   A name starting with '+'
// adds a display; any other replaces the list.
void RiContext::display(RequestArgs& args) {
  DisplaySpec spec;
  spec.name = args.string("a display name");
  spec.type = args.string("a display type");
  spec.mode = args.string("a display mode");
  spec.params = args.params(UndeclaredParams::InferType);
  bool add = !spec.name.empty() && spec.name[0] == '+';
  if (add) spec.name.erase(0, 1);
  if (spec.name.empty()) args.fail("empty display name");
  if (spec.mode.empty()) args.fail("empty display mode");
  if (!add) options_.displays.clear();
  options_.displays.push_back(std::move(spec));
}

// Hider "type" ...parameterlist...
void RiContext::hider(RequestArgs& args) {
  std::string type = args.string("a hider type");
  ParamList params = args.params(UndeclaredParams::InferType);
  if (type.empty()) args.fail("empty hider type");
  options_.hider = type;
  options_.hiderParams = std::move(params);
}

// RelativeDetail scale
void RiContext::relativeDetail(RequestArgs& args) {
  double detail = args.number();
  args.expectEnd();
  if (!(detail > 0)) args.fail("the relative detail must be positive");
  options_.relativeDetail = toFloat(detail);
}

namespace {

DeclarationTable optionDeclarations(const std::string& name) {
  DeclarationTable table{DeclarationTable::Empty{}};
  auto add = [&](const char* param, const char* declaration) {
    std::string ignored;
    table.declare(param, *parseDeclaration(declaration, &ignored));
  };
  if (name == "limits") {
    add("bucketsize", "uniform integer[2]");
    add("gridsize", "uniform integer");
    add("eyesplits", "uniform integer");
    add("texturememory", "uniform integer");
    add("othreshold", "uniform color");
    add("zthreshold", "uniform color");
  } else if (name == "searchpath") {
    for (const char* kind : {"shader", "texture", "archive", "procedural", "display", "resource"})
      add(kind, "uniform string");
  } else if (name == "sampling") {
    add("pattern", "uniform string");
    add("seed", "uniform integer");
    add("patterns", "uniform integer");
  } else if (name == "statistics") {
    add("endofframe", "uniform integer");
    add("filename", "uniform string");
    add("xmlfilename", "uniform string");
  }
  return table;
}

}  // namespace

// Option "name" ...parameterlist...
//   Option "limits" "bucketsize" [w h] "gridsize" n "eyesplits" n
//   Option "sampling" "pattern" "cmj"|"jittered"|"random"|"sobol" "seed" n "patterns" n
//   Option "user" "type name" value ...
void RiContext::option(RequestArgs& args) {
  std::string name = args.string("an option name");
  DeclarationTable known = optionDeclarations(name);
  ParamList params = args.params(UndeclaredParams::InferType, &known);
  if (name == "limits") {
    // Read and check all before changing anything.
    std::vector<double> bucket = params.getNumbers("bucketsize", 2, {double(options_.bucketWidth),
                                                                     double(options_.bucketHeight)});
    double gridSize = params.getFloat("gridsize", options_.gridSize);
    double eyeSplits = params.getFloat("eyesplits", options_.eyeSplits);
    const Param* where = params.find("bucketsize");
    if (bucket[0] < 1 || bucket[1] < 1 || bucket[0] > 4096 || bucket[1] > 4096)
      args.fail(where ? where->loc : args.loc(), "bucket sizes must be between 1 and 4096");
    if (gridSize < 1 || gridSize > (1 << 24))
      args.fail(params.find("gridsize")->loc, "the grid size must be between 1 and 16777216");
    if (eyeSplits < 0 || eyeSplits > 1000)
      args.fail(params.find("eyesplits")->loc, "eye splits must be between 0 and 1000");
    const double textureMemory = params.getFloat("texturememory", double(options_.textureMemoryKiB));
    if (!(textureMemory >= 1024 && textureMemory <= double(int64_t(1) << 40)))
      args.fail(params.find("texturememory")->loc, "the texture memory must be between 1024 and 2^40 KiB");
    options_.bucketWidth = int(bucket[0]);
    options_.bucketHeight = int(bucket[1]);
    options_.gridSize = int(gridSize);
    options_.eyeSplits = int(eyeSplits);
    options_.textureMemoryKiB = int64_t(textureMemory);
    params.find("othreshold");
    params.find("zthreshold");
  } else if (name == "sampling") {
    const double seed = params.getFloat("seed", double(options_.sampleSeed));
    if (!(seed >= 0 && seed <= 4294967295.0))
      args.fail(params.find("seed")->loc, "the sampling seed must be between 0 and 4294967295");
    const double patterns = params.getFloat("patterns", double(options_.samplePatterns));
    if (!(patterns >= 0 && patterns <= kMaxSamplePatterns))
      args.fail(params.find("patterns")->loc,
                "the number of sample patterns must be between 0 (automatic) and " + std::to_string(kMaxSamplePatterns));
    if (const Param* p = params.find("pattern")) {
      const std::string pattern = params.getString("pattern", "");
      if (std::optional<SampleKind> kind = sampleKindNamed(pattern)) {
        options_.samplePattern = *kind;
      } else {
        std::string known;
        for (auto& [n, k] : sampleKindNames()) known += std::string(known.empty() ? "" : ", ") + "\"" + std::string(n) + "\"";
        sink_.warning(p->loc, args.name(),
                      "unknown sample pattern " + quote(pattern) + " (known: " + known + "); keeping \"" +
                          std::string(nameOf(options_.samplePattern)) + "\"");
      }
    }
    options_.sampleSeed = uint32_t(seed);
    options_.samplePatterns = uint32_t(patterns);
  } else if (name == "searchpath") {
    for (const Param& p : params.params()) {
      p.used = true;
      if (p.name == "archive" && p.strings.size() == 1) {
        options_.archiveSearchPath = expandSearchPath(p.strings[0], options_.archiveSearchPath);
      } else if (p.name == "procedural" && p.strings.size() == 1) {
        options_.proceduralSearchPath = expandSearchPath(p.strings[0], options_.proceduralSearchPath);
      } else if (p.name == "texture" && p.strings.size() == 1) {
        options_.textureSearchPath = expandSearchPath(p.strings[0], options_.textureSearchPath);
      } else if (p.name == "shader" && p.strings.size() == 1) {
        // "&" is the path before this request.
        std::string path = p.strings[0], previous = options_.shaderSearchPath.empty() ? "&" : options_.shaderSearchPath;
        for (size_t at = path.find('&'); at != std::string::npos; at = path.find('&', at + previous.size()))
          path.replace(at, 1, previous);
        options_.shaderSearchPath = path;
      } else {
        infoOnce("Option searchpath " + p.name, args.loc(), args.name(),
                 "searchpath " + quote(p.name) + " is not supported; ignored");
      }
    }
  } else if (name == "user") {
    // Any names and types; a name set again replaces its value.
    std::vector<Param>& user = options_.user.params();
    for (const Param& p : params.params()) {
      p.used = true;
      auto same = std::find_if(user.begin(), user.end(), [&](const Param& q) { return q.name == p.name; });
      if (same != user.end())
        *same = p;
      else
        user.push_back(p);
    }
  } else if (name == "statistics") {
    // Statistics are not kept yet.
    for (const Param& p : params.params()) p.used = true;
    infoOnce("Option " + name, args.loc(), args.name(), quote(name) + " is not supported; ignored");
  } else {
    sink_.warnOnce("Option " + name, args.loc(), args.name(), "unknown option " + quote(name) + "; ignored");
    for (const Param& p : params.params()) p.used = true;
  }
  warnUnusedParams(params, args.name(), "Option " + quote(name), sink_);
}

}  // namespace reyes
