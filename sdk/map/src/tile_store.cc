#include "tile_store.h"

#include <algorithm>
#include <filesystem>

#include "atomic_file.h"
#include "manifest.h"
#include "urbanmvs/core/log.h"
#include "urbanmvs/map/map_metadata.h"

namespace fs = std::filesystem;

namespace urbanmvs::map::internal {
namespace {

bool StartsWith(const std::string& s, const std::string& prefix) {
  return s.compare(0, prefix.size(), prefix) == 0;
}
bool EndsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() &&
         s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

}  // namespace

std::string TileFileName(const TileId& id, uint64_t generation) {
  return StrCat(kTileFolder, "/tile_", id.x, "_", id.y, "_g", generation, ".umvc");
}

std::string StateFileName(uint64_t generation) { return StrCat("state_g", generation, ".bin"); }

void RemoveMapFiles(const std::string& dir, const std::vector<std::string>& keep, bool whole_map) {
  auto kept = [&](const std::string& relative) {
    return std::find(keep.begin(), keep.end(), relative) != keep.end();
  };
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(fs::path(dir) / kTileFolder, ec)) {
    const std::string name = entry.path().filename().string();
    const bool ours =
        (StartsWith(name, "tile_") && EndsWith(name, ".umvc")) || IsTemporaryFileName(name);
    if (ours && !kept(std::string(kTileFolder) + "/" + name)) fs::remove(entry.path(), ec);
  }
  for (const auto& entry : fs::directory_iterator(fs::path(dir), ec)) {
    if (!entry.is_regular_file(ec)) continue;
    const std::string name = entry.path().filename().string();
    const bool state = StartsWith(name, "state_g") && EndsWith(name, ".bin");
    const bool map_file = whole_map && (name == kManifestName || name == kMapProjectorInfoName);
    if ((state && !kept(name)) || IsTemporaryFileName(name) || map_file)
      fs::remove(entry.path(), ec);
  }
}

}  // namespace urbanmvs::map::internal
