#include <algorithm>
#include <cmath>
#include <cstring>
#include <ctime>
#include <fstream>
#include <limits>

#include "temp_path.h"
#include "urbanmvs/core/log.h"
#include "urbanmvs/export/tile_writers.h"

namespace urbanmvs::map_export {
namespace {

template <typename T>
void Put(std::string* bytes, size_t offset, const T& value) {
  std::memcpy(&(*bytes)[offset], &value, sizeof(T));
}

// Into a field of `size` bytes; the rest stays NUL (the buffer is zero-filled), as LAS asks.
void PutText(std::string* bytes, size_t offset, size_t size, const char* text) {
  std::memcpy(&(*bytes)[offset], text, std::min(size, std::strlen(text)));
}

}  // namespace

void WriteTileLas(const std::string& path, const map::TileCloud& tile) {
  const PointCloud& cloud = tile.cloud;
  const size_t n = cloud.size();
  std::string bytes(kLasHeaderSize + n * kLasRecordLength, '\0');
  const double offset[3] = {tile.x_min, tile.y_min, 0.0};
  double lo[3] = {0, 0, 0}, hi[3] = {0, 0, 0};
  for (size_t i = 0; i < n; ++i) {
    char* r = &bytes[kLasHeaderSize + i * kLasRecordLength];
    for (int k = 0; k < 3; ++k) {
      const double v = cloud.points[i][k];
      const double units = std::round((v - offset[k]) / kLasScale);
      if (!(std::abs(units) < std::numeric_limits<int32_t>::max())) {
        throw InputError(path, StrCat("point ", i, " does not fit the LAS coordinate range"));
      }
      const int32_t q = static_cast<int32_t>(units);
      std::memcpy(r + 4 * k, &q, 4);
      // The bounds of the stored (quantized) coordinates, as readers recompute them.
      const double stored = q * kLasScale + offset[k];
      lo[k] = i == 0 ? stored : std::min(lo[k], stored);
      hi[k] = i == 0 ? stored : std::max(hi[k], stored);
    }
    r[14] = 0x11;  // return 1 of 1
    if (cloud.HasColors()) {
      for (int k = 0; k < 3; ++k) {
        const uint16_t c = static_cast<uint16_t>(cloud.colors[i][k] * 257);
        std::memcpy(r + 30 + 2 * k, &c, 2);
      }
    }
  }
  const std::time_t now = std::time(nullptr);
  std::tm date{};
  gmtime_r(&now, &date);
  PutText(&bytes, 0, 4, "LASF");
  Put<uint16_t>(&bytes, 4, 0);   // file source ID
  Put<uint16_t>(&bytes, 6, 16);  // global encoding: WKT bit
  Put<uint8_t>(&bytes, 24, 1);   // version 1.4
  Put<uint8_t>(&bytes, 25, 4);
  PutText(&bytes, 26, 32, "UrbanMVS");
  PutText(&bytes, 58, 32, "urbanmvs export");
  Put<uint16_t>(&bytes, 90, static_cast<uint16_t>(date.tm_yday + 1));
  Put<uint16_t>(&bytes, 92, static_cast<uint16_t>(date.tm_year + 1900));
  Put<uint16_t>(&bytes, 94, kLasHeaderSize);
  Put<uint32_t>(&bytes, 96, kLasHeaderSize);  // offset to point data
  Put<uint32_t>(&bytes, 100, 0);              // VLRs
  Put<uint8_t>(&bytes, 104, kLasPointFormat);
  Put<uint16_t>(&bytes, 105, kLasRecordLength);
  Put<uint32_t>(&bytes, 107, 0);  // legacy point count: 0 for formats 6-10
  for (int k = 0; k < 3; ++k) {
    Put<double>(&bytes, 131 + 8 * k, kLasScale);
    Put<double>(&bytes, 155 + 8 * k, offset[k]);
    Put<double>(&bytes, 179 + 16 * k, hi[k]);
    Put<double>(&bytes, 187 + 16 * k, lo[k]);
  }
  Put<uint64_t>(&bytes, 227, 0);  // waveform data
  Put<uint64_t>(&bytes, 235, 0);  // first EVLR
  Put<uint32_t>(&bytes, 243, 0);  // EVLRs
  Put<uint64_t>(&bytes, 247, n);
  Put<uint64_t>(&bytes, 255, n);  // points of return 1

  internal::TempPath temp(path);
  {
    std::ofstream out(temp.path(), std::ios::binary | std::ios::trunc);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    out.flush();
    if (!out) throw InputError(path, "cannot write: write failed (disk full?)");
  }
  temp.Commit();
}

}  // namespace urbanmvs::map_export
