// The reconstruct loop's fusion -> tile map half on the synthetic street, resumable, shared by the
// crash tests (resume_test) and the full-disk tests (disk_full_test): 12 frames of ground-truth
// depth with a little noise, a checkpoint every 3 frames, and a 1 MB memory budget so that tiles
// are also written (evicted) between checkpoints.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "urbanmvs/map/tile_map.h"

namespace urbanmvs::map {

inline constexpr int kCheckpointEvery = 3;

// Runs from the folder's last checkpoint (if any) to the end and finalizes the map. `hook` becomes
// the map's fault hook; `after_frame(k)` is called once frame k is pushed (and checkpointed).
TileMapStats RunPipeline(const std::string& dir, const TileMap::FaultHook& hook = nullptr,
                         const std::function<void(int)>& after_frame = nullptr);

// The tiles of a complete map folder.
std::vector<TileCloud> ReadMap(const std::string& dir);

// Expects two maps to be equal voxel for voxel; returns the points they hold.
uint64_t ExpectSameMap(const std::vector<TileCloud>& map, const std::vector<TileCloud>& reference,
                       const std::string& name);

// Expects the folder to hold only what the manifest names (plus the manifest and the projector
// file).
void ExpectNoLeftovers(const std::string& dir, size_t num_tiles);

}  // namespace urbanmvs::map
