#include "urbanmvs/io/kitti_odometry.h"

#include <cmath>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <string>

#include <gtest/gtest.h>

#include "io_test_util.h"
#include "test_data.h"
#include "urbanmvs/core/error.h"
#include "urbanmvs/core/log.h"
#include "urbanmvs/io/image_io.h"

namespace urbanmvs::io {
namespace {

namespace fs = std::filesystem;
using testing::TempDir;

// Points of a scan that land in front of the camera and inside its image.
int CountProjected(const LidarScan& scan, const Pose& T_camera_lidar, const PinholeCamera& camera) {
  int count = 0;
  for (const Eigen::Vector4f& p : scan.points) {
    const Eigen::Vector3d x = T_camera_lidar * p.head<3>().cast<double>();
    if (x.z() <= 0.1) continue;
    const Eigen::Vector2d uv = camera.Project(x);
    count += camera.InImage(uv.x(), uv.y());
  }
  return count;
}

TEST(KittiOdometry, RealFrame0SizeScanAndCameraOffset) {
  URBANMVS_REQUIRE_DATA(dir, "kitti_odometry_04");
  KittiOdometryOptions options;
  options.last_frame = 0;
  options.load_scans = true;
  const Sequence seq = ReadKittiOdometry(dir, options);
  ASSERT_EQ(seq.size(), 1);
  const Frame& f = seq.frames[0];
  EXPECT_EQ(f.index, 0);
  EXPECT_EQ(f.name, "000000.png");
  EXPECT_EQ(f.image.width(), 1226);
  EXPECT_EQ(f.image.height(), 370);
  EXPECT_EQ(f.image.channels(), 3);
  EXPECT_EQ(f.camera.width, 1226);
  EXPECT_NEAR(f.camera.fx, 707.0912, 1e-9);
  EXPECT_NEAR(f.camera.cx, 601.8873, 1e-9);
  EXPECT_NEAR(f.camera.cy, 183.1104, 1e-9);
  ASSERT_EQ(seq.scans.size(), 1u);
  const size_t points = seq.scans[0].points.size();
  EXPECT_GT(points, 100000u);
  EXPECT_LT(points, 140000u);
  ASSERT_TRUE(seq.has_lidar_extrinsic);
  const int in_image = CountProjected(seq.scans[0], seq.T_camera_lidar, f.camera);
  EXPECT_GT(in_image, 10000);
  std::cout << "frame 0: " << points << " LiDAR points, " << in_image << " in image 2\n";

  // t_2 = K^-1 P2[:, 3] with P2's full last column (not only P2[0, 3] / fx).
  const KittiOdometryCalib calib = ReadKittiOdometryCalib(dir + "/calib.txt");
  const double fx = 707.0912, cx = 601.8873, cy = 183.1104;
  const double tz = 6.203223e-03;
  const Eigen::Vector3d t2((46.88783 - cx * tz) / fx, (0.1178601 - cy * tz) / fx, tz);
  EXPECT_LT((calib.Offset(2) - t2).norm(), 1e-12);
  EXPECT_NEAR(t2.x(), 0.06103, 1e-4);
  EXPECT_NEAR(t2.y(), -0.00144, 1e-4);
  // Frame 0's camera-0 pose is the identity, so camera 2 sits at -t_2 in the world.
  EXPECT_LT((f.T_world_camera.translation() + t2).norm(), 1e-6);
  EXPECT_LT(RotationAngle(f.T_world_camera), 1e-6);
  // T_camera_lidar = [I | t_2] * Tr.
  const Eigen::Matrix4d expected_lidar = (Eigen::Translation3d(t2) * calib.T_cam0_velo).matrix();
  EXPECT_LT((seq.T_camera_lidar.matrix() - expected_lidar).cwiseAbs().maxCoeff(), 1e-12);
  // LiDAR x points forward: points well ahead of the car are in front of the camera.
  int ahead = 0, in_front = 0;
  for (const Eigen::Vector4f& p : seq.scans[0].points) {
    if (p.x() < 5 || std::abs(p.y()) > p.x()) continue;
    ++ahead;
    in_front += (seq.T_camera_lidar * p.head<3>().cast<double>()).z() > 0;
  }
  EXPECT_GT(ahead, 10000);
  EXPECT_EQ(in_front, ahead);
}

TEST(KittiOdometry, RealPosesRangeStepAndRightCamera) {
  URBANMVS_REQUIRE_DATA(dir, "kitti_odometry_04");
  KittiOdometryOptions options;
  options.load_images = false;
  const Sequence all = ReadKittiOdometry(dir, options);
  ASSERT_EQ(all.size(), 51);
  EXPECT_TRUE(all.frames[50].image.empty());
  EXPECT_EQ(all.frames[50].camera.width, 1226);  // from the PNG header
  const std::vector<Pose> poses = ReadKittiPoses(dir + "/poses/04.txt");
  EXPECT_EQ(poses.size(), 271u);
  const std::vector<double> times = ReadTimes(dir + "/times.txt");
  EXPECT_NEAR(all.frames[1].timestamp, times[1], 1e-12);
  EXPECT_NEAR(all.frames[1].timestamp, 0.1041284, 1e-9);
  double total = 0;
  for (int i = 1; i < all.size(); ++i) {
    const double d = (all.frames[i].T_world_camera.translation() -
                      all.frames[i - 1].T_world_camera.translation())
                         .norm();
    EXPECT_GT(d, 1.0) << i;
    EXPECT_LT(d, 1.8) << i;
    total += d;
    EXPECT_TRUE(IsValidPose(all.frames[i].T_world_camera, 1e-9));
  }
  EXPECT_NEAR(total / 50, 1.35, 0.15);

  options.first_frame = 10;
  options.last_frame = 20;
  options.step = 5;
  options.load_images = true;
  options.grey = true;
  options.load_right = true;
  const Sequence some = ReadKittiOdometry(dir, options);
  ASSERT_EQ(some.size(), 3);
  EXPECT_EQ(some.frames[0].index, 10);
  EXPECT_EQ(some.frames[1].index, 15);
  EXPECT_EQ(some.frames[2].index, 20);
  EXPECT_EQ(some.frames[2].image.channels(), 1);
  ASSERT_EQ(some.right_frames.size(), 3u);
  EXPECT_EQ(some.right_frames[1].image.channels(), 1);
  // The same pose as in the full read, and the stereo baseline |t_3 - t_2| = 0.532 m along x.
  EXPECT_LT((some.frames[1].T_world_camera.matrix() - all.frames[15].T_world_camera.matrix())
                .cwiseAbs()
                .maxCoeff(),
            1e-12);
  const Pose T_right_left =
      some.right_frames[1].T_world_camera.inverse() * some.frames[1].T_world_camera;
  EXPECT_LT(RotationAngle(T_right_left), 1e-9);
  EXPECT_NEAR(T_right_left.translation().x(),
              -333.4597 / 707.0912 - 46.88783 / 707.0912 +
                  601.8873 * (6.203223e-03 - 3.318498e-03) / 707.0912,
              1e-9);
  EXPECT_NEAR(T_right_left.translation().norm(), 0.5355, 0.001);
}

// A tiny made-up stereo sequence with scans and a LiDAR extrinsic.
Sequence MadeUpSequence() {
  Sequence seq;
  PinholeCamera camera;
  camera.width = 8;
  camera.height = 6;
  camera.fx = 7.5;
  camera.fy = 7.25;
  camera.cx = 3.6;
  camera.cy = 2.4;
  const Eigen::Vector3d t3(-0.54, 0.001, -0.002);  // X_right = X_left + t3
  for (int i = 0; i < 3; ++i) {
    Frame f;
    f.index = i;
    f.timestamp = 0.1 * i + 0.05;
    f.camera = camera;
    f.T_world_camera = Pose::Identity();
    f.T_world_camera.linear() =
        Eigen::AngleAxisd(0.1 * i, Eigen::Vector3d(0.2, 1, 0.1).normalized()).toRotationMatrix();
    f.T_world_camera.translation() = Eigen::Vector3d(0.3 * i, -0.01 * i, 1.1 * i);
    f.image = ImageU8(8, 6, 3);
    for (size_t k = 0; k < f.image.size(); ++k) f.image.data()[k] = static_cast<uint8_t>(k * 3 + i);
    Frame r = f;
    r.camera.fx = 7.6;
    r.T_world_camera = f.T_world_camera * Eigen::Translation3d(-t3);
    for (size_t k = 0; k < r.image.size(); ++k) r.image.data()[k] = static_cast<uint8_t>(k * 5 + i);
    seq.frames.push_back(f);
    seq.right_frames.push_back(r);
    LidarScan scan;
    for (int k = 0; k < 10 + i; ++k) scan.points.emplace_back(k * 0.5f, -k * 0.25f, 1.5f, 0.1f * k);
    seq.scans.push_back(scan);
  }
  seq.T_camera_lidar.linear() =
      Eigen::AngleAxisd(-M_PI / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  seq.T_camera_lidar.translation() = Eigen::Vector3d(0.05, -0.08, -0.27);
  seq.has_lidar_extrinsic = true;
  return seq;
}

TEST(KittiOdometry, WriteReadRoundTrip) {
  const std::string dir = TempDir("odometry_roundtrip");
  const Sequence seq = MadeUpSequence();
  WriteKittiOdometry(dir, seq);
  KittiOdometryOptions options;
  options.load_right = true;
  options.load_scans = true;
  const Sequence back = ReadKittiOdometry(dir, options);
  ASSERT_EQ(back.size(), 3);
  ASSERT_EQ(back.right_frames.size(), 3u);
  ASSERT_EQ(back.scans.size(), 3u);
  for (int i = 0; i < 3; ++i) {
    for (bool right : {false, true}) {
      const Frame& a = right ? seq.right_frames[i] : seq.frames[i];
      const Frame& b = right ? back.right_frames[i] : back.frames[i];
      EXPECT_EQ(b.index, i);
      EXPECT_NEAR(b.timestamp, a.timestamp, 1e-12);
      EXPECT_EQ(b.camera.width, 8);
      EXPECT_NEAR(b.camera.fx, a.camera.fx, 1e-11);
      EXPECT_NEAR(b.camera.fy, a.camera.fy, 1e-11);
      EXPECT_NEAR(b.camera.cx, a.camera.cx, 1e-11);
      EXPECT_NEAR(b.camera.cy, a.camera.cy, 1e-11);
      EXPECT_LT((b.T_world_camera.matrix() - a.T_world_camera.matrix()).cwiseAbs().maxCoeff(),
                1e-10)
          << "frame " << i << (right ? " right" : "");
      EXPECT_EQ(b.image.vector(), a.image.vector());
    }
    EXPECT_EQ(back.scans[i].points, seq.scans[i].points);
  }
  EXPECT_TRUE(back.has_lidar_extrinsic);
  EXPECT_LT((back.T_camera_lidar.matrix() - seq.T_camera_lidar.matrix()).cwiseAbs().maxCoeff(),
            1e-11);
  // Writing again over the same folder is fine; a longer stale sequence is refused.
  WriteKittiOdometry(dir, seq);
  Sequence shorter = seq;
  shorter.frames.pop_back();
  shorter.right_frames.pop_back();
  shorter.scans.pop_back();
  ExpectInputError([&] { WriteKittiOdometry(dir, shorter); }, dir + "/image_2/000002.png",
                   "exists already");
  // A right camera that is rotated against the left is no rectified rig.
  Sequence rotated = seq;
  rotated.right_frames[1].T_world_camera.linear() =
      rotated.right_frames[1].T_world_camera.linear() *
      Eigen::AngleAxisd(0.01, Eigen::Vector3d::UnitY()).toRotationMatrix();
  ExpectInputError([&] { WriteKittiOdometry(TempDir("rotated"), rotated); }, "rotated",
                   "not a rectified partner");
}

// Copies the made-up sequence into a fresh folder for one corruption.
std::string FreshCopy(const std::string& name) {
  const std::string dir = TempDir(name);
  WriteKittiOdometry(dir, MadeUpSequence());
  return dir;
}

std::string Line(const std::string& text, int index) {
  size_t start = 0;
  for (int i = 0; i < index; ++i) start = text.find('\n', start) + 1;
  return text.substr(start, text.find('\n', start) - start);
}

TEST(KittiOdometry, BadInput) {
  KittiOdometryOptions options;
  options.load_scans = true;
  {
    const std::string dir = TempDir("odo_missing");
    ExpectInputError([&] { ReadKittiOdometry(dir, options); }, dir + "/calib.txt", "No such file");
  }
  {  // NaN in the calibration
    const std::string dir = FreshCopy("odo_nan_calib");
    std::string calib = ReadBytes(dir + "/calib.txt");
    const std::string p2 = Line(calib, 2);
    calib.replace(calib.find(p2), p2.size(), "P2: nan" + p2.substr(p2.find(' ', 4)));
    WriteBytes(dir + "/calib.txt", calib);
    ExpectInputError([&] { ReadKittiOdometry(dir, options); }, dir + "/calib.txt",
                     "line 3 (P2): 'nan' is not a finite number");
  }
  {  // one image of another size: its intrinsics would be wrong (it used to be read with them)
    const std::string dir = FreshCopy("odo_image_size");
    const Sequence seq = ReadKittiOdometry(dir, options);
    const int w = seq.frames[0].camera.width, h = seq.frames[0].camera.height;
    WritePng(dir + "/image_2/" + seq.frames[1].name, ImageU8(w + 40, h + 16, 1, 100));
    ExpectInputError([&] { ReadKittiOdometry(dir, options); },
                     dir + "/image_2/" + seq.frames[1].name,
                     StrCat("is ", w + 40, "x", h + 16, ", but ", seq.frames[0].name));
  }
  {  // times.txt going backwards (it was accepted)
    const std::string dir = FreshCopy("odo_times_back");
    WriteBytes(dir + "/times.txt", "0.0\n0.2\n0.1\n");
    ExpectInputError([&] { ReadKittiOdometry(dir, options); }, dir + "/times.txt",
                     "line 3: time goes backwards");
  }
  {  // a truncated calibration: P3 and Tr are cut
    const std::string dir = FreshCopy("odo_cut_calib");
    const std::string calib = ReadBytes(dir + "/calib.txt");
    WriteBytes(dir + "/calib.txt", calib.substr(0, calib.find("P3:") + 40));
    ExpectInputError([&] { ReadKittiOdometryCalib(dir + "/calib.txt"); }, dir + "/calib.txt",
                     "line 4 (P3): expected 12 numbers, found");
    WriteBytes(dir + "/calib.txt", calib.substr(0, calib.find("P3:")));
    ExpectInputError([&] { ReadKittiOdometryCalib(dir + "/calib.txt"); }, dir + "/calib.txt",
                     "missing P3");
    WriteBytes(dir + "/calib.txt", "garbage header\n" + calib);
    ExpectInputError([&] { ReadKittiOdometryCalib(dir + "/calib.txt"); }, dir + "/calib.txt",
                     "line 1: expected 'KEY: values'");
    WriteBytes(dir + "/calib.txt", calib + calib);
    ExpectInputError([&] { ReadKittiOdometryCalib(dir + "/calib.txt"); }, dir + "/calib.txt",
                     "P0 appears twice");
  }
  {  // a projection that is not K [I | t]
    const std::string dir = FreshCopy("odo_bad_p");
    KittiOdometryCalib calib = ReadKittiOdometryCalib(dir + "/calib.txt");
    calib.P[1](2, 0) = 0.5;
    WriteKittiOdometryCalib(dir + "/calib.txt", calib);
    ExpectInputError([&] { ReadKittiOdometryCalib(dir + "/calib.txt"); }, dir + "/calib.txt",
                     "P1: not a rectified projection");
  }
  {  // NaN and a short line in the poses; a matrix that is no rotation
    const std::string dir = FreshCopy("odo_bad_poses");
    const std::string path = dir + "/poses/00.txt";
    const std::string poses = ReadBytes(path);
    const std::string line1 = Line(poses, 1);
    std::string nan_poses = poses;
    nan_poses.replace(nan_poses.find(line1), line1.size(),
                      line1.substr(0, line1.rfind(' ')) + " NaN");
    WriteBytes(path, nan_poses);
    ExpectInputError([&] { ReadKittiOdometry(dir, options); }, path,
                     "line 2: 'NaN' is not a finite number");
    WriteBytes(path, poses.substr(0, poses.size() - 20));
    ExpectInputError([&] { ReadKittiOdometry(dir, options); }, path,
                     "line 3: expected 12 numbers (a 3x4 pose), found 11");
    WriteBytes(path, "2 0 0 0 0 1 0 0 0 0 1 0\n" + poses);
    ExpectInputError([&] { ReadKittiPoses(path); }, path, "line 1: not a rotation");
    // Fewer poses than images.
    WriteBytes(path, poses.substr(0, poses.find('\n') + 1));
    ExpectInputError([&] { ReadKittiOdometry(dir, options); }, path, "has 1 poses, but");
    fs::remove(path);
    ExpectInputError([&] { ReadKittiOdometry(dir, options); }, dir, "no poses");
    WriteBytes(path, poses);
    WriteBytes(dir + "/poses/01.txt", poses);
    ExpectInputError([&] { ReadKittiOdometry(dir, options); }, dir + "/poses",
                     "holds 2 pose files");
    options.poses_path = path;
    EXPECT_EQ(ReadKittiOdometry(dir, options).size(), 3);
    options.poses_path.clear();
  }
  {  // timestamps: NaN and too few
    const std::string dir = FreshCopy("odo_bad_times");
    WriteBytes(dir + "/times.txt", "0\nnan\n0.2\n");
    ExpectInputError([&] { ReadKittiOdometry(dir, options); }, dir + "/times.txt",
                     "line 2: 'nan' is not a finite number");
    WriteBytes(dir + "/times.txt", "0\n0.1\n");
    ExpectInputError([&] { ReadKittiOdometry(dir, options); }, dir + "/times.txt",
                     "has 2 timestamps");
  }
  {  // velodyne: size not a multiple of 16, empty, NaN point, missing
    const std::string dir = FreshCopy("odo_bad_velodyne");
    const std::string path = dir + "/velodyne/000001.bin";
    const std::string scan = ReadBytes(path);
    WriteBytes(path, scan.substr(0, scan.size() - 6));
    ExpectInputError([&] { ReadKittiOdometry(dir, options); }, path, "is not a multiple of 16");
    WriteBytes(path, "");
    ExpectInputError([&] { ReadVelodyneBin(path); }, path, "empty scan");
    std::string nan_scan = scan;
    const float nan = std::nanf("");
    std::memcpy(nan_scan.data() + 16 * 2 + 4, &nan, 4);
    WriteBytes(path, nan_scan);
    ExpectInputError([&] { ReadVelodyneBin(path); }, path, "point 2 is not finite");
    fs::remove(path);
    ExpectInputError([&] { ReadKittiOdometry(dir, options); }, path, "No such file");
  }
  {  // images: a truncated one, a missing folder, an empty range, masks of the wrong size
    const std::string dir = FreshCopy("odo_bad_images");
    const std::string path = dir + "/image_2/000001.png";
    const std::string png = ReadBytes(path);
    WriteBytes(path, png.substr(0, png.size() / 2));
    ExpectInputError([&] { ReadKittiOdometry(dir, options); }, path, "truncated");
    WriteBytes(path, png);
    KittiOdometryOptions range = options;
    range.first_frame = 7;
    ExpectInputError([&] { ReadKittiOdometry(dir, range); }, dir + "/image_2",
                     "no frames in range 7: (the folder holds frames 0 to 2)");
    KittiOdometryOptions masked = options;
    masked.mask_dir = dir + "/masks";
    fs::create_directories(masked.mask_dir);
    ExpectInputError([&] { ReadKittiOdometry(dir, masked); }, masked.mask_dir + "/000000.png.png",
                     "missing mask");
    for (int i = 0; i < 3; ++i) {
      WritePng(masked.mask_dir + "/00000" + std::to_string(i) + ".png.png", ImageU8(8, 6, 1, 255));
    }
    WritePng(masked.mask_dir + "/000002.png.png", ImageU8(8, 5, 1, 255));
    ExpectInputError([&] { ReadKittiOdometry(dir, masked); }, masked.mask_dir + "/000002.png.png",
                     "mask is 8x5, expected 8x6");
    WritePng(masked.mask_dir + "/000002.png.png", ImageU8(8, 6, 1, 0));
    EXPECT_TRUE(ReadKittiOdometry(dir, masked).frames[2].Masked(3, 3));
    fs::remove_all(dir + "/image_2");
    ExpectInputError([&] { ReadKittiOdometry(dir, options); }, dir + "/image_2", "missing folder");
  }
  // Options are checked before any file is read.
  KittiOdometryOptions bad;
  bad.step = 0;
  std::string error;
  EXPECT_FALSE(bad.Check(&error));
  EXPECT_EQ(error, "step: must be >= 1 (is 0)");
  bad.step = 1;
  bad.camera = 3;
  bad.load_right = true;
  EXPECT_FALSE(bad.Check(&error));
  EXPECT_NE(error.find("camera"), std::string::npos);
  EXPECT_THROW(ReadKittiOdometry("/nonexistent", bad), std::invalid_argument);
}

TEST(KittiOdometry, RealVelodyneTruncatedCopy) {
  URBANMVS_REQUIRE_DATA(dir, "kitti_odometry_04");
  const std::string real = dir + "/velodyne/000000.bin";
  const LidarScan scan = ReadVelodyneBin(real);
  EXPECT_EQ(scan.points.size() * 16, fs::file_size(real));
  const std::string tmp = TempDir("velo_cut");
  const std::string bytes = ReadBytes(real);
  WriteBytes(tmp + "/cut.bin", bytes.substr(0, bytes.size() - 7));
  ExpectInputError([&] { ReadVelodyneBin(tmp + "/cut.bin"); }, tmp + "/cut.bin",
                   "not a multiple of 16");
  WriteVelodyneBin(tmp + "/copy.bin", scan);
  EXPECT_EQ(ReadBytes(tmp + "/copy.bin"), bytes);
}

}  // namespace
}  // namespace urbanmvs::io
