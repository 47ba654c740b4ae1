#pragma once
// The stochastic hider for one bucket: the bucket's samples (PixelSamples per
// pixel, placed by the SamplePattern), the visible points each one sees, and
// their compositing and filtering into a Tile.
#include <limits>
#include <memory>
#include <vector>

#include <glm/glm.hpp>

#include "core/render/frame_context.h"
#include "core/render/raster_grid.h"
#include "core/render/render_stats.h"
#include "core/render/solid_hits.h"
#include "core/render/tile.h"

namespace reyes {

// Whether the hider tests moving micropolygons eight samples at a time
// (AVX2, where the processor has it) or four (SSE2). Both give the same
// image; a test turns the wide path off to compare them.
bool wideLanesInUse();
void allowWideLanes(bool allowed);

class BucketHider {
 public:
  BucketHider(const FrameContext& frame, int bucket);
  // The tile of a bucket no primitive reaches, made without the hider's
  // per-sample state: every sample sees nothing, so the tile is zero colour
  // and the filter's weights, summed in finish()'s order: bit for bit the
  // tile a BucketHider that saw nothing would finish with.
  static Tile emptyTile(const FrameContext& frame, int bucket, RenderStats& stats);
  // Zero sums and zero weights (and no depth): for a bucket whose pixels, and
  // its tile's, no primitive reaches (PreparedScene::nothingNear).
  static Tile blankTile(const FrameContext& frame, int bucket, RenderStats& stats);

  const PixelRect& rect() const { return rect_; }
  // Tests every micropolygon of the grid against the samples it may cover.
  void rasterize(const RasterGrid& grid, RenderStats& stats);
  // True when every sample inside the raster rectangle already sees an opaque
  // point nearer than z: anything behind can be culled before dicing.
  bool occluded(float minX, float minY, float maxX, float maxY, float z);
  // The same for something moving linearly over the shutter from the raster
  // box `open` (x0, y0, x1, y1) to `close` (motion blur, no lens): true when
  // in each shutter interval every sample of that interval under its box
  // over the interval sees an opaque point nearer than z.
  bool occludedThroughShutter(const glm::vec4& open, const glm::vec4& close, float z) const;
  // Composites each sample's visible points front to back and filters the
  // samples into the bucket's Tile.
  Tile finish(RenderStats& stats);

 private:
  struct Fragment {  // a visible point that is not opaque (or is matte)
    float z;
    glm::vec3 color, opacity;
    bool matte;
    const Surface* surface;
    int next;  // index of the sample's next fragment, -1 at the end
  };
  struct Micropolygon;  // hider.cpp
  // placeSamples false: only which pattern sample lies in each cell
  // (cellSample_), all an empty bucket's filtering needs.
  BucketHider(const FrameContext& frame, int bucket, bool placeSamples);
  void rasterizeStill(const RasterGrid& grid, RenderStats& stats);
  void rasterizeBlurred(const RasterGrid& grid, RenderStats& stats);
  void rasterizeDiscs(const RasterGrid& grid, RenderStats& stats);
  // The cells (strata) a raster bound that overlaps the bucket touches, inclusive.
  void cellsTouched(float minX, float minY, float maxX, float maxY, int& cx0, int& cy0, int& cx1, int& cy1) const;
  void sample(size_t s, const Micropolygon& mp, int part, const RasterGrid& grid);
  void sampleInTriangle(size_t s, const Micropolygon& mp, int triangle, const RasterGrid& grid);
  // Sample s at point p, with mp's corners (r) placed where the sample's time
  // and lens put them: its bound there, then its edges, then its triangles.
  void sampleAtItsTime(size_t s, glm::vec2 p, Micropolygon& mp, const RasterGrid& grid);
  void orderByTime(size_t pixels);
  void composite();
  void filterWithTaps(Tile& tile) const;
  void filterWeightsOnly(Tile& tile) const;  // every sample sees nothing
  void filterDirect(Tile& tile) const;
  // A number in [0, 1) of the sample's pixel and place alone (DetailRange's dissolve).
  float dissolveNumber(size_t sample) const;
  // Each pixel's depth from its samples', as the depthfilter says.
  void depthOfPixels(Tile& tile) const;
  // `winding`: the micropolygon's raster winding sign (front or back face).
  void hit(size_t sample, float z, const glm::vec3& color, const glm::vec3& opacity, const RasterGrid& grid,
           float winding);
  // A point on a surface of a solid: kept, front or back, until finish().
  void solidHit(size_t sample, float z, const glm::vec3& color, const glm::vec3& opacity, const RasterGrid& grid,
                float winding, float zSlack);
  // Each sample's points on solids in front of its nearest opaque point,
  // resolved (SolidResolver): the surfaces of the solids become ordinary
  // points, opaque (nearest_) or fragments.
  void resolveSolids();

