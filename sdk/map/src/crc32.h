// CRC-32 (the zlib/PNG polynomial 0xEDB88320), to detect damaged map files.
#pragma once

#include <cstddef>
#include <cstdint>

namespace urbanmvs::map::internal {

// Continues a CRC: Crc32(b, nb, Crc32(a, na)) == Crc32 of a followed by b. Start with crc = 0.
uint32_t Crc32(const void* data, size_t size, uint32_t crc = 0);

}  // namespace urbanmvs::map::internal
