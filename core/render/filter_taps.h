#pragma once
// The filter weights of every sample the SamplePattern can place, computed
// once per frame: a sample at a given offset in its pixel always reaches the
// same neighbouring pixels with the same weights, so filtering a bucket only
// adds precomputed products instead of evaluating the filter per pixel.
#include <cstdint>
#include <vector>

#include "core/render/filter.h"
#include "core/render/sample_pattern.h"

namespace reyes {

class FilterTaps {
 public:
  // Holds no taps (available() is false) for non-separable filters or very wide ones.
  FilterTaps(const PixelFilter& filter, const SamplePattern& pattern);

  bool available() const { return !offsets_.empty(); }
  struct Taps {
    int x0, y0;         // first pixel reached, relative to the sample's pixel
    int columns, rows;  // pixels reached in x and y
    const float* wx;    // columns weights
    const float* wy;    // rows weights
  };
  Taps of(uint32_t sample) const {
    const Offsets& o = offsets_[sample];
    return {o.x0, o.y0, o.columns, o.rows, &weights_[o.first], &weights_[o.first + size_t(o.columns)]};
  }
  // The pixels any sample's taps reach, relative to the sample's pixel: a
  // tile that holds this reach around every pixel of its bucket needs no
  // clipping of taps.
  struct Reach {
    int x0 = 0, y0 = 0, x1 = 0, y1 = 0;  // inclusive
  };
  const Reach& reach() const { return reach_; }

 private:
  // Eight bytes a sample, not 24: filtering a heavy frame (8x8 samples)
  // misses a 1 MB L2 cache a third less often (cachegrind), the table
  // sharing it with the pattern's samples and the bucket's.
  struct Offsets {
    int8_t x0, y0;  // kMaxRadius keeps both within [-8, 0]
    uint8_t columns, rows;
    uint32_t first;
  };
  static_assert(sizeof(Offsets) == 8);
  std::vector<Offsets> offsets_;
  std::vector<float> weights_;
  Reach reach_;
};

}  // namespace reyes
