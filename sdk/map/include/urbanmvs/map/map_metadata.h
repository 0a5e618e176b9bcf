// Autoware's map description files (autoware_map_loader / autoware_map_projection_loader):
//
// pointcloud_map_metadata.yaml, one entry per PCD file with the map-frame corner of its tile:
//   x_resolution: 20.0
//   y_resolution: 20.0
//   0_0.pcd: [0, 0]          # the tile 0 <= x < 20, 0 <= y < 20
//
// map_projector_info.yaml: "projector_type: Local" for a local map; for a georeferenced one
// "projector_type: LocalCartesianUTM", "vertical_datum: WGS84" and map_origin {latitude, longitude,
// altitude} (map x/y = UTM easting/northing minus the origin's).
#pragma once

#include <string>
#include <vector>

#include "urbanmvs/map/map_frame.h"
#include "urbanmvs/map/tile_map.h"

namespace urbanmvs::map {

inline constexpr const char* kMapProjectorInfoName = "map_projector_info.yaml";
inline constexpr const char* kPointcloudMapMetadataName = "pointcloud_map_metadata.yaml";

struct MetadataEntry {
  std::string file;  // file name as the loader sees it, relative to the point cloud folder
  TileId tile;
};

std::string PointcloudMapMetadataYaml(double tile_size, const std::vector<MetadataEntry>& entries);
std::string MapProjectorInfoYaml(const MapFrame& frame);

// Atomic writes of the above; throw InputError(path, reason).
void WritePointcloudMapMetadata(const std::string& path, double tile_size,
                                const std::vector<MetadataEntry>& entries);
void WriteMapProjectorInfo(const std::string& path, const MapFrame& frame);

}  // namespace urbanmvs::map
