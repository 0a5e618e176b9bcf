// Reads and writes the map folder's manifest through the map layer's internal manifest format
// (sdk/map/src/manifest.h): a merge is a map-store operation and belongs with it, but it lives
// here until the map layer has a public API for adopting another folder's tiles.
#include "urbanmvs/distributed/map_merge.h"

#include <algorithm>
#include <filesystem>
#include <map>

#include "atomic_file.h"
#include "manifest.h"
#include "tile_store.h"
#include "urbanmvs/core/error.h"
#include "urbanmvs/core/log.h"
#include "urbanmvs/map/map_metadata.h"

namespace fs = std::filesystem;

namespace urbanmvs::distributed {
namespace {

bool SameFrame(const map::MapFrame& a, const map::MapFrame& b) {
  return a.georeferenced == b.georeferenced && a.T_map_world.matrix() == b.T_map_world.matrix() &&
         (!a.georeferenced ||
          (a.origin.latitude == b.origin.latitude && a.origin.longitude == b.origin.longitude &&
           a.origin.altitude == b.origin.altitude));
}

}  // namespace

MergeStats MergeShardMaps(const std::string& directory,
                          const std::vector<std::string>& shard_directories, int num_frames) {
  const fs::path out(directory);
  const fs::path manifest_path = out / map::internal::kManifestName;
  std::error_code ec;
  if (fs::exists(manifest_path, ec))
    throw InputError(manifest_path.string(), "the folder already holds a map");
  if (shard_directories.empty()) throw InputError(directory, "no shard maps to merge");

  // Read and check every shard before touching a file.
  std::vector<map::internal::Manifest> shards;
  std::map<map::TileId, size_t> tile_shard;
  for (size_t k = 0; k < shard_directories.size(); ++k) {
    const std::string path =
        (fs::path(shard_directories[k]) / map::internal::kManifestName).string();
    map::internal::Manifest m =
        map::internal::ParseManifest(map::internal::ReadWholeFile(path), path);
    if (!m.complete) throw InputError(path, "the shard map is not finalized");
    if (k > 0) {
      const map::internal::Manifest& first = shards.front();
      if (m.tile_size != first.tile_size || m.voxel_size != first.voxel_size ||
          m.world_up != first.world_up || !SameFrame(m.frame, first.frame)) {
        throw InputError(path, StrCat("tile size, voxel size or map frame differ from those of ",
                                      shard_directories.front()));
      }
    }
    for (const map::internal::ManifestTile& t : m.tiles) {
      const auto [it, inserted] = tile_shard.emplace(t.id, k);
      if (!inserted) {
        throw InputError(path, StrCat("tile ", t.id.x, " ", t.id.y, " is also in ",
                                      shard_directories[it->second]));
      }
      const fs::path file = fs::path(shard_directories[k]) / t.file;
      const auto size = fs::file_size(file, ec);
      if (ec || size != t.bytes) {
        throw InputError(file.string(),
                         ec ? "missing (the shard's manifest names it)"
                            : StrCat("is ", size, " bytes, the manifest says ", t.bytes));
      }
    }
    shards.push_back(std::move(m));
  }

  fs::create_directories(out / map::internal::kTileFolder, ec);
  if (ec) throw InputError(directory, "cannot create the map folder: " + ec.message());
  map::internal::Manifest merged;
  const map::internal::Manifest& first = shards.front();
  merged.tile_size = first.tile_size;
  merged.voxel_size = first.voxel_size;
  merged.world_up = first.world_up;
  merged.frame = first.frame;
  merged.next_frame = num_frames;
  merged.complete = true;
  MergeStats stats;
  for (size_t k = 0; k < shards.size(); ++k) {
    merged.next_generation = std::max(merged.next_generation, shards[k].next_generation);
    for (const map::internal::ManifestTile& t : shards[k].tiles) {
      // Tile file names carry the tile's coordinates, so the names of different tiles never
      // collide.
      const fs::path from = fs::path(shard_directories[k]) / t.file;
      const fs::path to = out / t.file;
      fs::rename(from, to, ec);
      if (ec)
        throw InputError(from.string(),
                         StrCat("cannot move it to ", to.string(), ": ", ec.message()));
      merged.tiles.push_back(t);
      stats.tiles++;
      stats.voxels += static_cast<long long>(t.voxels);
    }
  }
  std::sort(merged.tiles.begin(), merged.tiles.end(),
            [](const map::internal::ManifestTile& a, const map::internal::ManifestTile& b) {
              return a.id < b.id;
            });
  map::internal::WriteFileAtomically(manifest_path.string(), map::internal::FormatManifest(merged));
  map::WriteMapProjectorInfo((out / map::kMapProjectorInfoName).string(), merged.frame);
  for (const std::string& shard : shard_directories) fs::remove_all(shard, ec);
  return stats;
}

}  // namespace urbanmvs::distributed
