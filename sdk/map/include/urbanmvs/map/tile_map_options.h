// Options of the tile map (the YAML section `map:` mirrors this struct key for key).
#pragma once

#include <string>

namespace urbanmvs::map {

// Which axis of the sequence's world frame points up. The map frame puts its x and y (the tiling
// plane) horizontal and z up.
enum class WorldUp {
  kMinusY,  // camera convention (x right, y down, z forward): KITTI poses, the synthetic street
  kZ,       // an ENU-like world (x east, y north, z up)
};
const char* ToString(WorldUp up);
bool FromString(const std::string& text, WorldUp* up);

struct TileMapOptions {
  // Metres: edge of the square tiles of the map frame's x-y plane, (0, 10000]. Tile (i, j) covers
  // [i * tile_size, (i + 1) * tile_size) x [j * tile_size, (j + 1) * tile_size). Autoware's map
  // loader wants about 20 m.
  double tile_size = 20.0;
  // Metres: edge of the voxels of the downsampling grid (mean position, normal, colour and a point
  // count per voxel), > 0. tile_size must be a whole multiple of it (so no voxel straddles two
  // tiles), at most 65536 voxels per tile edge.
  double voxel_size = 0.1;
  // MiB of voxels kept in memory, > 0. When an insertion leaves more, the least recently touched
  // tiles are written to disk and dropped; they are read back and merged when points fall into
  // them again.
  double memory_budget_mb = 512.0;
  // Up axis of the world frame, used when the map is not georeferenced (see MapFrame).
  WorldUp world_up = WorldUp::kMinusY;

  // Returns false and names the field in *error when an option is out of range.
  bool Check(std::string* error) const;
};

template <typename Visitor>
void VisitFields(TileMapOptions& o, Visitor& v) {
  v("tile_size", o.tile_size);
  v("voxel_size", o.voxel_size);
  v("memory_budget_mb", o.memory_budget_mb);
  v("world_up", o.world_up);
}

}  // namespace urbanmvs::map
