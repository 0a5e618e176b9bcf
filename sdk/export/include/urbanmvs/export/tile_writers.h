// Writers of one tile's voxels (map::TileCloud, map frame) in the export formats. Each writes to a
// temporary file beside the target and renames it, and throws InputError(path, reason) on failure.
//
// PCD (through PCL's writer, binary): fields x y z (float), rgb (float holding 0x00RRGGBB, PCL's
// packing) if colours, normal_x normal_y normal_z (float) if normals, count (uint32: points
// averaged into the voxel). PCL's readers load it as pcl::PointXYZ, PointXYZRGB,
// PointXYZRGBNormal...
//
// LAS 1.4 (written here, no library), little-endian:
//   public header block, 375 bytes: "LASF", file source ID 0, global encoding 16 (bit 4: a CRS, if
//   any, would be WKT; required for point formats 6-10), GUID 0, version 1.4, system identifier
//   "UrbanMVS", generating software "urbanmvs export", creation day of year and year, header size
//   375, offset to point data 375, 0 VLRs, point data record format 7, record length 36, legacy
//   point counts 0 (formats 6+), x/y/z scale factors, offsets (the tile corner, z 0), max/min x, y,
//   z, no waveform data, no EVLRs, the 64-bit point count, and 15 points-by-return counts (all
//   points are return 1 of 1).
//   point data record format 7, 36 bytes per point: int32 X, Y, Z (coordinate = X * scale +
//   offset), uint16 intensity (0), return byte (return 1 of 1), flags byte (0), uint8 class (0:
//   never classified), user data (0), int16 scan angle (0), uint16 point source ID (0), double GPS
//   time (0), uint16 red, green, blue (the 8-bit colour times 257).
//   No VLRs: coordinates are in the map frame (map_projector_info.yaml says how it relates to UTM).
#pragma once

#include <string>

#include "urbanmvs/map/tile_map.h"

namespace urbanmvs::map_export {

void WriteTilePcd(const std::string& path, const map::TileCloud& tile, bool normals, bool colors);

inline constexpr double kLasScale = 0.001;  // metres per LAS coordinate unit
inline constexpr int kLasHeaderSize = 375;
inline constexpr int kLasPointFormat = 7;
inline constexpr int kLasRecordLength = 36;
void WriteTileLas(const std::string& path, const map::TileCloud& tile);

}  // namespace urbanmvs::map_export
