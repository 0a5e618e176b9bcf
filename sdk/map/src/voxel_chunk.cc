#include "voxel_chunk.h"

#include <cmath>
#include <cstring>

#include "crc32.h"
#include "urbanmvs/core/error.h"
#include "urbanmvs/core/log.h"

namespace urbanmvs::map::internal {
namespace {

constexpr char kMagic[8] = {'U', 'M', 'V', 'S', 'V', 'O', 'X', '1'};

template <typename T>
void PutAt(std::string* bytes, size_t offset, const T& value) {
  std::memcpy(&(*bytes)[offset], &value, sizeof(T));
}
template <typename T>
T GetAt(const char* data, size_t offset) {
  T value;
  std::memcpy(&value, data + offset, sizeof(T));
  return value;
}

}  // namespace

std::string EncodeChunk(const TileId& tile, double tile_size, double voxel_size,
                        const VoxelTable& table) {
  const std::vector<const VoxelTable::Entry*> entries = table.Sorted();
  std::string bytes(kChunkHeaderSize + entries.size() * kChunkRecordSize, '\0');
  char* records = &bytes[kChunkHeaderSize];
  for (size_t i = 0; i < entries.size(); ++i) {
    char* r = records + i * kChunkRecordSize;
    const VoxelSum& s = entries[i]->sum;
    std::memcpy(r, &entries[i]->key, 8);
    std::memcpy(r + 8, s.position, 24);
    std::memcpy(r + 32, s.normal, 12);
    std::memcpy(r + 44, s.color, 12);
    std::memcpy(r + 56, &s.count, 4);
    std::memcpy(r + 60, &s.color_count, 4);
  }
  std::memcpy(&bytes[0], kMagic, 8);
  PutAt<uint32_t>(&bytes, 8, kChunkHeaderSize);
  PutAt<uint32_t>(&bytes, 12, kChunkRecordSize);
  PutAt<int32_t>(&bytes, 16, tile.x);
  PutAt<int32_t>(&bytes, 20, tile.y);
  PutAt<double>(&bytes, 24, tile_size);
  PutAt<double>(&bytes, 32, voxel_size);
  PutAt<uint64_t>(&bytes, 40, entries.size());
  PutAt<uint32_t>(&bytes, 48, Crc32(records, entries.size() * kChunkRecordSize));
  PutAt<uint64_t>(&bytes, 52, 0);
  PutAt<uint32_t>(&bytes, 60, Crc32(bytes.data(), 60));
  return bytes;
}

void DecodeChunks(const std::string& bytes, const std::string& path, const TileId& tile,
                  double tile_size, double voxel_size, VoxelTable* table) {
  size_t offset = 0;
  int chunk = 0;
  while (offset < bytes.size()) {
    const std::string where = StrCat("chunk ", chunk, " at byte ", offset);
    if (bytes.size() - offset < kChunkHeaderSize) {
      throw InputError(path, StrCat("truncated: ", where, " has no complete header"));
    }
    const char* h = bytes.data() + offset;
    if (std::memcmp(h, kMagic, 8) != 0) {
      throw InputError(path, StrCat("not a voxel chunk (bad magic) at ", where));
    }
    if (GetAt<uint32_t>(h, 60) != Crc32(h, 60)) {
      throw InputError(path, StrCat("corrupt: header checksum mismatch in ", where));
    }
    if (GetAt<uint32_t>(h, 8) != kChunkHeaderSize || GetAt<uint32_t>(h, 12) != kChunkRecordSize) {
      throw InputError(path, StrCat("unsupported header/record size in ", where));
    }
    if (GetAt<int32_t>(h, 16) != tile.x || GetAt<int32_t>(h, 20) != tile.y ||
        GetAt<double>(h, 24) != tile_size || GetAt<double>(h, 32) != voxel_size) {
      throw InputError(path, StrCat(where, " belongs to tile (", GetAt<int32_t>(h, 16), ", ",
                                    GetAt<int32_t>(h, 20), ") of a ", GetAt<double>(h, 24), " m / ",
                                    GetAt<double>(h, 32), " m grid, expected tile (", tile.x, ", ",
                                    tile.y, ") of ", tile_size, " m / ", voxel_size, " m"));
    }
    const uint64_t n = GetAt<uint64_t>(h, 40);
    const size_t available = (bytes.size() - offset - kChunkHeaderSize) / kChunkRecordSize;
    if (n > available) {
      throw InputError(path, StrCat("truncated: ", where, " declares ", n,
                                    " voxels, the file holds ", available));
    }
    const char* records = h + kChunkHeaderSize;
    if (GetAt<uint32_t>(h, 48) != Crc32(records, n * kChunkRecordSize)) {
      throw InputError(path, StrCat("corrupt: voxel checksum mismatch in ", where));
    }
    table->ReserveMore(n);
    uint64_t previous = 0;
    for (uint64_t i = 0; i < n; ++i) {
      const char* r = records + i * kChunkRecordSize;
      const uint64_t key = GetAt<uint64_t>(r, 0);
      if (i > 0 && key <= previous) {
        throw InputError(path, StrCat("corrupt: voxel keys not increasing in ", where));
      }
      previous = key;
      VoxelSum s;
      std::memcpy(s.position, r + 8, 24);
      std::memcpy(s.normal, r + 32, 12);
      std::memcpy(s.color, r + 44, 12);
      std::memcpy(&s.count, r + 56, 4);
      std::memcpy(&s.color_count, r + 60, 4);
      if (s.count == 0 || s.color_count > s.count || !std::isfinite(s.position[0]) ||
          !std::isfinite(s.position[1]) || !std::isfinite(s.position[2])) {
        throw InputError(path, StrCat("corrupt: voxel ", i, " of ", where, " is invalid"));
      }
      VoxelSum& d = (*table)[key];
      if (d.count == 0) {
        d = s;  // bit for bit: a reloaded tile continues exactly where it was
      } else {
        for (int k = 0; k < 3; ++k) {
          d.position[k] += s.position[k];
          d.normal[k] += s.normal[k];
          d.color[k] += s.color[k];
        }
        d.count += s.count;
        d.color_count += s.color_count;
      }
    }
    offset += kChunkHeaderSize + n * kChunkRecordSize;
    ++chunk;
  }
}

TileCloud ToTileCloud(const TileId& tile, double tile_size, const VoxelTable& table) {
  TileCloud t;
  t.id = tile;
  t.size = tile_size;
  t.x_min = tile.x * tile_size;
  t.y_min = tile.y * tile_size;
  const std::vector<const VoxelTable::Entry*> entries = table.Sorted();
  t.cloud.points.reserve(entries.size());
  t.cloud.normals.reserve(entries.size());
  t.cloud.colors.reserve(entries.size());
  t.counts.reserve(entries.size());
  for (const VoxelTable::Entry* e : entries) {
    const VoxelSum& s = e->sum;
    const double inv = 1.0 / s.count;
    t.cloud.points.emplace_back(static_cast<float>(t.x_min + s.position[0] * inv),
                                static_cast<float>(t.y_min + s.position[1] * inv),
                                static_cast<float>(s.position[2] * inv));
    Eigen::Vector3f n(s.normal[0], s.normal[1], s.normal[2]);
    const float length = n.norm();
    t.cloud.normals.push_back(length > 0.f ? Eigen::Vector3f(n / length) : Eigen::Vector3f::Zero());
    Color c(0, 0, 0);
    if (s.color_count > 0) {
      for (int k = 0; k < 3; ++k) {
        c[k] = static_cast<uint8_t>(
            std::lround(std::fmin(255.0, std::fmax(0.0, double(s.color[k]) / s.color_count))));
      }
    }
    t.cloud.colors.push_back(c);
    t.counts.push_back(s.count);
  }
  return t;
}

}  // namespace urbanmvs::map::internal
