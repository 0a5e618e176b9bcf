#include <filesystem>

#include "atomic_file.h"
#include "crc32.h"
#include "manifest.h"
#include "urbanmvs/core/error.h"
#include "urbanmvs/core/log.h"
#include "urbanmvs/map/tile_map.h"
#include "voxel_chunk.h"

namespace fs = std::filesystem;

namespace urbanmvs::map {

struct MapReader::Impl {
  std::string dir;
  internal::Manifest manifest;
  TileMapOptions options;
};

MapReader::MapReader(const std::string& directory) : impl_(std::make_unique<Impl>()) {
  impl_->dir = directory;
  const std::string path = (fs::path(directory) / internal::kManifestName).string();
  std::error_code ec;
  if (!fs::exists(path, ec)) {
    throw InputError(directory, "not a map folder (no manifest.txt): nothing was checkpointed yet");
  }
  impl_->manifest = internal::ParseManifest(internal::ReadWholeFile(path), path);
  impl_->options.tile_size = impl_->manifest.tile_size;
  impl_->options.voxel_size = impl_->manifest.voxel_size;
  impl_->options.world_up = impl_->manifest.world_up;
}

MapReader::~MapReader() = default;

bool MapReader::complete() const { return impl_->manifest.complete; }
int MapReader::next_frame() const { return impl_->manifest.next_frame; }
const TileMapOptions& MapReader::options() const { return impl_->options; }
const MapFrame& MapReader::frame() const { return impl_->manifest.frame; }

std::vector<TileId> MapReader::Tiles() const {
  std::vector<TileId> ids;
  for (const internal::ManifestTile& t : impl_->manifest.tiles) ids.push_back(t.id);
  return ids;
}

TileCloud MapReader::ReadTile(const TileId& id) const {
  const internal::Manifest& m = impl_->manifest;
  for (const internal::ManifestTile& t : m.tiles) {
    if (t.id != id) continue;
    const std::string path = (fs::path(impl_->dir) / t.file).string();
    const std::string bytes = internal::ReadWholeFile(path);
    if (bytes.size() != t.bytes) {
      throw InputError(path,
                       StrCat("truncated: ", bytes.size(), " bytes, the manifest says ", t.bytes));
    }
    if (internal::Crc32(bytes.data(), bytes.size()) != t.crc) {
      throw InputError(path, "corrupt: checksum differs from the manifest's");
    }
    internal::VoxelTable table;
    internal::DecodeChunks(bytes, path, id, m.tile_size, m.voxel_size, &table);
    return internal::ToTileCloud(id, m.tile_size, table);
  }
  throw InputError(impl_->dir, StrCat("the map has no tile (", id.x, ", ", id.y, ")"));
}

}  // namespace urbanmvs::map
