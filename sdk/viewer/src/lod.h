// Level of detail: a tile's voxels averaged on a coarser grid, and the compact binary the page
// turns straight into WebGL buffers.
//
// clang-format off
// Binary layout (little-endian), N points:
//   bytes 0-3    "UMVL"
//   4-7          uint32 N
//   8-11         uint32 flags: 1 = colours present, 2 = normals present
//   12-15        float32 voxel size of this level, metres
//   16           float32 x, y, z per point (map frame, metres)          12 N bytes
//   then         uint8 r, g, b per point, if flag 1                      3 N bytes
//   then         int8 nx, ny, nz per point (unit normal * 127), if flag 2  3 N bytes
// (only the positions need alignment, and they come first).
// clang-format on
#pragma once

#include <string>

#include "urbanmvs/core/point_cloud.h"
#include "urbanmvs/map/tile_map.h"

namespace urbanmvs::viewer::internal {

// The tile's voxels averaged on a grid of `voxel` metres aligned to the map origin, each weighted
// by its point count (positions, colours and normals; normals renormalized, zero sums dropped).
// A `voxel` at or below the map's own voxel size returns the tile's voxels unchanged. Sorted by
// cell, so the same request always gives the same bytes.
PointCloud VoxelSubsample(const map::TileCloud& tile, double voxel, double map_voxel);

// The layout above.
std::string EncodePoints(const PointCloud& cloud, float voxel);

}  // namespace urbanmvs::viewer::internal
