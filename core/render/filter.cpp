#include "core/render/filter.h"

#include <cmath>
#include <stdexcept>

#include "core/util/quote.h"

namespace reyes {

namespace {

enum class Kind { Box, Triangle, Gaussian, CatmullRom, SeparableCatmullRom, Sinc, Mitchell };

Kind kindOf(const std::string& name) {
  if (name == "box") return Kind::Box;
  if (name == "triangle") return Kind::Triangle;
  if (name == "gaussian") return Kind::Gaussian;
  if (name == "catmull-rom") return Kind::CatmullRom;
  if (name == "separable-catmull-rom") return Kind::SeparableCatmullRom;
  if (name == "sinc") return Kind::Sinc;
  if (name == "mitchell") return Kind::Mitchell;
  throw std::invalid_argument("unknown pixel filter " + quote(name));
}

// One-dimensional profiles over t = |x| / radius in [0, 1].
float catmullRom1D(float x) {  // x in [0, 2]
  x = std::abs(x);
  if (x < 1) return 1.5f * x * x * x - 2.5f * x * x + 1;
  if (x < 2) return -0.5f * x * x * x + 2.5f * x * x - 4 * x + 2;
  return 0;
}

float mitchell1D(float x) {  // B = C = 1/3, x in [0, 2]
  const float B = 1.0f / 3, C = 1.0f / 3;
  x = std::abs(x);
  if (x < 1) return ((12 - 9 * B - 6 * C) * x * x * x + (-18 + 12 * B + 6 * C) * x * x + (6 - 2 * B)) / 6;
  if (x < 2)
    return ((-B - 6 * C) * x * x * x + (6 * B + 30 * C) * x * x + (-12 * B - 48 * C) * x + (8 * B + 24 * C)) / 6;
  return 0;
}

float profile(Kind kind, float x, float width) {
  const float radius = 0.5f * width;
  if (std::abs(x) >= radius) return 0;
  switch (kind) {
    case Kind::Box:
      return 1;
    case Kind::Triangle:
      return 1 - std::abs(x) / radius;
    case Kind::Gaussian: {
      const float t = 2 * x / width;  // RI: exp(-2 (2x/w)^2)
      return std::exp(-2 * t * t);
    }
    case Kind::SeparableCatmullRom:
      return catmullRom1D(x * 4 / width);
    case Kind::Mitchell:
      return mitchell1D(x * 4 / width);
    case Kind::Sinc: {
      // The RI spec's sinc with a cosine window reaching zero at the support's edge.
      if (x == 0) return 1;
      const float px = float(M_PI) * x;
      return std::cos(0.5f * float(M_PI) * x / radius) * std::sin(px) / px;
    }
    case Kind::CatmullRom:
      return 0;  // radial, see evaluate()
  }
  return 0;
}

}  // namespace

const std::vector<std::string>& PixelFilter::names() {
  static const std::vector<std::string> all = {"box",  "triangle", "gaussian", "catmull-rom", "separable-catmull-rom",
                                               "sinc", "mitchell"};
  return all;
}

PixelFilter::PixelFilter(const std::string& name, float xWidth, float yWidth)
    : name_(name),
      xWidth_(xWidth),
      yWidth_(yWidth),
      xRadius_(0.5f * xWidth),
      yRadius_(0.5f * yWidth),
      xInvRadius_(2.0f / xWidth),
      yInvRadius_(2.0f / yWidth) {
  const Kind kind = kindOf(name);
  if (!(xWidth > 0) || !(yWidth > 0) || !std::isfinite(xWidth) || !std::isfinite(yWidth) || xWidth > 64 || yWidth > 64)
    throw std::invalid_argument("pixel filter widths must be in (0, 64]");
  constexpr int kTableSize = 1025;
  if (kind == Kind::CatmullRom) {
    // The RI spec's catmull-rom is radial: f(r) with r in [0, 2] over the support.
    separable_ = false;
    radialTable_.resize(kTableSize);
    for (int i = 0; i < kTableSize; ++i) {
      const float r2 = float(i) / float(kTableSize - 1);
      radialTable_[i] = catmullRom1D(2 * std::sqrt(r2));
    }
    return;
  }
  // Entry i holds the profile at t = i / (size - 1); the last entry is the
  // limit from inside the support (1 for a box), lookup() returns 0 beyond it.
  xTable_.resize(kTableSize);
  yTable_.resize(kTableSize);
  for (int i = 0; i < kTableSize; ++i) {
    const float t = std::min(float(i) / float(kTableSize - 1), 1.0f - 1e-6f);
    xTable_[i] = profile(kind, t * xRadius_, xWidth_);
    yTable_[i] = profile(kind, t * yRadius_, yWidth_);
  }
}

float PixelFilter::evaluate(float x, float y) const {
  if (!separable_) {
    const float r2 = (x * x) / (xRadius_ * xRadius_) + (y * y) / (yRadius_ * yRadius_);
    if (r2 >= 1) return 0;
    return catmullRom1D(2 * std::sqrt(r2));
  }
  const Kind kind = kindOf(name_);
  return profile(kind, x, xWidth_) * profile(kind, y, yWidth_);
}

}  // namespace reyes
