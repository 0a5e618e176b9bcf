// The tile map: fused points binned into square tiles of the map frame and downsampled per tile on
// a voxel grid (mean position, normal and colour, and a point count per voxel), with a memory
// budget, crash-safe storage and resumable runs.
//
// clang-format off
// Storage (one folder):
//   manifest.txt                    the committed state: options, map frame, tiles and their files,
//                                   the next frame to process, the pipeline state file
//   tiles/tile_<x>_<y>_g<gen>.umvc  one tile's voxels in the voxel chunk format (voxel_chunk.h)
//   state_g<gen>.bin                opaque pipeline state of the last checkpoint (e.g. fusion's)
//   map_projector_info.yaml         written by Finalize (Autoware's projector file)
// clang-format on
// Every file is written to a temporary name in the same folder and renamed, so a crash never leaves
// a half-written file under a final name. A tile evicted for the memory budget gets a new
// generation file; the manifest, rewritten (atomically) only by Checkpoint and Finalize, is the
// commit point: after a crash, Resume deletes the files it does not name and continues from its
// next_frame without duplicating a point.
//
// Voxels are aligned to the map origin and tile_size is a whole multiple of voxel_size, so every
// voxel lies in exactly one tile: the tiles partition the map.
//
// A resumable fusion -> map loop (what `--resume` does):
//
//   map::TileMap tile_map(out_dir, map_options, map_frame, resume ? OpenMode::kResume
//                                                                 : OpenMode::kCreate);
//   fusion::StreamingFusion fusion(fusion_options);
//   if (!tile_map.resume_state().empty()) fusion.RestoreState(tile_map.resume_state());
//   for (int i = tile_map.next_frame(); i < n; ++i) {      // PatchMatch from there on
//     for (auto& b : fusion.Push(i, frames.Load(i), std::move(maps_i))) tile_map.Insert(b.cloud);
//     if ((i + 1) % 100 == 0) tile_map.Checkpoint(i + 1, fusion.SaveState());
//   }
//   for (auto& b : fusion.Finish()) tile_map.Insert(b.cloud);
//   tile_map.Finalize(n);
//
// The map then equals, voxel for voxel, the map of a run that never stopped (given the same maps).
//
// A write that fails (a full disk) throws InputError naming the file, the disk (device, mount
// point, free bytes) and the last complete checkpoint, which the folder still holds untouched: the
// run resumes from it once there is space. The TileMap that threw is not to be used further: the
// resumed run inserts again what came after that checkpoint.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "urbanmvs/core/point_cloud.h"
#include "urbanmvs/map/map_frame.h"
#include "urbanmvs/map/tile_map_options.h"

namespace urbanmvs::map {

struct TileId {
  int x = 0;  // tile column: covers map x in [x * tile_size, (x + 1) * tile_size)
  int y = 0;  // tile row: map y in [y * tile_size, (y + 1) * tile_size)

  bool operator==(const TileId& o) const { return x == o.x && y == o.y; }
  bool operator!=(const TileId& o) const { return !(*this == o); }
  bool operator<(const TileId& o) const { return x != o.x ? x < o.x : y < o.y; }
};

// The voxels of one tile, averaged: one point per voxel, in the order of the voxel keys.
struct TileCloud {
  TileId id;
  double x_min = 0, y_min = 0;  // map-frame corner of the tile, metres
  double size = 0;              // tile edge, metres
  // Map frame. normals: the normalized mean normal (zero when no point had one); colors: the mean
  // colour of the points that had one (black when none had).
  PointCloud cloud;
  std::vector<uint32_t> counts;  // points per voxel

