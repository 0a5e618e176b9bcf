// urbanmvs export MAP_DIR [--out DIR] [--config FILE]: a tile map (urbanmvs reconstruct) as one PCD
// per tile (and PLY/LAS per the config's export: section) with Autoware's
// pointcloud_map_metadata.yaml.
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "args.h"
#include "config_sections.h"
#include "urbanmvs/core/log.h"
#include "urbanmvs/export/map_export.h"
#include "urbanmvs/io/config.h"

namespace fs = std::filesystem;

namespace urbanmvs::cli {
namespace {

const char kUsage[] =
    "usage: urbanmvs export MAP_DIR [--out DIR] [--config FILE] [--ply] [--las]\n"
    "\n"
    "Writes the tiles of a map folder (urbanmvs reconstruct --out MAP_DIR) as binary PCD files "
    "(and\n"
    "PLY / LAS 1.4 with --ply / --las or the config's export: section) into DIR (default\n"
    "MAP_DIR/export), with pointcloud_map_metadata.yaml and map_projector_info.yaml.\n";

}  // namespace

int RunExport(int argc, char** argv) {
  const Args args(argc, argv, {"out", "config"}, {"ply", "las", "quiet"});
  if (args.Help()) {
    std::cout << kUsage;
    return 0;
  }
  if (args.Positional().size() != 1) throw UsageError("expected one MAP_DIR (see --help)");
  if (args.Has("quiet")) SetLogLevel(LogLevel::kWarning);
  map_export::ExportOptions options;
  const io::Config config =
      args.Has("config") ? io::Config::Load(args.Get("config")) : io::Config();
  config.Read("export", &options);
  config.CheckNoUnusedKeys(ConfigSections());
  if (args.Has("ply")) options.ply = true;
  if (args.Has("las")) options.las = true;
  std::string error;
  if (!options.Check(&error)) FailOptions(config, "export", error);
  const std::string map_dir = args.Positional()[0];
  const std::string out = args.Get("out", (fs::path(map_dir) / "export").string());
  const map_export::ExportSummary s = map_export::ExportMap(map_dir, out, options);
  std::printf("exported %d tiles (%lld points, %.1f MiB, %zu files) to %s in %.2f s\n", s.tiles,
              static_cast<long long>(s.points), s.bytes / 1048576.0, s.files.size(), out.c_str(),
              s.seconds);
  return 0;
}

}  // namespace urbanmvs::cli
