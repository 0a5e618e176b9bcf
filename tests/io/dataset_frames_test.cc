// io::DatasetFrameSource: the same frames as ReadDataset, read one at a time, on made-up KITTI
// odometry folders and on the real samples where present; files that turn bad after it opened.
#include "urbanmvs/io/dataset_frames.h"

#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "io_test_util.h"
#include "test_data.h"
#include "urbanmvs/io/image_io.h"
#include "urbanmvs/io/kitti_odometry.h"

namespace fs = std::filesystem;

namespace urbanmvs::io {
namespace {

constexpr char kDrive[] =
    "kitti_raw_2011_09_26_drive_0009_f0-4/2011_09_26/2011_09_26_drive_0009_sync";

// Four 6x4 colour frames (and their stereo partners) whose pixels say which frame they are.
std::string MadeUpOdometry(const std::string& name) {
  const std::string dir = testing::TempDir(name);
  Sequence seq;
  for (int i = 0; i < 4; ++i) {
    Frame f = MadeUpFrame(i, 3, static_cast<uint8_t>(40 * i));
    seq.frames.push_back(f);
    f.image = ImageU8(6, 4, 3, static_cast<uint8_t>(40 * i + 1));
    f.T_world_camera.translation().x() = 0.5;
    seq.right_frames.push_back(f);
  }
  WriteKittiOdometry(dir, seq);
  return dir;
}

void ExpectSameFrame(const Frame& a, const Frame& b) {
  EXPECT_EQ(a.index, b.index);
  EXPECT_EQ(a.name, b.name);
  EXPECT_EQ(a.camera.width, b.camera.width);
  EXPECT_EQ(a.camera.fx, b.camera.fx);
  EXPECT_EQ(a.T_world_camera.matrix(), b.T_world_camera.matrix());
  EXPECT_EQ(a.image.channels(), b.image.channels());
  EXPECT_TRUE(a.image.SameShape(b.image));
  EXPECT_EQ(a.image.vector(), b.image.vector()) << "frame " << a.index;
  EXPECT_EQ(a.mask.vector(), b.mask.vector()) << "frame " << a.index;
}

TEST(DatasetFrameSource, ReadsTheFramesReadDatasetReads) {
  const std::string dir = MadeUpOdometry("dataset_frames_same");
  DatasetOptions options;
  options.first_frame = 1;
  options.load_right = true;
  options.grey = true;
  const Sequence all = ReadDataset(dir, options);
  const DatasetFrameSource frames(dir, options);
  ASSERT_EQ(frames.size(), 3);
  EXPECT_EQ(frames.Source(), dir);
  EXPECT_TRUE(frames.HasRight());
  EXPECT_TRUE(frames.info().frames[0].image.empty());  // the images wait for Load
  EXPECT_TRUE(frames.Info(2).image.empty());
  for (int i = 0; i < 3; ++i) {
    ExpectSameFrame(frames.Load(i), all.frames[i]);
    ExpectSameFrame(frames.LoadRight(i), all.right_frames[i]);
    EXPECT_EQ(frames.Load(i).image.channels(), 1);
  }
  EXPECT_EQ(frames.Load(0).image(2, 1), 40);
  EXPECT_EQ(frames.LoadRight(0).image(2, 1), 41);
}

TEST(DatasetFrameSource, MasksComeWithTheirImages) {
  const std::string dir = MadeUpOdometry("dataset_frames_masks");
  const std::string masks = testing::TempDir("dataset_frames_masks_dir");
  for (int i = 0; i < 4; ++i) {
    ImageU8 mask(6, 4, 1, 255);
    mask(i, 0) = 0;
    WritePng(masks + "/00000" + std::to_string(i) + ".png.png", mask);
  }
  DatasetOptions options;
  options.mask_dir = masks;
  const DatasetFrameSource frames(dir, options);
  const Sequence all = ReadDataset(dir, options);
  for (int i = 0; i < 4; ++i) {
    ExpectSameFrame(frames.Load(i), all.frames[i]);
    EXPECT_TRUE(frames.Load(i).Masked(i, 0));
  }
  fs::remove(masks + "/000002.png.png");
  ExpectInputError([&] { frames.Load(2); }, masks + "/000002.png.png", "missing mask");
  EXPECT_NO_THROW(frames.Load(3));
}

TEST(DatasetFrameSource, AnImageThatTurnsBadAfterOpeningIsNamed) {
  const std::string dir = MadeUpOdometry("dataset_frames_bad");
  const DatasetFrameSource frames(dir, DatasetOptions());
  const std::string truncated = dir + "/image_2/000001.png";
  const std::string bytes = ReadBytes(truncated);
  WriteBytes(truncated, bytes.substr(0, bytes.size() / 2));
  EXPECT_THROW(frames.Load(1), InputError);
  ExpectInputError([&] { frames.Load(1); }, truncated, "");
  const std::string resized = dir + "/image_2/000002.png";
  WritePng(resized, ImageU8(8, 4, 3, 0));
  ExpectInputError([&] { frames.Load(2); }, resized, "is 8x4, but the recording's camera is 6x4");
  fs::remove(dir + "/image_2/000003.png");
  ExpectInputError([&] { frames.Load(3); }, dir + "/image_2/000003.png", "");
  EXPECT_NO_THROW(frames.Load(0));  // the others still read
  ExpectInputError([&] { DatasetFrameSource(dir + "/missing", DatasetOptions()); },
                   dir + "/missing", "missing folder");
  EXPECT_THROW(frames.LoadRight(0), std::logic_error);  // not asked for
}

TEST(DatasetFrameSource, RealRecordings) {
  URBANMVS_REQUIRE_DATA(odometry, "kitti_odometry_04");
  URBANMVS_REQUIRE_DATA(drive, kDrive);
  DatasetOptions options;
  options.first_frame = 2;
  options.last_frame = 3;
  options.load_right = true;
  for (const std::string& path : {odometry, drive}) {
    SCOPED_TRACE(path);
    const Sequence all = ReadDataset(path, options);
    const DatasetFrameSource frames(path, options);
    ASSERT_EQ(frames.size(), 2);
    for (int i = 0; i < 2; ++i) {
      ExpectSameFrame(frames.Load(i), all.frames[i]);
      ExpectSameFrame(frames.LoadRight(i), all.right_frames[i]);
    }
  }
}

}  // namespace
}  // namespace urbanmvs::io
