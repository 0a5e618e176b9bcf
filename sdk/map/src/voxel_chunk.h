// The voxel chunk format (.umvc): the working store of the tile map.
//
// A file is a sequence of chunks; each chunk is self-describing and checksummed, so chunks can be
// appended to a file (or files of the same tile concatenated) and a reader merges them: voxels with
// equal keys in different chunks add their sums. The tile map writes one chunk per file.
//
// Chunk, little-endian:
//   offset  size  field
//        0     8  magic "UMVSVOX1"
//        8     4  uint32 header size (64)
//       12     4  uint32 record size (64)
//       16     4  int32  tile x
//       20     4  int32  tile y
//       24     8  double tile size, metres
//       32     8  double voxel size, metres
//       40     8  uint64 number of records
//       48     4  uint32 CRC-32 of the records
//       52     8  reserved (0)
//       60     4  uint32 CRC-32 of bytes 0..59
//   then the records, sorted by key, no key twice; each 64 bytes:
//        0     8  uint64 key (x index: bits 0-15, y index: 16-31, both within the tile; z index:
//                 32-63, int32, from map z = 0)
//        8    24  double[3] sum of positions relative to the tile corner (x_min, y_min, 0), metres
//       32    12  float[3] sum of unit normals
//       44    12  float[3] sum of colours (0-255) of the points that had one
//       56     4  uint32 point count
//       60     4  uint32 count of points with a colour
#pragma once

#include <string>

#include "urbanmvs/map/tile_map.h"
#include "voxel_table.h"

namespace urbanmvs::map::internal {

inline constexpr size_t kChunkHeaderSize = 64;
inline constexpr size_t kChunkRecordSize = 64;

// One chunk with every voxel of `table`.
std::string EncodeChunk(const TileId& tile, double tile_size, double voxel_size,
                        const VoxelTable& table);

// Adds the voxels of every chunk of `bytes` (a file's content) to `table`. Throws
// InputError(path, problem) on a bad magic, a header or record checksum mismatch, a truncated
// chunk, unsorted keys, or a chunk of another tile or grid.
void DecodeChunks(const std::string& bytes, const std::string& path, const TileId& tile,
                  double tile_size, double voxel_size, VoxelTable* table);

// The averaged voxels of a tile (TileCloud).
TileCloud ToTileCloud(const TileId& tile, double tile_size, const VoxelTable& table);

}  // namespace urbanmvs::map::internal