  // Farthest nearest-opaque depth of the pixel's samples. Inline: occluded()
  // asks for many pixels, and few of them need recomputing.
  float pixelMaxZ(size_t pixel) { return pixelDirty_[pixel] ? recomputePixelMaxZ(pixel) : pixelMaxZ_[pixel]; }
  float recomputePixelMaxZ(size_t pixel);
  size_t pixelOf(size_t sample) const { return cellPixel_[sample]; }

  const FrameContext& frame_;
  int bucket_;
  PixelRect rect_;
  int nx_, ny_;  // samples per pixel in x and y
  // Samples are stored by stratum: the bucket is a grid of cellColumns_ x
  // cellRows_ cells (PixelSamples cells per pixel), each holding exactly one
  // sample, so a micropolygon visits only the cells its bound touches. A
  // pattern that is not stratified on that grid (random, Sobol on a grid that
  // is not a power of two) still gives each sample a cell of its pixel, but a
  // sample may lie anywhere in the pixel: bounds then visit whole pixels.
  int cellColumns_, cellRows_;
  bool stratified_;
  size_t samples_;                          // cellColumns_ x cellRows_
  std::unique_ptr<glm::vec2[]> position_;   // raster position of each sample
  std::unique_ptr<uint32_t[]> cellPixel_;   // the bucket pixel each sample lies in
  std::unique_ptr<uint32_t[]> cellSample_;  // which sample of the pattern table it is
  // Motion blur and depth of field only: each pixel's samples by shutter
  // interval; those of (pixel p, interval i) are timeOrder_[timeStart_[p *
  // timeIntervals_ + i] ...] up to the next slot's start.
  int timeIntervals_ = 1;
  std::vector<uint32_t> timeStart_, timeOrder_;
  // Motion blur only: the sample of each (pixel, interval) slot, in
  // timeOrder_'s order, as the moving micropolygons' sweep reads it: its
  // raster position and time, one array each, so four consecutive slots load
  // at once (three slots of padding at the end).
  std::vector<float> slotX_, slotY_, slotTime_;
  std::vector<float> nearestZ_;       // nearest opaque point (infinity: none)
  std::vector<glm::vec4> nearest_;    // its colour and alpha (0 for matte)
  std::vector<int> firstFragment_;    // -1: none
  std::vector<Fragment> fragments_;
  // Points on solids, per sample (made with the first one: a scene without
  // solids never allocates them). solidNext_[h]: the sample's next, -1 at the end.
  std::vector<int> firstSolidHit_;
  std::vector<SolidHit> solidHits_;
  std::vector<int> solidNext_;
  std::vector<float> pixelMaxZ_;     // per pixel: farthest of its samples' nearest opaque z
  std::vector<uint8_t> pixelDirty_;  // pixelMaxZ_ needs recomputing
  float bucketMaxZ_ = std::numeric_limits<float>::infinity();  // farthest of pixelMaxZ_
  bool bucketDirty_ = false;                                   // bucketMaxZ_ needs recomputing
};

}  // namespace reyes
