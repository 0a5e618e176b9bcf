// The shipped configs are valid and stay in step with the Options structs: configs/default.yaml
// holds every key of every section with exactly the structs' defaults, and configs/kitti.yaml reads
// without unknown keys.
#include <algorithm>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "config_sections.h"
#include "test_data.h"
#include "urbanmvs/calib/lidar_camera.h"
#include "urbanmvs/export/map_export.h"
#include "urbanmvs/fusion/fusion_options.h"
#include "urbanmvs/io/config.h"
#include "urbanmvs/io/dataset.h"
#include "urbanmvs/map/tile_map_options.h"
#include "urbanmvs/mvs/patch_match_options.h"
#include "urbanmvs/refine/refiner_options.h"
#include "urbanmvs/sensors/seed_provider.h"

namespace urbanmvs {
namespace {

struct AllOptions {
  io::DatasetOptions dataset;
  mvs::PatchMatchOptions patch_match;
  refine::RefinerOptions refine;
  fusion::FusionOptions fusion;
  map::TileMapOptions map;
  map_export::ExportOptions export_options;
  calib::LidarCameraOptions calib;
};

std::string Yaml(const AllOptions& o) {
  io::ConfigWriter w;
  w.Add("dataset", o.dataset);
  w.Add("patch_match", o.patch_match);
  w.Add("refine", o.refine);
  w.Add("fusion", o.fusion);
  w.Add("map", o.map);
  w.Add("export", o.export_options);
  w.Add("calib", o.calib);
  return w.str();
}

AllOptions Read(const io::Config& config) {
  AllOptions o;
  config.Read("dataset", &o.dataset);
  config.Read("patch_match", &o.patch_match);
  config.Read("refine", &o.refine);
  config.Read("fusion", &o.fusion);
  config.Read("map", &o.map);
  config.Read("export", &o.export_options);
  config.Read("calib", &o.calib);
  return o;
}

TEST(Configs, DefaultYamlHoldsEveryKeyWithTheStructDefaults) {
  const io::Config config = io::Config::Load(testing::SourceDir() + "/configs/default.yaml");
  const AllOptions read = Read(config);
  EXPECT_EQ(sensors::CreateSeedProvider(config)->name(), "none");
  config.CheckNoUnusedKeys();
  EXPECT_EQ(Yaml(read), Yaml(AllOptions()));
  // Every key is written out in the file (not just defaulted): each "key:" of the defaults' YAML
  // appears in the file inside its section.
  std::ifstream in(testing::SourceDir() + "/configs/default.yaml");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::istringstream lines(Yaml(AllOptions()));
  std::string section;
  for (std::string line; std::getline(lines, line);) {
    if (line.empty()) continue;
    const std::string key = line.substr(0, line.find(':'));
    if (line[0] != ' ') {
      section = key;
      continue;
    }
    const size_t begin = text.find("\n" + section + ":");
    ASSERT_NE(begin, std::string::npos) << section;
    const size_t end = text.find("\n\n#", begin);
    const size_t at = text.find("\n" + key + ":", begin);
    EXPECT_TRUE(at != std::string::npos && at < end) << section << "." << key << " missing";
  }
  // The CLI's list of sections (each command leaves the others' alone) is the file's, plus the
  // seed study's own seed_study: section (not part of a pipeline run).
  std::vector<std::string> sections;
  for (const std::string& name : cli::ConfigSections()) {
    if (name != "seed_study") sections.push_back(name);
  }
  EXPECT_EQ(sections, std::vector<std::string>({"dataset", "patch_match", "refine", "seeds",
                                                "fusion", "map", "export", "calib"}));
  for (const std::string& name : sections) EXPECT_TRUE(config.Has(name)) << name;
  std::istringstream top(text);
  for (std::string line; std::getline(top, line);) {
    if (line.empty() || line[0] == ' ' || line[0] == '#') continue;
    const std::string name = line.substr(0, line.find(':'));
    EXPECT_NE(std::find(sections.begin(), sections.end(), name), sections.end()) << name;
  }
}

TEST(Configs, KittiYamlIsValid) {
  const io::Config config = io::Config::Load(testing::SourceDir() + "/configs/kitti.yaml");
  const AllOptions o = Read(config);
  sensors::CreateSeedProvider(config);
  EXPECT_NO_THROW(config.CheckNoUnusedKeys());
  std::string error;
  EXPECT_TRUE(o.patch_match.Check(&error)) << error;
  EXPECT_EQ(o.patch_match.backend, mvs::Backend::kCuda);
}

}  // namespace
}  // namespace urbanmvs
