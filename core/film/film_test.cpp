#include "core/film/film.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "core/render/bucket_layout.h"

namespace reyes {
namespace {

std::vector<Tile> randomTiles(const BucketLayout& layout, uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(0, 1);
  std::vector<Tile> tiles;
  for (int b = 0; b < layout.count(); ++b) {
    Tile t;
    t.bucket = b;
    t.rect = layout.tileRect(b);
    t.bucketRect = layout.bucketRect(b);
    const size_t n = size_t(t.rect.width() * t.rect.height());
    for (size_t k = 0; k < n * 4; ++k) t.weightedColor.push_back(u(rng) * 0.37f);
    for (size_t k = 0; k < n; ++k) t.weight.push_back(0.1f + u(rng));
    for (int k = 0; k < t.bucketRect.width() * t.bucketRect.height(); ++k) t.depth.push_back(u(rng) * 10);
    tiles.push_back(std::move(t));
  }
  return tiles;
}

TEST(Film, ArrivalOrderDoesNotChangeABit) {
  const PixelRect crop{0, 0, 37, 29};
  const BucketLayout layout(crop, 8, 8, 2, 2);
  const std::vector<Tile> tiles = randomTiles(layout, 11);
  Film inOrder(37, 29, crop, layout.count(), true);
  for (const Tile& t : tiles) ASSERT_TRUE(inOrder.add(t));
  ASSERT_TRUE(inOrder.complete());
  const FilmImage expected = inOrder.resolve(1, 1);
  for (uint32_t seed = 0; seed < 5; ++seed) {
    std::vector<Tile> shuffled = tiles;
    std::shuffle(shuffled.begin(), shuffled.end(), std::mt19937(seed));
    Film film(37, 29, crop, layout.count(), true);
    for (const Tile& t : shuffled) {
      ASSERT_FALSE(film.complete());
      ASSERT_TRUE(film.add(t));
    }
    ASSERT_TRUE(film.complete());
    const FilmImage image = film.resolve(1, 1);
    ASSERT_EQ(image.rgba.size(), expected.rgba.size());
    EXPECT_TRUE(std::equal(image.rgba.begin(), image.rgba.end(), expected.rgba.begin()));
    EXPECT_TRUE(std::equal(image.depth.begin(), image.depth.end(), expected.depth.begin()));
  }
}

// Collects a streaming Film's rows, checking they come in order, each once.
struct RowCollector : FilmRows {
  int width, nextRow;
  std::vector<float> rgba, depth;
  size_t mostRowsHeld = 0;
  int mostRowsAtOnce = 0;
  const Film* film = nullptr;
  RowCollector(int w, int firstRow) : width(w), nextRow(firstRow) {}
  void rows(int y0, int y1, const float* c, const float* d) override {
    ASSERT_EQ(y0, nextRow);
    ASSERT_GT(y1, y0);
    mostRowsAtOnce = std::max(mostRowsAtOnce, y1 - y0);
    nextRow = y1;
    rgba.insert(rgba.end(), c, c + size_t(y1 - y0) * size_t(width) * 4);
    if (d) depth.insert(depth.end(), d, d + size_t(y1 - y0) * size_t(width));
  }
};

TEST(Film, StreamsEveryRowOnceInOrderAsTheWholeFilmWouldResolveIt) {
  const PixelRect crop{3, 2, 40, 61};  // a crop window: rows 2..60
  const BucketLayout layout(crop, 8, 8, 2, 2);
  const std::vector<Tile> tiles = randomTiles(layout, 7);
  Film whole(50, 70, crop, layout.count(), true);
  for (const Tile& t : tiles) ASSERT_TRUE(whole.add(t));
  const FilmImage expected = whole.resolve(1.5f, 2.2f);
  for (uint32_t seed = 0; seed < 4; ++seed) {
    std::vector<Tile> shuffled = tiles;
    if (seed > 0) std::shuffle(shuffled.begin(), shuffled.end(), std::mt19937(seed));
    RowCollector out(crop.width(), crop.y0);
    Film film(50, 70, layout, true, 1.5f, 2.2f, out);
    for (const Tile& t : shuffled) {
      ASSERT_TRUE(film.add(t));
      out.mostRowsHeld = std::max(out.mostRowsHeld, film.rowsHeld());
    }
    ASSERT_TRUE(film.complete());
    EXPECT_EQ(out.nextRow, crop.y1);
    EXPECT_EQ(film.rowsHeld(), 0u);
    EXPECT_TRUE(out.rgba == expected.rgba);
    EXPECT_TRUE(out.depth == expected.depth);
    // In bucket order the film holds one bucket row and its filter margins.
    if (seed == 0) {
      EXPECT_LE(out.mostRowsHeld, size_t(8 + 2 * 2));
    }
  }
}

TEST(Film, SendsABurstOfCompleteRowsAFewAtATime) {
  // The first bucket's tile last: every row completes with it, as half a
  // farm's image can when its servers work on both halves at once. The rows
  // go out in bounded bands, the same pixels.
  const PixelRect crop{0, 0, 24, 300};
  const BucketLayout layout(crop, 8, 8, 2, 2);
  std::vector<Tile> tiles = randomTiles(layout, 5);
  Film whole(24, 300, crop, layout.count(), true);
  for (const Tile& t : tiles) ASSERT_TRUE(whole.add(t));
  const FilmImage expected = whole.resolve(1, 1);
  std::reverse(tiles.begin(), tiles.end());
  RowCollector out(crop.width(), crop.y0);
  Film film(24, 300, layout, true, 1, 1, out);
  for (const Tile& t : tiles) ASSERT_TRUE(film.add(t));
  ASSERT_TRUE(film.complete());
  EXPECT_EQ(out.nextRow, crop.y1);
  EXPECT_LE(out.mostRowsAtOnce, 64);
  EXPECT_TRUE(out.rgba == expected.rgba);
  EXPECT_TRUE(out.depth == expected.depth);
}

TEST(Film, RefusesDuplicatesAndImpossibleTiles) {
  const PixelRect crop{0, 0, 16, 16};
  const BucketLayout layout(crop, 8, 8, 1, 1);
  std::vector<Tile> tiles = randomTiles(layout, 2);
  Film film(16, 16, crop, layout.count(), false);
  EXPECT_TRUE(film.add(tiles[1]));
  EXPECT_FALSE(film.add(tiles[1])) << "a late duplicate is ignored";
  Tile outside = tiles[0];
  outside.rect.x1 += 40;
  EXPECT_FALSE(film.add(outside));
  Tile badIndex = tiles[0];
  badIndex.bucket = 99;
  EXPECT_FALSE(film.add(badIndex));
  Tile shortData = tiles[0];
  shortData.weight.pop_back();
  EXPECT_FALSE(film.add(shortData));
  EXPECT_TRUE(film.add(tiles[0]));
}

TEST(Film, ExposureAppliesGainAndGammaToColourOnly) {
  const PixelRect crop{0, 0, 1, 1};
  Film film(1, 1, crop, 1, false);
  Tile t;
  t.bucket = 0;
  t.rect = t.bucketRect = crop;
  t.weightedColor = {0.5f, 0.25f, 1.0f, 0.5f};
  t.weight = {0.5f};
  ASSERT_TRUE(film.add(t));
  const FilmImage image = film.resolve(2.0f, 2.0f);
  EXPECT_NEAR(image.rgba[0], std::sqrt(2.0f * 1.0f), 1e-6f);
  EXPECT_NEAR(image.rgba[1], std::sqrt(2.0f * 0.5f), 1e-6f);
  EXPECT_NEAR(image.rgba[3], 1.0f, 1e-6f);
}

}  // namespace
}  // namespace reyes
