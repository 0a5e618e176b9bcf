#include "crc32.h"

#include <zlib.h>

namespace urbanmvs::map::internal {

// zlib's CRC-32 is the same code (IEEE 802.3, reflected, the CRC of PNG and gzip) computed several
// bytes at a time: the checksums already written stay valid.
uint32_t Crc32(const void* data, size_t size, uint32_t crc) {
  return static_cast<uint32_t>(crc32_z(crc, static_cast<const Bytef*>(data), size));
}

}  // namespace urbanmvs::map::internal
