// Fuzz target: a tile file of a map folder (tiles/*.umvc, the voxel chunk format of
// sdk/map/src/voxel_chunk.h), read through the map reader as export reads it. Each chunk carries
// CRC-32s of its header and records, and the manifest one of the whole file; random bytes would
// never get past them, so the target writes them correct for the bytes it was given (the unit
// tests cover wrong ones) and a manifest that names the file with the grid of its first chunk.
#include <zlib.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <string>

#include "fuzz_input.h"
#include "urbanmvs/map/tile_map.h"

namespace {

constexpr size_t kHeaderSize = 64;
constexpr size_t kRecordSize = 64;

template <typename T>
T Get(const std::string& bytes, size_t offset) {
  T value;
  std::memcpy(&value, bytes.data() + offset, sizeof(T));
  return value;
}
template <typename T>
void Put(std::string* bytes, size_t offset, T value) {
  std::memcpy(bytes->data() + offset, &value, sizeof(T));
}
uint32_t Crc(const char* data, size_t size) {
  return static_cast<uint32_t>(crc32(0, reinterpret_cast<const Bytef*>(data), size));
}

// Sets the record and header CRC of every chunk whose header is complete, walking the chunks as
// the reader does (a count beyond the file's end is left for the reader to refuse).
void FixChunkChecksums(std::string* bytes) {
  size_t offset = 0;
  while (bytes->size() - offset >= kHeaderSize) {
    const uint64_t n = Get<uint64_t>(*bytes, offset + 40);
    const size_t available = (bytes->size() - offset - kHeaderSize) / kRecordSize;
    if (n > available) break;
    Put<uint32_t>(bytes, offset + 48, Crc(bytes->data() + offset + kHeaderSize, n * kRecordSize));
    Put<uint32_t>(bytes, offset + 60, Crc(bytes->data() + offset, 60));
    offset += kHeaderSize + n * kRecordSize;
  }
}

std::string Exact(double v) {
  char buffer[40];
  std::snprintf(buffer, sizeof(buffer), "%.17g", v);
  return buffer;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace urbanmvs;
  std::string bytes = fuzz::Bytes(data, size);
  FixChunkChecksums(&bytes);
  // The grid of the first chunk where it is one a manifest can hold, else the default grid.
  int32_t x = 0, y = 0;
  double tile_size = 20, voxel_size = 0.1;
  if (bytes.size() >= kHeaderSize) {
    const double t = Get<double>(bytes, 24), v = Get<double>(bytes, 32);
    if (t > 0 && v > 0 && std::isnormal(t) && std::isnormal(v)) {
      x = Get<int32_t>(bytes, 16);
      y = Get<int32_t>(bytes, 20);
      tile_size = t;
      voxel_size = v;
    }
  }
  const std::string file = "tiles/tile_" + std::to_string(x) + "_" + std::to_string(y) + "_g0.umvc";
  fuzz::WriteInputFile("map/" + file, bytes);
  const std::string manifest =
      "urbanmvs-tile-map 1\ntile_size " + Exact(tile_size) + "\nvoxel_size " + Exact(voxel_size) +
      "\nworld_up -y\nT_map_world 1 0 0 0 0 1 0 0 0 0 1 0\ngeoreferenced 0\nnext_frame 1\n"
      "complete 1\nnext_generation 1\nstate -\ntiles 1\ntile " +
      std::to_string(x) + " " + std::to_string(y) + " " + file + " 0 " +
      std::to_string(bytes.size()) + " " + std::to_string(Crc(bytes.data(), bytes.size())) +
      "\nend\n";
  fuzz::WriteInputFile("map/manifest.txt", manifest);
  const map::MapReader reader(fuzz::InputPath("map"));
  fuzz::Accepts([&] { reader.ReadTile({x, y}); });
  return 0;
}
