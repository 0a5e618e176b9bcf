// manifest.txt: the committed state of a map folder, one record per line ("key values..."), written
// atomically by every checkpoint. Text, so a person can see what a crashed run left:
//
//   urbanmvs-tile-map 1
//   tile_size 20
//   voxel_size 0.1
//   world_up -y
//   T_map_world r00 r01 r02 t0 r10 r11 r12 t1 r20 r21 r22 t2
//   georeferenced 1 <latitude> <longitude> <altitude>      (0 when local)
//   next_frame 120
//   complete 0
//   next_generation 57
//   state state_g56.bin <bytes> <crc32>                      ("state -" when there is none)
//   tiles 2
//   tile <x> <y> <file> <voxels> <bytes> <crc32>
//   tile ...
//   end
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "urbanmvs/map/map_frame.h"
#include "urbanmvs/map/tile_map.h"
#include "urbanmvs/map/tile_map_options.h"

namespace urbanmvs::map::internal {

struct ManifestTile {
  TileId id;
  std::string file;  // relative to the map folder
  uint64_t voxels = 0;
  uint64_t bytes = 0;
  uint32_t crc = 0;  // of the whole file
};

struct Manifest {
  double tile_size = 0;
  double voxel_size = 0;
  WorldUp world_up = WorldUp::kMinusY;
  MapFrame frame;
  int next_frame = 0;
  bool complete = false;
  uint64_t next_generation = 0;
  std::string state_file;  // "" = none
  uint64_t state_bytes = 0;
  uint32_t state_crc = 0;
  std::vector<ManifestTile> tiles;  // sorted by id
};

inline constexpr const char* kManifestName = "manifest.txt";

std::string FormatManifest(const Manifest& m);
// Throws InputError(path, "line N: ...") on anything unexpected, and if "end" is missing.
Manifest ParseManifest(const std::string& text, const std::string& path);

}  // namespace urbanmvs::map::internal
