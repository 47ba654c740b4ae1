#pragma once
// CRC-32 (IEEE 802.3), for records that must detect a torn or damaged write.
#include <cstddef>
#include <cstdint>

namespace reyes::farm {

uint32_t crc32(const void* data, size_t size);

}  // namespace reyes::farm
