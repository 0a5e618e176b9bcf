// `urbanmvs seed-study`: the command function on a synthetic street written in the KITTI layout:
// its files, its table and its one-line errors.
#include <filesystem>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "args.h"
#include "run_command.h"
#include "sensor_street.h"
#include "test_data.h"
#include "urbanmvs/core/error.h"
#include "urbanmvs/io/image_io.h"
#include "urbanmvs/sim/street_io.h"

namespace urbanmvs::cli {
int RunSeedStudy(int argc, char** argv);
}

namespace urbanmvs::sensors {
namespace {

namespace fs = std::filesystem;

int SeedStudy(std::vector<std::string> args, std::string* out = nullptr) {
  return ::urbanmvs::testing::RunCommand(cli::RunSeedStudy, "seed-study", std::move(args), out);
}

// The shared street written once (KITTI layout with velodyne/ and colmap_sparse/), and a reduced
// schedule.
struct Files {
  std::string street, config;
};
const Files& StreetFiles() {
  static const Files files = [] {
    Files f;
    const std::string dir = urbanmvs::testing::TempDir("seed_study_cmd");
    f.street = dir + "/street";
    sim::WriteStreet(f.street, testing::SensorStreet());
    f.config = dir + "/fast.yaml";
    std::ofstream(f.config)
        << "patch_match:\n  min_depth: 1.0\n  max_depth: 80.0\n  num_scales: 1\n"
           "  num_photo_iterations: 1\n  num_planar_iterations: 0\n  num_geom_iterations: 0\n"
           "seeds:\n  lidar:\n    triangles:\n      max_depth_ratio: 1.6\n"
           "seed_study:\n  seed_fraction: 0.4\n";
    return f;
  }();
  return files;
}

int CountLines(const std::string& path) {
  std::ifstream in(path);
  int n = 0;
  for (std::string line; std::getline(in, line);) ++n;
  return n;
}

TEST(SeedStudyCommand, WritesCsvPlotAndConfig) {
  const Files& f = StreetFiles();
  const std::string out = urbanmvs::testing::TempDir("seed_study_out") + "/study";
  std::string printed;
  EXPECT_EQ(SeedStudy({f.street, "--config", f.config, "--frames", "2:5", "--counts", "0,100,all",
                       "--out", out, "--quiet"},
                      &printed),
            0);
  std::cout << printed;
  // Header, unseeded, lidar and keypoints x 2 counts, each with its seeds alone.
  EXPECT_EQ(CountLines(out + "/seed_study.csv"), 1 + 1 + 2 * 2 * 2);
  EXPECT_NE(printed.find("seeds only"), std::string::npos);
  EXPECT_NE(printed.find("provider"), std::string::npos);
  EXPECT_NE(printed.find("lidar"), std::string::npos);
  EXPECT_NE(printed.find("keypoints"), std::string::npos);  // DATASET/colmap_sparse by default
  EXPECT_EQ(io::ReadImageInfo(out + "/seed_study.png").width, 1280);
  std::ifstream yaml(out + "/seed_study.yaml");
  const std::string text((std::istreambuf_iterator<char>(yaml)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("seed_fraction: 0.4"), std::string::npos) << text;
  EXPECT_NE(text.find("num_photo_iterations: 1"), std::string::npos) << text;
}

TEST(SeedStudyCommand, DownscaleAndTrackedKeypoints) {
  const Files& f = StreetFiles();
  const std::string out = urbanmvs::testing::TempDir("seed_study_half");
  std::string printed;
  EXPECT_EQ(SeedStudy({f.street, "--config", f.config, "--frames", "1:6", "--downscale", "2",
                       "--providers", "tracked_keypoints,stereo", "--counts", "0,all", "--noise",
                       "0,10", "--out", out, "--quiet"},
                      &printed),
            0);
  EXPECT_EQ(CountLines(out + "/seed_study.csv"), 1 + 1 + 2 * 2 * 2);
  EXPECT_NE(printed.find("tracked_keypoints"), std::string::npos);
  EXPECT_NE(printed.find("stereo"), std::string::npos);
}

TEST(SeedStudyCommand, UsageAndInputErrors) {
  const Files& f = StreetFiles();
  EXPECT_THROW(SeedStudy({}), cli::UsageError);
  EXPECT_THROW(SeedStudy({f.street, "--counts", "0,-5"}), cli::UsageError);
  EXPECT_THROW(SeedStudy({f.street, "--counts", "0,many"}), cli::UsageError);
  EXPECT_THROW(SeedStudy({f.street, "--downscale", "3"}), cli::UsageError);
  EXPECT_THROW(SeedStudy({f.street, "--backend", "tpu"}), cli::UsageError);
  EXPECT_THROW(SeedStudy({f.street, "--providers", "none"}), cli::UsageError);
  EXPECT_THROW(SeedStudy({f.street, "--seed-fraction", "1.5"}), cli::UsageError);
  EXPECT_THROW(SeedStudy({f.street, "--typo", "1"}), cli::UsageError);
  // An unknown provider on the command line is a usage error naming the flag, not the config file
  // (it used to blame the config).
  try {
    SeedStudy({f.street, "--config", f.config, "--providers", "lidar,radar"});
    ADD_FAILURE() << "unknown provider accepted";
  } catch (const cli::UsageError& e) {
    EXPECT_NE(std::string(e.what()).find("--providers: unknown seed provider 'radar'"),
              std::string::npos)
        << e.what();
    EXPECT_EQ(std::string(e.what()).find(f.config), std::string::npos) << e.what();
  }
  const std::string missing = urbanmvs::testing::TempDir("seed_study_missing") + "/nothing";
  EXPECT_THROW(SeedStudy({missing, "--providers", "lidar"}), InputError);
  // The keypoints provider without a model: a usage error that says what to pass.
  const std::string bare = urbanmvs::testing::TempDir("seed_study_bare") + "/street";
  fs::copy(f.street, bare, fs::copy_options::recursive);
  fs::remove_all(bare + "/colmap_sparse");
  try {
    SeedStudy({bare, "--providers", "keypoints"});
    ADD_FAILURE() << "keypoints without a model accepted";
  } catch (const cli::UsageError& e) {
    EXPECT_NE(std::string(e.what()).find("--keypoints"), std::string::npos) << e.what();
  }
  // A config key that does not exist.
  const std::string typo = urbanmvs::testing::TempDir("seed_study_typo") + "/typo.yaml";
  std::ofstream(typo) << "seeds:\n  lidar:\n    windw: 3\n";
  try {
    SeedStudy({f.street, "--config", typo, "--providers", "lidar"});
    ADD_FAILURE() << "unknown config key accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("seeds.lidar.windw"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace urbanmvs::sensors
