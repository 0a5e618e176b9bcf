#include "urbanmvs/io/kitti_raw.h"

#include <cmath>
#include <filesystem>
#include <iostream>
#include <string>

#include <gtest/gtest.h>

#include "io_test_util.h"
#include "test_data.h"
#include "urbanmvs/core/error.h"
#include "urbanmvs/io/image_io.h"

namespace urbanmvs::io {
namespace {

namespace fs = std::filesystem;
using testing::TempDir;

constexpr char kDrive[] =
    "kitti_raw_2011_09_26_drive_0009_f0-4/2011_09_26/2011_09_26_drive_0009_sync";

TEST(KittiRaw, RealDriveBaselinesRotationsAndLidar) {
  URBANMVS_REQUIRE_DATA(drive, kDrive);
  KittiRawOptions options;
  options.load_scans = true;
  const Sequence seq = ReadKittiRaw(drive, options);
  ASSERT_EQ(seq.size(), 5);
  EXPECT_EQ(seq.frames[0].name, "0000000000.png");
  EXPECT_EQ(seq.frames[0].image.width(), 1242);
  EXPECT_EQ(seq.frames[0].image.height(), 375);
  EXPECT_NEAR(seq.frames[0].camera.fx, 721.5377, 1e-9);
  EXPECT_NEAR(seq.frames[0].camera.cx, 609.5593, 1e-9);
  EXPECT_NEAR(seq.frames[0].camera.cy, 172.854, 1e-9);
  // The world is camera 2 at frame 0.
  EXPECT_LT((seq.frames[0].T_world_camera.matrix() - Eigen::Matrix4d::Identity()).norm(), 1e-9);
  for (int i = 0; i < seq.size(); ++i) {
    EXPECT_TRUE(IsValidPose(seq.frames[i].T_world_camera, 1e-9)) << i;
    EXPECT_NEAR(seq.frames[i].timestamp, 0.1034 * i, 0.01) << i;
  }
  for (int i = 1; i < seq.size(); ++i) {
    const Pose rel = seq.frames[i - 1].T_world_camera.inverse() * seq.frames[i].T_world_camera;
    const double d = rel.translation().norm();
    std::cout << "frames " << i - 1 << "->" << i << ": " << d << " m, z " << rel.translation().z()
              << " m, " << RotationAngle(rel) * 180 / M_PI << " deg\n";
    EXPECT_GE(d, 0.9);
    EXPECT_LE(d, 1.3);
    // The car drives forward: along the camera's optical axis.
    EXPECT_GT(rel.translation().z(), 0.9 * d);
    EXPECT_LT(RotationAngle(rel), 0.05);
  }
  // LiDAR: ~120k points, many in front of camera 2 and inside its image.
  ASSERT_EQ(seq.scans.size(), 5u);
  int in_image = 0;
  for (const Eigen::Vector4f& p : seq.scans[0].points) {
    const Eigen::Vector3d x = seq.T_camera_lidar * p.head<3>().cast<double>();
    if (x.z() <= 0.1) continue;
    const Eigen::Vector2d uv = seq.frames[0].camera.Project(x);
    in_image += seq.frames[0].camera.InImage(uv.x(), uv.y());
  }
  EXPECT_GT(seq.scans[0].points.size(), 100000u);
  EXPECT_GT(in_image, 10000);
  // T_cam2_velo = [I | t_2] R_rect_00 T_cam0_velo.
  const KittiRawCalib calib = ReadKittiRawCalib(fs::path(drive).parent_path().string());
  const double tz = 2.745884e-03;
  const Eigen::Vector3d t2((44.85728 - 609.5593 * tz) / 721.5377,
                           (0.2163791 - 172.854 * tz) / 721.5377, tz);
  Pose rect = Pose::Identity();
  rect.linear() = calib.R_rect_00;
  const Eigen::Matrix4d expected = (Eigen::Translation3d(t2) * rect * calib.T_cam0_velo).matrix();
  EXPECT_LT((seq.T_camera_lidar.matrix() - expected).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(KittiRaw, RangeRightCameraAndStableWorld) {
  URBANMVS_REQUIRE_DATA(drive, kDrive);
  KittiRawOptions all_options;
  all_options.load_images = false;
  const Sequence all = ReadKittiRaw(drive, all_options);
  KittiRawOptions options;
  options.first_frame = 2;
  options.load_right = true;
  options.grey = true;
  const Sequence some = ReadKittiRaw(drive, options);
  ASSERT_EQ(some.size(), 3);
  EXPECT_EQ(some.frames[0].index, 2);
  EXPECT_EQ(some.frames[0].image.channels(), 1);
  // Frame 2 has the same pose whichever range is read.
  EXPECT_LT((some.frames[0].T_world_camera.matrix() - all.frames[2].T_world_camera.matrix())
                .cwiseAbs()
                .maxCoeff(),
            1e-12);
  const Pose T_right_left =
      some.right_frames[0].T_world_camera.inverse() * some.frames[0].T_world_camera;
  EXPECT_LT(RotationAngle(T_right_left), 1e-9);
  EXPECT_NEAR(T_right_left.translation().norm(), 0.532, 0.01);
  EXPECT_LT(T_right_left.translation().x(), 0);
}

TEST(KittiRaw, OxtsConversionMatchesDevkit) {
  // Two records 10 m apart northwards at latitude 49: Mercator y grows by ~10 m, x stays.
  OxtsRecord a;
  a.lat = 49.0;
  a.lon = 8.4;
  a.alt = 110;
  a.yaw = M_PI / 2;  // heading north
  OxtsRecord b = a;
  b.lat += 10.0 / 6378137.0 * 180 / M_PI;
  const double scale = std::cos(a.lat * M_PI / 180);
  const Pose pa = OxtsToWorldPose(a, scale), pb = OxtsToWorldPose(b, scale);
  const Eigen::Vector3d d = pb.translation() - pa.translation();
  EXPECT_NEAR(d.x(), 0, 1e-6);
  EXPECT_NEAR(d.y(), 10, 1e-3);
  EXPECT_NEAR(d.z(), 0, 1e-12);
  // IMU x (forward) points north when yaw = 90 degrees.
  EXPECT_NEAR((pa.linear() * Eigen::Vector3d::UnitX() - Eigen::Vector3d::UnitY()).norm(), 0, 1e-12);
  // R = Rz(yaw) Ry(pitch) Rx(roll): roll (left side up) turns IMU y (left) towards up.
  OxtsRecord rolled;
  rolled.roll = 0.1;
  const Eigen::Vector3d left = OxtsToWorldPose(rolled, 1).linear() * Eigen::Vector3d::UnitY();
  EXPECT_NEAR(left.z(), std::sin(0.1), 1e-12);
}

// A copy of the real drive's calibration and first two frames' metadata, for one corruption each.
std::string CopyDrive(const std::string& drive, const std::string& name) {
  const fs::path root = TempDir(name);
  const fs::path src_day = fs::path(drive).parent_path();
  for (const char* f : {"calib_cam_to_cam.txt", "calib_velo_to_cam.txt", "calib_imu_to_velo.txt"}) {
    fs::copy_file(src_day / f, root / f);
  }
  const fs::path dst = root / "drive_sync";
  fs::copy(drive, dst, fs::copy_options::recursive);
  fs::permissions(dst, fs::perms::owner_all, fs::perm_options::add);
  for (const auto& e : fs::recursive_directory_iterator(dst)) {
    fs::permissions(e.path(), fs::perms::owner_write | fs::perms::owner_read,
                    fs::perm_options::add);
  }
  return dst.string();
}

TEST(KittiRaw, BadInput) {
  URBANMVS_REQUIRE_DATA(drive, kDrive);
  KittiRawOptions options;
  options.load_scans = true;
  options.load_images = false;
  {
    const std::string d = CopyDrive(drive, "raw_oxts");
    const std::string path = d + "/oxts/data/0000000001.txt";
    std::string record = ReadBytes(path);
    WriteBytes(path, "nan" + record.substr(record.find(' ')));
    ExpectInputError([&] { ReadKittiRaw(d, options); }, path,
                     "line 1: 'nan' is not a finite number");
    WriteBytes(path, record.substr(0, record.size() / 2));
    ExpectInputError([&] { ReadKittiRaw(d, options); }, path, "expected 30 OXTS values, found");
    fs::remove(path);
    ExpectInputError([&] { ReadKittiRaw(d, options); }, path, "No such file");
  }
  {
    const std::string d = CopyDrive(drive, "raw_calib");
    const std::string path = fs::path(d).parent_path().string() + "/calib_cam_to_cam.txt";
    const std::string calib = ReadBytes(path);
    const size_t at = calib.find("P_rect_02:") + 11;
    WriteBytes(path, calib.substr(0, at) + "-nan" + calib.substr(calib.find(' ', at)));
    ExpectInputError([&] { ReadKittiRaw(d, options); }, path,
                     "(P_rect_02): '-nan' is not a finite");
    WriteBytes(path, calib.substr(0, calib.find("S_rect_03")));
    ExpectInputError([&] { ReadKittiRaw(d, options); }, path, "missing P_rect_03");
    fs::remove(path);
    ExpectInputError([&] { ReadKittiRaw(d, options); }, path, "No such file");
    WriteBytes(path, calib);
    const std::string velo = fs::path(d).parent_path().string() + "/calib_velo_to_cam.txt";
    WriteBytes(velo, "R: 1 0 0 0 1 0 0 0 1\nT: 0 0\n");
    ExpectInputError([&] { ReadKittiRaw(d, options); }, velo, "(T): expected 3 numbers, found 2");
    WriteBytes(velo, "R: 1 0 0 0 1 0 0 0 -1\nT: 0 0 0\n");
    ExpectInputError([&] { ReadKittiRaw(d, options); }, velo, "R: not a rotation");
  }
  {
    const std::string d = CopyDrive(drive, "raw_times");
    const std::string path = d + "/image_02/timestamps.txt";
    const std::string times = ReadBytes(path);
    WriteBytes(path, "2011-09-26 13:08:24.9\n2011-09-26 nonsense\n");
    ExpectInputError([&] { ReadKittiRaw(d, options); }, path, "line 2: expected a timestamp");
    WriteBytes(path, times.substr(0, times.find('\n') + 1));
    ExpectInputError([&] { ReadKittiRaw(d, options); }, path, "has 1 timestamps");
    // Two lines swapped: time goes backwards (it was accepted).
    const size_t first = times.find('\n') + 1, second = times.find('\n', first) + 1;
    WriteBytes(path,
               times.substr(first, second - first) + times.substr(0, first) + times.substr(second));
    ExpectInputError([&] { ReadKittiRaw(d, options); }, path, "line 2: time goes backwards");
  }
  {
    // A GPS fix 25,000 km off (latitude + 90 degrees on the equator's scale) was accepted.
    const std::string d = CopyDrive(drive, "raw_oxts_jump");
    const std::string path = d + "/oxts/data/0000000002.txt";
    const std::string record = ReadBytes(path);
    const double lat = std::stod(record.substr(0, record.find(' ')));
    WriteBytes(path, std::to_string(lat - 90) + record.substr(record.find(' ')));
    ExpectInputError([&] { ReadKittiRaw(d, options); }, path, "the position jumps");
  }
  {
    // Image files named .PNG are read like .png (they were ignored: "no images").
    const std::string d = CopyDrive(drive, "raw_upper_case");
    for (const auto& e : fs::directory_iterator(d + "/image_02/data")) {
      fs::rename(e.path(), fs::path(e.path()).replace_extension(".PNG"));
    }
    const Sequence seq = ReadKittiRaw(d, options);
    ASSERT_EQ(seq.size(), 5);
    EXPECT_EQ(seq.frames[0].name, "0000000000.PNG");
  }
  {
    const std::string d = CopyDrive(drive, "raw_velo");
    const std::string path = d + "/velodyne_points/data/0000000003.bin";
    const std::string scan = ReadBytes(path);
    WriteBytes(path, scan.substr(0, scan.size() - 3));
    ExpectInputError([&] { ReadKittiRaw(d, options); }, path, "not a multiple of 16");
    const std::string image = d + "/image_02/data/0000000001.png";
    const std::string png = ReadBytes(image);
    WriteBytes(image, png.substr(0, 100));
    KittiRawOptions with_images;
    ExpectInputError([&] { ReadKittiRaw(d, with_images); }, image, "truncated");
  }
}

// The three calibration files of a recording day with one S_rect_02 line replaced.
std::string WriteRawCalib(const std::string& name, const std::string& size_line) {
  const std::string dir = TempDir(name);
  std::string cam = "R_rect_00: 1 0 0 0 1 0 0 0 1\n";
  for (int k = 0; k < 4; ++k) {
    cam += "P_rect_0" + std::to_string(k) + ": 700 0 600 0 0 700 180 0 0 0 1 0\n";
    cam += k == 2 ? size_line + "\n" : "S_rect_0" + std::to_string(k) + ": 1242 375\n";
  }
  WriteBytes(dir + "/calib_cam_to_cam.txt", cam);
  WriteBytes(dir + "/calib_velo_to_cam.txt", "R: 1 0 0 0 1 0 0 0 1\nT: 0 0 0\n");
  WriteBytes(dir + "/calib_imu_to_velo.txt", "R: 1 0 0 0 1 0 0 0 1\nT: 0 0 0\n");
  return dir;
}

// Found by kitti_raw_calib_fuzzer: an image size beyond int was cast to int (undefined behaviour,
// INT_MIN on x86) instead of being refused.
TEST(KittiRaw, CalibImageSizeOutOfRange) {
  EXPECT_EQ(ReadKittiRawCalib(WriteRawCalib("raw_size_ok", "S_rect_02: 1242 375")).width[2], 1242);
  for (const std::string size : {"1.242e+83 375", "1242 -375", "65537 375", "1242.5 375"}) {
    const std::string dir = WriteRawCalib("raw_size", "S_rect_02: " + size);
    ExpectInputError([&] { ReadKittiRawCalib(dir); }, dir + "/calib_cam_to_cam.txt",
                     "S_rect_02: not an image size in pixels (whole numbers from 1 to 65536)");
  }
}

// Found by kitti_times_fuzzer: a timestamp with a negative hour passed the range check (hour > 23
// only) and overflowed hour * 3600 (undefined behaviour); sscanf's own overflow of a long field was
// undefined too.
TEST(KittiRaw, TimestampFieldsOutOfRange) {
  const std::string day = WriteRawCalib("raw_times_range", "S_rect_02: 2 2");
  const std::string drive = day + "/2011_09_26_drive_0001_sync";
  fs::create_directories(drive + "/image_02/data");
  fs::create_directories(drive + "/oxts/data");
  for (const std::string frame : {"0000000000", "0000000001"}) {
    WritePng(drive + "/image_02/data/" + frame + ".png", ImageU8(2, 2, 3));
    WriteBytes(drive + "/oxts/data/" + frame + ".txt",
               "49.01 8.43 116.4 0.03 0.01 1.57 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0\n");
  }
  KittiRawOptions options;
  options.load_images = false;
  const std::string times = drive + "/image_02/timestamps.txt";
  WriteBytes(times, "2011-09-26 13:08:24.967930880\n2011-09-26 13:08:25.071313664\n");
  EXPECT_NEAR(ReadKittiRaw(drive, options).frames[1].timestamp, 0.103382784, 1e-9);
  for (const std::string second : {"2011-09-26 -609004203:08:25.36", "2011-09-26 13:-8:25.36",
                                   "2011-09-26 99999999999:08:25.36", "-011-09-26 13:08:25.36"}) {
    WriteBytes(times, "2011-09-26 13:08:24.967930880\n" + second + "\n");
    ExpectInputError(
        [&] { ReadKittiRaw(drive, options); }, times,
        "line 2: expected a timestamp 'YYYY-MM-DD hh:mm:ss.fraction', found '" + second);
  }
}

}  // namespace
}  // namespace urbanmvs::io
