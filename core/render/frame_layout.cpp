#include "core/render/frame_layout.h"

#include <algorithm>
#include <cmath>

namespace reyes {

namespace {
int filterMargin(float radius) { return std::max(0, int(std::ceil(radius - 0.5f))); }

bool displaysWantDepth(const Options& o) {
  for (auto& d : o.displays)
    if (d.mode.find('z') != std::string::npos || d.type == "zfile" || d.type == "shadow") return true;
  return false;
}
}  // namespace

FrameLayout::FrameLayout(const Options& o)
    : camera(o),
      filter(o.filter, o.filterXWidth, o.filterYWidth),
      layout(camera.cropRect(), o.bucketWidth, o.bucketHeight, filterMargin(filter.xRadius()),
             filterMargin(filter.yRadius())),
      wantDepth(displaysWantDepth(o)) {}

}  // namespace reyes
