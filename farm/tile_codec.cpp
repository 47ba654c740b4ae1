#include "farm/tile_codec.h"

#include <bit>
#include <cstring>

namespace reyes::farm {

static_assert(std::endian::native == std::endian::little, "the wire carries little-endian floats");

namespace {

void rectToWire(const PixelRect& r, wire::Rect* out) {
  out->set_x0(r.x0);
  out->set_y0(r.y0);
  out->set_x1(r.x1);
  out->set_y1(r.y1);
}

PixelRect rectFromWire(const wire::Rect& r) { return {r.x0(), r.y0(), r.x1(), r.y1()}; }

std::string floatBytes(const UninitializedVector<float>& v) {
  return std::string(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(float));
}

bool floatsFromBytes(const std::string& bytes, size_t count, UninitializedVector<float>* out) {
  if (bytes.size() != count * sizeof(float)) return false;
  out->resize(count);
  if (count) std::memcpy(out->data(), bytes.data(), bytes.size());
  return true;
}

// Pixels in a rectangle, or -1 when it is inverted or absurdly large.
int64_t pixelCount(const PixelRect& r) {
  constexpr int kMaxSide = 1 << 20;
  if (r.x1 < r.x0 || r.y1 < r.y0 || r.width() > kMaxSide || r.height() > kMaxSide) return -1;
  return int64_t(r.width()) * int64_t(r.height());
}

}  // namespace

void tileToWire(const Tile& tile, wire::Tile* out) {
  out->set_bucket(uint32_t(tile.bucket));
  rectToWire(tile.rect, out->mutable_rect());
  rectToWire(tile.bucketRect, out->mutable_bucket_rect());
  out->set_weighted_color(floatBytes(tile.weightedColor));
  out->set_weight(floatBytes(tile.weight));
  out->set_depth(floatBytes(tile.depth));
}

std::optional<Tile> tileFromWire(const wire::Tile& in, std::string* error) {
  Tile tile;
  tile.bucket = int(in.bucket());
  tile.rect = rectFromWire(in.rect());
  tile.bucketRect = rectFromWire(in.bucket_rect());
  const int64_t pixels = pixelCount(tile.rect), bucketPixels = pixelCount(tile.bucketRect);
  if (in.bucket() > uint32_t(INT32_MAX) || pixels < 0 || bucketPixels < 0) {
    *error = "tile with an impossible bucket index or rectangle";
    return std::nullopt;
  }
  if (!floatsFromBytes(in.weighted_color(), size_t(pixels) * 4, &tile.weightedColor) ||
      !floatsFromBytes(in.weight(), size_t(pixels), &tile.weight) ||
      (!in.depth().empty() && !floatsFromBytes(in.depth(), size_t(bucketPixels), &tile.depth))) {
    *error = "tile arrays do not match its rectangles";
    return std::nullopt;
  }
  return tile;
}

}  // namespace reyes::farm
