// Fuzz target: the manifest of a tile map folder (manifest.txt), through its two readers: the map
// reader (export) and the resume of a run (TileMap, OpenMode::kResume). The folder holds no tile
// files, so tiles the manifest names must be reported missing.
#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz_input.h"
#include "urbanmvs/map/tile_map.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace urbanmvs;
  fuzz::WriteInputFile("map/manifest.txt", fuzz::Bytes(data, size));
  const std::string dir = fuzz::InputPath("map");
  map::TileMapOptions options;
  map::MapFrame frame;
  const bool read = fuzz::Accepts([&] {
    const map::MapReader reader(dir);
    for (const map::TileId& id : reader.Tiles()) {
      fuzz::Accepts([&] { reader.ReadTile(id); });
    }
    options = reader.options();
    frame = reader.frame();
  });
  std::string error;
  // Options the manifest allows but TileMapOptions does not are the caller's to refuse.
  if (!read || !options.Check(&error)) return 0;
  fuzz::Accepts([&] { map::TileMap(dir, options, frame, map::OpenMode::kResume); });
  return 0;
}
