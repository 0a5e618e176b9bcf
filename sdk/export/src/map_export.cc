#include "urbanmvs/export/map_export.h"

#include <filesystem>
#include <stdexcept>

#include "urbanmvs/core/error.h"
#include "urbanmvs/core/log.h"
#include "urbanmvs/core/timer.h"
#include "urbanmvs/export/tile_writers.h"
#include "urbanmvs/io/ply_io.h"
#include "urbanmvs/map/map_metadata.h"
#include "urbanmvs/map/tile_map.h"

namespace fs = std::filesystem;

namespace urbanmvs::map_export {

bool ExportOptions::Check(std::string* error) const {
  if (!pcd && !ply && !las) {
    if (error != nullptr) *error = "pcd, ply, las: at least one format must be on";
    return false;
  }
  for (char c : prefix) {
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.')) {
      if (error != nullptr) {
        *error = "prefix: only letters, digits, '_', '-' and '.' are allowed (is " + prefix + ")";
      }
      return false;
    }
  }
  return true;
}

ExportSummary ExportMap(const std::string& map_dir, const std::string& out_dir,
                        const ExportOptions& options) {
  std::string error;
  if (!options.Check(&error)) throw std::invalid_argument("ExportOptions: " + error);
  const Timer timer;
  const map::MapReader reader(map_dir);
  if (!reader.complete()) {
    LogWarning(StrCat(map_dir, ": the map is not finished (checkpoint at frame ",
                      reader.next_frame(), "); exporting what it holds"));
  }
  const fs::path cloud_dir = fs::path(out_dir) / "pointcloud_map";
  std::error_code ec;
  fs::create_directories(cloud_dir, ec);
  if (ec) throw InputError(cloud_dir.string(), "cannot create the folder: " + ec.message());

  ExportSummary summary;
  auto record = [&](const fs::path& file) {
    summary.bytes += static_cast<int64_t>(fs::file_size(file, ec));
    summary.files.push_back(file.string());
  };
  std::vector<map::MetadataEntry> entries;
  for (const map::TileId& id : reader.Tiles()) {
    const map::TileCloud tile = reader.ReadTile(id);
    const std::string stem = StrCat(options.prefix, id.x, "_", id.y);
    if (options.pcd) {
      const fs::path file = cloud_dir / (stem + ".pcd");
      WriteTilePcd(file.string(), tile, options.normals, options.colors);
      record(file);
      entries.push_back({stem + ".pcd", id});
    }
    if (options.ply) {
      PointCloud cloud = tile.cloud;
      if (!options.normals) cloud.normals.clear();
      if (!options.colors) cloud.colors.clear();
      const fs::path file = cloud_dir / (stem + ".ply");
      io::WritePly(file.string(), cloud);
      record(file);
    }
    if (options.las) {
      const fs::path file = cloud_dir / (stem + ".las");
      WriteTileLas(file.string(), tile);
      record(file);
    }
    summary.tiles++;
    summary.points += static_cast<int64_t>(tile.cloud.size());
  }
  if (options.pcd) {
    const fs::path file = fs::path(out_dir) / map::kPointcloudMapMetadataName;
    map::WritePointcloudMapMetadata(file.string(), reader.options().tile_size, entries);
    record(file);
  }
  const fs::path projector = fs::path(out_dir) / map::kMapProjectorInfoName;
  map::WriteMapProjectorInfo(projector.string(), reader.frame());
  record(projector);
  summary.seconds = timer.Seconds();
  return summary;
}

}  // namespace urbanmvs::map_export