  size_t size_points() const { return cloud.size(); }
  uint64_t TotalCount() const;
};

struct TileMapStats {
  int64_t points_inserted = 0;  // since the map was opened (a resumed map counts from the resume)
  int64_t tiles = 0;            // tiles that hold voxels (in memory or on disk)
  int64_t tiles_in_memory = 0;
  int64_t voxels = 0;         // voxels of the whole map (in memory or on disk)
  int64_t flushes = 0;        // tile files written (evictions, checkpoints, the final flush)
  int64_t reloads = 0;        // evicted tiles read back because new points fell into them
  int64_t bytes_written = 0;  // tile files only
  double write_seconds = 0;   // time spent encoding and writing tile files
  // Bytes of voxel tables in memory: now, and the most ever held. The budget is enforced after the
  // points of each tile are added, so the peak exceeds memory_budget_mb by at most one tile's
  // growth and the resident size after Insert() returns never does.
  size_t resident_bytes = 0;
  size_t peak_resident_bytes = 0;
  int checkpoints = 0;
};

enum class OpenMode {
  kCreate,     // a new map; throws InputError if the folder already holds one (a manifest)
  kOverwrite,  // a new map; an existing map in the folder is deleted first
  kResume,     // continue the map of the folder's manifest (a new map if there is none)
};

class TileMap {
 public:
  // Called at the named points of a write ("tile_temp_written", "tile_renamed", "state_written",
  // "before_manifest", "manifest_written"); a test exits the process there to simulate a crash.
  using FaultHook = std::function<void(const std::string& point)>;

  // Opens or creates the map folder `directory` (created if missing). On kResume with a manifest,
  // the options' tile_size and voxel_size and the map frame must match the manifest's (the memory
  // budget may differ). Throws InputError naming the folder or file and the problem;
  // std::invalid_argument with Check()'s message for bad options.
  TileMap(const std::string& directory, const TileMapOptions& options, const MapFrame& frame,
          OpenMode mode);
  // Writes nothing: what was not checkpointed or finalized is lost, exactly as after a crash.
  ~TileMap();
  TileMap(const TileMap&) = delete;
  TileMap& operator=(const TileMap&) = delete;

  // --- Resume ---------------------------------------------------------------------------------
  bool resumed() const;    // a manifest was found (kResume)
  int next_frame() const;  // the first frame whose points are not in the map (0 if new)
  // The state bytes saved with the manifest's checkpoint ("" if none), checksum verified.
  const std::string& resume_state() const;

  // --- Building -------------------------------------------------------------------------------
  // Adds points in the world frame (normals and colours optional). Throws InputError for a
  // non-finite point, std::logic_error after Finalize().
  void Insert(const PointCloud& cloud_world);
  // Commits everything inserted so far: writes the dirty tiles and `state` (opaque bytes returned
  // by resume_state() after a crash), then the manifest saying that frames < next_frame are done.
  void Checkpoint(int next_frame, const std::string& state = "");
  // Commits everything as complete (num_frames frames done, no state) and writes
  // map_projector_info.yaml. Further Insert() calls throw.
  void Finalize(int num_frames);
  bool finalized() const;

  // --- Reading (works at any time) -----------------------------------------------------------
  std::vector<TileId> Tiles() const;  // sorted
  // The current content of a tile (from memory or its file); empty cloud for an unknown tile.
  TileCloud ReadTile(const TileId& id) const;
  TileId TileOf(const Eigen::Vector3d& point_map) const;

  const TileMapStats& stats() const;
  const TileMapOptions& options() const;
  const MapFrame& frame() const;
  const std::string& directory() const;

  void SetFaultHookForTesting(FaultHook hook);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Read-only access to a map folder at its last commit (a checkpoint or Finalize), e.g. for export.
class MapReader {
 public:
  // Throws InputError if the manifest is missing or corrupt.
  explicit MapReader(const std::string& directory);
  ~MapReader();

  bool complete() const;  // Finalize() was called
  int next_frame() const;
  const TileMapOptions& options() const;  // tile_size, voxel_size and world_up of the map
  const MapFrame& frame() const;
  std::vector<TileId> Tiles() const;
  // Throws InputError naming the tile file if it is missing, truncated or fails its checksums.
  TileCloud ReadTile(const TileId& id) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace urbanmvs::map
