#pragma once
// The order in which the scheduler hands out a frame's buckets: along a
// Hilbert curve, so any run of consecutive buckets in that order is a compact
// patch of the image, not a strip. A server's buckets then share more of the
// grids that span them, and fewer grids are diced by two servers.
#include <vector>

namespace reyes::farm {

// Every bucket index (row-major over columns x rows) exactly once, in Hilbert
// curve order over the smallest power-of-two square holding the grid.
std::vector<int> hilbertBucketOrder(int columns, int rows);

}  // namespace reyes::farm
