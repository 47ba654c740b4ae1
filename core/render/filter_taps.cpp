#include "core/render/filter_taps.h"

#include <algorithm>
#include <cmath>

namespace reyes {

FilterTaps::FilterTaps(const PixelFilter& filter, const SamplePattern& pattern) {
  constexpr float kMaxRadius = 8;  // beyond, the table would outgrow its use (and Offsets' bytes)
  if (!filter.separable() || filter.xRadius() > kMaxRadius || filter.yRadius() > kMaxRadius) return;
  const std::vector<PixelSample>& samples = pattern.all();
  offsets_.resize(samples.size());
  const float rx = filter.xRadius(), ry = filter.yRadius();
  // A sample reaches at most 2 rx + 1 columns and 2 ry + 1 rows.
  weights_.reserve(samples.size() * (size_t(std::ceil(2 * rx + 2 * ry)) + 2));
  for (size_t s = 0; s < samples.size(); ++s) {
    // A sample at offset (ox, oy) of pixel (0, 0) reaches pixels x with
    // |x + 0.5 - ox| < rx: the same rule the hider uses.
    const float ox = samples[s].offset.x, oy = samples[s].offset.y;
    Offsets& o = offsets_[s];
    const int x0 = int(std::ceil(ox - rx - 0.5f)), y0 = int(std::ceil(oy - ry - 0.5f));
    o.x0 = int8_t(x0);
    o.y0 = int8_t(y0);
    o.columns = uint8_t(int(std::floor(ox + rx - 0.5f)) - x0 + 1);
    o.rows = uint8_t(int(std::floor(oy + ry - 0.5f)) - y0 + 1);
    o.first = uint32_t(weights_.size());
    for (int x = 0; x < o.columns; ++x) weights_.push_back(filter.weightX(float(x0 + x) + 0.5f - ox));
    for (int y = 0; y < o.rows; ++y) weights_.push_back(filter.weightY(float(y0 + y) + 0.5f - oy));
    reach_.x0 = std::min(reach_.x0, x0), reach_.x1 = std::max(reach_.x1, x0 + o.columns - 1);
    reach_.y0 = std::min(reach_.y0, y0), reach_.y1 = std::max(reach_.y1, y0 + o.rows - 1);
  }
}

}  // namespace reyes
