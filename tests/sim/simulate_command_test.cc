// `urbanmvs simulate`: the command function run in-process, checking its files, its summary and its
// one-line errors.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "args.h"
#include "run_command.h"
#include "test_data.h"
#include "urbanmvs/core/error.h"
#include "urbanmvs/io/depth_io.h"
#include "urbanmvs/io/kitti_odometry.h"

namespace urbanmvs::cli {
int RunSimulate(int argc, char** argv);
}

namespace urbanmvs::sim {
namespace {

namespace fs = std::filesystem;

int Simulate(std::vector<std::string> args, std::string* out = nullptr) {
  return ::urbanmvs::testing::RunCommand(cli::RunSimulate, "simulate", std::move(args), out);
}

TEST(SimulateCommand, WritesAKittiFolderWithGroundTruth) {
  const std::string dir = urbanmvs::testing::TempDir("simulate_command") + "/street";
  std::string out;
  ASSERT_EQ(Simulate({dir, "--frames", "3", "--width", "160", "--height", "48", "--seed", "5",
                      "--keypoints", "50", "--normals"},
                     &out),
            0);
  EXPECT_NE(out.find("frames: 3, 160x48 RGB + stereo partner"), std::string::npos) << out;
  EXPECT_NE(out.find("lidar: 64 beams"), std::string::npos) << out;
  EXPECT_NE(out.find("textureless: "), std::string::npos) << out;
  EXPECT_NE(out.find("seed 5"), std::string::npos) << out;

  io::KittiOdometryOptions read;
  read.load_right = true;
  read.load_scans = true;
  const Sequence seq = io::ReadKittiOdometry(dir, read);
  ASSERT_EQ(seq.size(), 3);
  EXPECT_EQ(seq.frames[2].image.width(), 160);
  EXPECT_EQ(seq.frames[2].image.channels(), 3);
  EXPECT_NEAR(seq.frames[2].T_world_camera.translation().z(), 2.0, 1e-9);
  EXPECT_GT(seq.scans[0].points.size(), 100000u);
  for (const char* file : {"depth_gt/000002.png", "labels_gt/000002.png", "normal_gt/000002.pfm",
                           "colmap_sparse/points3D.txt"}) {
    EXPECT_TRUE(fs::exists(fs::path(dir) / file)) << file;
  }
  const ImageF depth = io::ReadDepthPng(dir + "/depth_gt/000000.png");
  EXPECT_EQ(depth.width(), 160);
}

TEST(SimulateCommand, GreyWithoutRightOrLidar) {
  const std::string dir = urbanmvs::testing::TempDir("simulate_command_grey");
  std::string out;
  ASSERT_EQ(Simulate({dir, "--frames", "2", "--width", "64", "--height", "32", "--grey",
                      "--no-right", "--no-lidar", "--keypoints", "0"},
                     &out),
            0);
  EXPECT_EQ(out.find("lidar:"), std::string::npos) << out;
  EXPECT_FALSE(fs::exists(fs::path(dir) / "image_3"));
  EXPECT_FALSE(fs::exists(fs::path(dir) / "velodyne"));
  EXPECT_FALSE(fs::exists(fs::path(dir) / "colmap_sparse"));
  const Sequence seq = io::ReadKittiOdometry(dir, io::KittiOdometryOptions());
  EXPECT_EQ(seq.frames[0].image.channels(), 1);
}

TEST(SimulateCommand, BadArgumentsAreOneLineErrors) {
  try {
    Simulate({"/tmp/x", "--frames", "0"});
    FAIL() << "no exception";
  } catch (const cli::UsageError& e) {
    EXPECT_STREQ(e.what(), "num_frames: must be in [1, 100000] (is 0)");
  }
  EXPECT_THROW(Simulate({}), cli::UsageError);
  EXPECT_THROW(Simulate({"/tmp/x", "--colour"}), cli::UsageError);
  EXPECT_THROW(Simulate({"/tmp/x", "--width", "wide"}), cli::UsageError);
  // 4294967456 = 2^32 + 160 used to wrap to a 160-pixel image.
  try {
    Simulate({"/tmp/x", "--width", "4294967456"});
    FAIL() << "no exception";
  } catch (const cli::UsageError& e) {
    EXPECT_NE(std::string(e.what()).find("--width: out of range"), std::string::npos) << e.what();
  }
  std::string help;
  EXPECT_EQ(Simulate({"--help"}, &help), 0);
  EXPECT_NE(help.find("usage: urbanmvs simulate OUT"), std::string::npos);

  // A folder that holds a longer sequence is refused (its extra frames would be read back).
  const std::string dir = urbanmvs::testing::TempDir("simulate_command_twice");
  const std::vector<std::string> small = {"--width",    "64",          "--height", "32",
                                          "--no-lidar", "--keypoints", "0"};
  std::vector<std::string> four = {dir, "--frames", "4"}, two = {dir, "--frames", "2"};
  four.insert(four.end(), small.begin(), small.end());
  two.insert(two.end(), small.begin(), small.end());
  ASSERT_EQ(Simulate(four), 0);
  EXPECT_THROW(Simulate(two), InputError);
}

}  // namespace
}  // namespace urbanmvs::sim
