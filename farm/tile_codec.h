#pragma once
// A reyes::Tile to and from its wire form. The float arrays travel as raw
// little-endian bytes; decoding checks every array against its rectangle.
#include <optional>
#include <string>

#include "core/render/tile.h"
#include "farm/protocol.h"

namespace reyes::farm {

void tileToWire(const Tile& tile, wire::Tile* out);
// Nullopt (and `error` set) when the sizes do not match the rectangles.
std::optional<Tile> tileFromWire(const wire::Tile& in, std::string* error);

}  // namespace reyes::farm
