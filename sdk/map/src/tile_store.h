// File names of a map folder, and the clean-up of files a crashed run left behind.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "urbanmvs/map/tile_map.h"

namespace urbanmvs::map::internal {

inline constexpr const char* kTileFolder = "tiles";

// "tiles/tile_<x>_<y>_g<generation>.umvc"
std::string TileFileName(const TileId& id, uint64_t generation);
// "state_g<generation>.bin"
std::string StateFileName(uint64_t generation);

// Deletes the map's own files in `dir` (tile files, state files, interrupted temporary files, and
// with `whole_map` the manifest and the projector file too) except those named in `keep` (relative
// paths). Other files are left alone.
void RemoveMapFiles(const std::string& dir, const std::vector<std::string>& keep, bool whole_map);

}  // namespace urbanmvs::map::internal
