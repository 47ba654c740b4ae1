#pragma once
// The Film assembles Tiles into the image. Contributions to a pixel are summed
// in bucket order whatever order tiles arrive in (a tile waits until every
// lower-numbered tile has been added), so the image is bit-identical for any
// thread count, any number of render servers and any arrival order.
//
// A streaming Film hands each row, resolved, to its output as soon as every
// tile reaching the row is in, and forgets it: it holds only the band of rows
// the buckets in progress reach, not the frame.
#include <deque>
#include <map>
#include <mutex>
#include <vector>

#include <memory>

#include "core/render/bucket_layout.h"
#include "core/render/tile.h"
#include "core/scene/camera.h"
#include "core/util/diagnostics.h"

namespace reyes {

class ImagerShader;

// The resolved image over the crop rectangle: premultiplied RGBA after
// exposure, and depth when asked for.
struct FilmImage {
  int xResolution = 0, yResolution = 0;  // the full frame
  PixelRect crop;                        // the pixels held
  std::vector<float> rgba;               // 4 per pixel, row-major over crop
  std::vector<float> depth;              // 1 per pixel, or empty
};

// Where a streaming Film sends its rows: in order, top first, each once.
class FilmRows {
 public:
  virtual ~FilmRows() = default;
  // Rows [y0, y1) of the crop, crop-wide: 4 floats (premultiplied RGBA after
  // exposure) per pixel, and one depth per pixel (nullptr without depth).
  virtual void rows(int y0, int y1, const float* rgba, const float* depth) = 0;
};

class Film {
 public:
  // Holds the whole frame until resolve().
  Film(int xResolution, int yResolution, const PixelRect& crop, int bucketCount, bool wantDepth);
  // Streams rows, resolved with the exposure (gain, gamma), to `out`.
  Film(int xResolution, int yResolution, const BucketLayout& layout, bool wantDepth, float gain, float gamma,
       FilmRows& out);

  // Thread-safe. Returns false (and ignores the tile) for a duplicate, a bucket
  // index out of range or a rectangle outside the crop. A streaming Film sends
  // the rows the tile completes before returning.
  bool add(Tile tile);
  bool complete() const;
  int tilesAdded() const;
  // Rows of sums held now (a streaming Film's band).
  size_t rowsHeld() const;

  // Normalises by the summed filter weight and applies the exposure (gain,
  // gamma) to colour. Call when complete(), on a Film that does not stream.
  FilmImage resolve(float gain, float gamma) const;

  // RiImager: runs on every resolved pixel, one row at a time, after the
  // filter and before the exposure (core/film/imager.h); its run-time errors
  // go to `sink`. Set before any tile.
  void setImager(std::shared_ptr<const ImagerShader> imager, DiagnosticSink* sink) {
    imager_ = std::move(imager);
    imagerSink_ = sink;
  }

 private:
  struct Row {
    std::vector<float> sum;     // 4 per pixel
    std::vector<float> weight;  // 1 per pixel
    std::vector<float> depth;   // 1 per pixel, or empty
  };
  Row& row(int y);  // creates the rows down to y
  void accumulate(const Tile& tile);
  void resolveRow(const Row& r, int y, float gain, float gamma, float* rgba, float* depth) const;
  void sendCompleteRows();

  int xres_, yres_;
  std::shared_ptr<const ImagerShader> imager_;
  DiagnosticSink* imagerSink_ = nullptr;
  PixelRect crop_;
  int bucketCount_;
  bool wantDepth_;
  mutable std::mutex mutex_;
  int nextBucket_ = 0;           // tiles below this have been summed
  std::map<int, Tile> waiting_;  // arrived early
  std::vector<bool> arrived_;
  std::deque<Row> rows_;  // rows firstRow_, firstRow_ + 1, ...
  int firstRow_;
  // Streaming only.
  FilmRows* out_ = nullptr;
  float gain_ = 1, gamma_ = 1;
  std::vector<int> lastBucketOfRow_;  // the last bucket whose tile reaches each crop row
  std::vector<float> band_, bandDepth_;  // resolved rows on their way out, kept between sends
};

}  // namespace reyes
