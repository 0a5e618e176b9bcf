// `urbanmvs export`: the command function on a small finished map: the files it writes, the
// config's export: section (other commands' sections left alone, typos named), and bad input.
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "args.h"
#include "run_command.h"
#include "test_data.h"
#include "urbanmvs/core/error.h"
#include "urbanmvs/map/tile_map.h"

namespace urbanmvs::cli {
int RunExport(int argc, char** argv);
}

namespace urbanmvs::map_export {
namespace {

namespace fs = std::filesystem;

int Export(std::vector<std::string> args, std::string* out = nullptr) {
  return ::urbanmvs::testing::RunCommand(cli::RunExport, "export", std::move(args), out);
}

template <class E>
std::string ErrorOf(std::vector<std::string> args) {
  return ::urbanmvs::testing::CommandError<E>(cli::RunExport, "export", std::move(args));
}

// A finished map of 2,000 points over two 20 m tiles.
std::string MakeMap(const std::string& name) {
  const std::string dir = testing::TempDir(name);
  map::TileMapOptions o;
  o.tile_size = 20.0;
  o.voxel_size = 0.5;
  map::TileMap m(dir, o, map::GeoreferencedMapFrame({49.0, 8.4, 110.0}, Pose::Identity()),
                 map::OpenMode::kCreate);
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> x(-15.f, 15.f), yz(1.f, 9.f);
  PointCloud cloud;
  for (int i = 0; i < 2000; ++i) cloud.points.emplace_back(x(rng), yz(rng), yz(rng));
  m.Insert(cloud);
  m.Finalize(1);
  return dir;
}

std::string WriteFile(const std::string& path, const std::string& text) {
  std::ofstream(path) << text;
  return path;
}

TEST(ExportCommand, WritesTilesWithTheConfigOfAWholeRun) {
  const std::string map = MakeMap("export_cmd_map");
  const std::string dir = testing::TempDir("export_cmd_files");
  const std::string config =
      WriteFile(dir + "/export_cmd.yaml",
                "patch_match:\n  num_scales: 2\nfusion:\n  min_views: 2\nexport:\n  ply: true\n");
  const std::string out = dir + "/out";
  std::string printed;
  ASSERT_EQ(Export({map, "--config", config, "--out", out, "--quiet"}, &printed), 0);
  EXPECT_NE(printed.find("exported 2 tiles"), std::string::npos) << printed;
  int pcd = 0, ply = 0;
  for (const auto& e : fs::directory_iterator(out + "/pointcloud_map")) {
    pcd += e.path().extension() == ".pcd";
    ply += e.path().extension() == ".ply";
  }
  EXPECT_EQ(pcd, 2);
  EXPECT_EQ(ply, 2);
  EXPECT_TRUE(fs::exists(out + "/pointcloud_map_metadata.yaml"));
}

TEST(ExportCommand, BadInputGivesOneLineErrors) {
  const std::string dir = testing::TempDir("export_cmd_bad");
  const std::string missing = dir + "/no_map";
  EXPECT_NE(ErrorOf<InputError>({missing}).find(missing), std::string::npos);
  EXPECT_NE(ErrorOf<cli::UsageError>({}).find("MAP_DIR"), std::string::npos);
  const std::string map = MakeMap("export_cmd_map2");
  const std::string typo = WriteFile(dir + "/typo.yaml", "export:\n  plyy: true\n");
  const std::string e = ErrorOf<InputError>({map, "--config", typo});
  EXPECT_NE(e.find("typo.yaml"), std::string::npos) << e;
  EXPECT_NE(e.find("export.plyy"), std::string::npos) << e;
  const std::string none = WriteFile(dir + "/none.yaml", "export:\n  pcd: false\n");
  EXPECT_NE(ErrorOf<cli::UsageError>({map, "--config", none}).find("export."), std::string::npos);
}

}  // namespace
}  // namespace urbanmvs::map_export
