#include "dispatcher/bucket_order.h"

#include <cstddef>
#include <utility>

namespace reyes::farm {

namespace {

// Cell (x, y) of the d-th point of the Hilbert curve over an n x n square
// (n a power of two): the classic iterative conversion.
std::pair<int, int> hilbertPoint(int n, long d) {
  int x = 0, y = 0;
  for (int s = 1; s < n; s *= 2) {
    const int rx = int(1 & (d / 2));
    const int ry = int(1 & (d ^ rx));
    if (ry == 0) {
      if (rx == 1) {
        x = s - 1 - x;
        y = s - 1 - y;
      }
      std::swap(x, y);
    }
    x += s * rx;
    y += s * ry;
    d /= 4;
  }
  return {x, y};
}

}  // namespace

std::vector<int> hilbertBucketOrder(int columns, int rows) {
  std::vector<int> order;
  if (columns <= 0 || rows <= 0) return order;
  int n = 1;
  while (n < columns || n < rows) n *= 2;
  order.reserve(size_t(columns) * size_t(rows));
  for (long d = 0; d < long(n) * long(n); ++d) {
    const auto [x, y] = hilbertPoint(n, d);
    if (x < columns && y < rows) order.push_back(y * columns + x);
  }
  return order;
}

}  // namespace reyes::farm
