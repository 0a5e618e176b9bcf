#include "urbanmvs/io/dataset.h"

#include <filesystem>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "io_test_util.h"
#include "test_data.h"
#include "urbanmvs/io/kitti_odometry.h"
#include "urbanmvs/io/kitti_raw.h"

namespace urbanmvs::io {
namespace {

constexpr char kDrive[] =
    "kitti_raw_2011_09_26_drive_0009_f0-4/2011_09_26/2011_09_26_drive_0009_sync";

TEST(Dataset, DetectsBothKittiLayouts) {
  URBANMVS_REQUIRE_DATA(odometry, "kitti_odometry_04");
  URBANMVS_REQUIRE_DATA(drive, kDrive);
  EXPECT_EQ(DetectDatasetFormat(odometry), DatasetFormat::kKittiOdometry);
  EXPECT_EQ(DetectDatasetFormat(drive), DatasetFormat::kKittiRaw);
  DatasetOptions options;
  options.first_frame = 1;
  options.last_frame = 3;
  options.load_scans = true;
  options.grey = true;
  const Sequence a = ReadDataset(odometry, options);
  ASSERT_EQ(a.size(), 3);
  EXPECT_EQ(a.frames[0].index, 1);
  EXPECT_EQ(a.frames[0].image.channels(), 1);
  EXPECT_EQ(a.scans.size(), 3u);
  KittiOdometryOptions direct;
  direct.first_frame = 1;
  direct.last_frame = 3;
  const Sequence b = ReadKittiOdometry(odometry, direct);
  EXPECT_EQ(a.frames[2].T_world_camera.matrix(), b.frames[2].T_world_camera.matrix());
  const Sequence raw = ReadDataset(drive, options);
  ASSERT_EQ(raw.size(), 3);
  EXPECT_EQ(raw.frames[0].camera.width, 1242);
  EXPECT_EQ(raw.scans.size(), 3u);
  // poses_path is an odometry option.
  DatasetOptions raw_with_poses;
  raw_with_poses.poses_path = "x.txt";
  EXPECT_THROW(ReadDataset(drive, raw_with_poses), std::invalid_argument);
}

TEST(Dataset, MadeUpOdometryAndBadFolders) {
  const std::string dir = testing::TempDir("dataset_made_up");
  Sequence seq;
  for (int i = 0; i < 4; ++i) seq.frames.push_back(MadeUpFrame(i, 1, static_cast<uint8_t>(40 * i)));
  WriteKittiOdometry(dir, seq);
  EXPECT_EQ(DetectDatasetFormat(dir), DatasetFormat::kKittiOdometry);
  DatasetOptions options;
  options.step = 2;
  const Sequence back = ReadDataset(dir, options);
  ASSERT_EQ(back.size(), 2);
  EXPECT_EQ(back.frames[1].index, 2);
  EXPECT_NEAR(back.frames[1].T_world_camera.translation().z(), 1.0, 1e-12);
  EXPECT_EQ(back.frames[1].image(3, 2), 80);
  EXPECT_FALSE(back.has_lidar_extrinsic);

  const std::string empty = testing::TempDir("dataset_empty");
  ExpectInputError([&] { ReadDataset(empty, options); }, empty, "not a known dataset layout");
  ExpectInputError([&] { ReadDataset(empty + "/missing", options); }, empty + "/missing",
                   "missing folder");
  DatasetOptions bad;
  bad.last_frame = -5;
  std::string error;
  EXPECT_FALSE(bad.Check(&error));
  EXPECT_EQ(error, "last_frame: must be -1 (to the end) or >= first_frame (is -5)");
  EXPECT_THROW(ReadDataset(dir, bad), std::invalid_argument);

  DatasetFormat format = DatasetFormat::kAuto;
  EXPECT_TRUE(FromString("kitti_raw", &format));
  EXPECT_EQ(format, DatasetFormat::kKittiRaw);
  EXPECT_STREQ(ToString(DatasetFormat::kKittiOdometry), "kitti_odometry");
  EXPECT_FALSE(FromString("colmap", &format));
}

}  // namespace
}  // namespace urbanmvs::io
