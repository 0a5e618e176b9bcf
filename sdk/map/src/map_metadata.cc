#include "urbanmvs/map/map_metadata.h"

#include <cstdio>
#include <sstream>

#include "atomic_file.h"
#include "urbanmvs/core/log.h"

namespace urbanmvs::map {
namespace {

std::string Number(double v, int digits) {
  char buffer[48];
  std::snprintf(buffer, sizeof(buffer), "%.*f", digits, v);
  std::string s = buffer;
  // Trailing zeros say nothing; keep one decimal so YAML reads a float.
  while (s.size() > 2 && s.back() == '0' && s[s.size() - 2] != '.') s.pop_back();
  return s;
}

}  // namespace

std::string PointcloudMapMetadataYaml(double tile_size, const std::vector<MetadataEntry>& entries) {
  std::ostringstream s;
  s << "x_resolution: " << Number(tile_size, 6) << "\n";
  s << "y_resolution: " << Number(tile_size, 6) << "\n";
  for (const MetadataEntry& e : entries) {
    const double x = e.tile.x * tile_size, y = e.tile.y * tile_size;
    s << e.file << ": [" << Number(x, 6) << ", " << Number(y, 6) << "]  # " << Number(x, 6)
      << " <= x < " << Number(x + tile_size, 6) << ", " << Number(y, 6) << " <= y < "
      << Number(y + tile_size, 6) << "\n";
  }
  return s.str();
}

std::string MapProjectorInfoYaml(const MapFrame& frame) {
  std::ostringstream s;
  if (!frame.georeferenced) {
    s << "# A local map: the world frame of the sequence turned z-up (no geographic origin).\n";
    s << "projector_type: Local\n";
    return s.str();
  }
  const UtmCoordinate utm = LatLonToUtm(frame.origin.latitude, frame.origin.longitude);
  s << "# Map x/y = UTM easting/northing minus the origin's: zone " << utm.zone
    << (utm.north ? "N" : "S") << ", origin E " << Number(utm.easting, 3) << " N "
    << Number(utm.northing, 3) << " (convergence " << Number(utm.convergence_deg, 6) << " deg).\n";
  s << "projector_type: LocalCartesianUTM\n";
  s << "vertical_datum: WGS84\n";
  s << "map_origin:\n";
  s << "  latitude: " << Number(frame.origin.latitude, 10) << "\n";
  s << "  longitude: " << Number(frame.origin.longitude, 10) << "\n";
  s << "  altitude: " << Number(frame.origin.altitude, 4) << "\n";
  return s.str();
}

void WritePointcloudMapMetadata(const std::string& path, double tile_size,
                                const std::vector<MetadataEntry>& entries) {
  internal::WriteFileAtomically(path, PointcloudMapMetadataYaml(tile_size, entries));
}

void WriteMapProjectorInfo(const std::string& path, const MapFrame& frame) {
  internal::WriteFileAtomically(path, MapProjectorInfoYaml(frame));
}

}  // namespace urbanmvs::map
