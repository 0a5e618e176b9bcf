#include "urbanmvs/map/tile_map_options.h"

#include <cmath>

#include "urbanmvs/core/options.h"

namespace urbanmvs::map {

const char* ToString(WorldUp up) {
  switch (up) {
    case WorldUp::kMinusY:
      return "-y";
    case WorldUp::kZ:
      return "z";
  }
  return "unknown";
}

bool FromString(const std::string& text, WorldUp* up) {
  if (text == "-y") {
    *up = WorldUp::kMinusY;
  } else if (text == "z") {
    *up = WorldUp::kZ;
  } else {
    return false;
  }
  return true;
}

bool TileMapOptions::Check(std::string* error) const {
  URBANMVS_CHECK_OPTION(tile_size > 0.0 && tile_size <= 10000.0, tile_size,
                        "must be in (0, 10000]");
  URBANMVS_CHECK_OPTION(voxel_size > 0.0 && voxel_size <= tile_size, voxel_size,
                        "must be in (0, tile_size]");
  const double ratio = tile_size / voxel_size;
  URBANMVS_CHECK_OPTION(std::abs(ratio - std::round(ratio)) <= 1e-9 * ratio, voxel_size,
                        "must divide tile_size a whole number of times");
  URBANMVS_CHECK_OPTION(std::round(ratio) <= 65535.0, voxel_size,
                        "gives more than 65535 voxels per tile edge");
  URBANMVS_CHECK_OPTION(memory_budget_mb > 0.0 && std::isfinite(memory_budget_mb), memory_budget_mb,
                        "must be > 0");
  return true;
}

}  // namespace urbanmvs::map
