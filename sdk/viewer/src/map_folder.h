// What a served folder holds, read through the map and io layers: the index the page starts from,
// the tiles (decoded once, kept in a small cache) and the per-frame images. Thread-safe: the HTTP
// server's workers call it concurrently.
#pragma once

#include <cstdint>
#include <filesystem>
#include <list>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "urbanmvs/core/sequence.h"
#include "urbanmvs/map/map_frame.h"
#include "urbanmvs/map/tile_map.h"

namespace urbanmvs::viewer::internal {

// A tile as the index shows it: its square, and what reading it once told.
struct TileSummary {
  map::TileId id;
  double x_min = 0, y_min = 0, size = 0;
  int64_t voxels = 0;          // points of the tile at the map's voxel size
  uint64_t points = 0;         // fused points behind them (sum of the voxel counts)
  float z_min = 0, z_max = 0;  // map frame, metres
  bool normals = false, colors = false;
  std::string error;  // the reader's message when the tile cannot be read (missing, corrupt file)
};

class MapFolder {
 public:
  // Throws InputError(folder, ...) when the folder is missing or holds nothing the viewer shows.
  MapFolder(const std::string& folder, std::shared_ptr<const FrameSource> frames);

  const std::filesystem::path& root() const { return root_; }  // canonical

  // The index (JSON, see map_viewer.h). Reads the manifest again first when it changed since the
  // last call (a run still writing the map), so the page can follow a run.
  std::string IndexJson();

  // Tile (x, y) at `voxel` metres in lod.h's layout; nullopt (with *error) for a tile the map does
  // not have or cannot read.
  std::optional<std::string> TileLod(int x, int y, double voxel, std::string* error);

  // Frame `i`'s image, depth preview and cost map as PNG; nullopt (with *error) when there is none.
  std::optional<std::string> FrameImage(int i, std::string* error);
  std::optional<std::string> FrameDepth(int i, std::string* error);
  std::optional<std::string> FrameCost(int i, std::string* error);

 private:
  struct Snapshot;  // one reading of the manifest and the tiles' summaries
  struct FrameEntry {
    std::string name;  // image file name stem (the depth command's NAME)
    int index = -1;    // frame number of the recording; -1 when only previews name it
    bool has_pose = false;
  };

  void Refresh();  // mutex_ held
  std::shared_ptr<const map::TileCloud> Tile(const map::TileId& id, std::string* error);
  std::optional<std::filesystem::path> Under(const std::string& relative) const;
  const FrameEntry* Frame(int i, std::string* error) const;

  std::filesystem::path root_;
  std::shared_ptr<const FrameSource> frames_;
  std::vector<FrameEntry> frame_entries_;
  std::string frames_from_;  // where the frames come from, for the page
  std::mutex frames_mutex_;  // FrameSource::Load one at a time

  std::mutex mutex_;
  std::shared_ptr<const Snapshot> snapshot_;
  std::optional<std::filesystem::file_time_type> manifest_time_;
  // Decoded tiles, most recently used first, up to kCachePoints points in all.
  std::list<std::pair<map::TileId, std::shared_ptr<const map::TileCloud>>> cache_;
  size_t cached_points_ = 0;
};

}  // namespace urbanmvs::viewer::internal
