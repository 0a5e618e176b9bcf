// Export of a tile map (map::TileMap's folder) for other tools: one binary PCD per tile through PCL
// (what Autoware's map loader reads), optionally PLY and LAS 1.4 per tile, plus Autoware's
// pointcloud_map_metadata.yaml and map_projector_info.yaml:
//
//   <out>/pointcloud_map/<prefix><x>_<y>.pcd (.ply, .las)
//   <out>/pointcloud_map_metadata.yaml       entries "<prefix><x>_<y>.pcd: [x_min, y_min]"
//   <out>/map_projector_info.yaml
//
// This is the only layer that links PCL's io; only the CLI uses it.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

// (The namespace is map_export: `export` is a C++ keyword.)
namespace urbanmvs::map_export {

struct ExportOptions {
  bool pcd = true;   // binary PCD per tile (fields x y z [rgb] [normal_x normal_y normal_z] count)
  bool ply = false;  // binary little-endian PLY per tile (x y z [nx ny nz] [red green blue])
  bool las = false;  // LAS 1.4, point data record format 7 (x y z, RGB), per tile
  bool normals = true;  // write the voxels' mean normals (PCD, PLY)
  bool colors = true;   // write the voxels' mean colours (PCD, PLY; LAS always has RGB)
  std::string prefix;   // prepended to the tile file names; letters, digits, '_', '-' and '.' only

  // Returns false and names the field in *error when an option is invalid (e.g. nothing to write).
  bool Check(std::string* error) const;
};

template <typename Visitor>
void VisitFields(ExportOptions& o, Visitor& v) {
  v("pcd", o.pcd);
  v("ply", o.ply);
  v("las", o.las);
  v("normals", o.normals);
  v("colors", o.colors);
  v("prefix", o.prefix);
}

struct ExportSummary {
  int tiles = 0;
  int64_t points = 0;  // voxels written (per format)
  int64_t bytes = 0;   // all files written
  double seconds = 0;
  std::vector<std::string> files;  // every file written, metadata included
};

// Exports the committed state of the map in `map_dir` into `out_dir` (created if needed). A map
// that was checkpointed but not finalized is exported as it is, with a warning. Every file is
// written to a temporary name and renamed. Throws InputError naming the file and the problem (a
// damaged map, a file that cannot be written); std::invalid_argument for bad options.
ExportSummary ExportMap(const std::string& map_dir, const std::string& out_dir,
                        const ExportOptions& options);

}  // namespace urbanmvs::map_export
