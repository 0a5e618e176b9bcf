#include "urbanmvs/io/colmap_model.h"

#include <cmath>
#include <filesystem>
#include <iostream>
#include <string>

#include <gtest/gtest.h>

#include "io_test_util.h"
#include "test_data.h"
#include "urbanmvs/core/error.h"
#include "urbanmvs/io/kitti_odometry.h"

namespace urbanmvs::io {
namespace {

namespace fs = std::filesystem;
using testing::TempDir;

void ExpectSameModel(const ColmapModel& a, const ColmapModel& b) {
  ASSERT_EQ(a.cameras.size(), b.cameras.size());
  for (const auto& [id, c] : a.cameras) {
    const ColmapCamera& d = b.cameras.at(id);
    EXPECT_EQ(c.model, d.model);
    EXPECT_EQ(c.width, d.width);
    EXPECT_EQ(c.height, d.height);
    EXPECT_EQ(c.params, d.params);
  }
  ASSERT_EQ(a.images.size(), b.images.size());
  for (const auto& [id, i] : a.images) {
    const ColmapImage& j = b.images.at(id);
    EXPECT_EQ(i.qvec, j.qvec);
    EXPECT_EQ(i.tvec, j.tvec);
    EXPECT_EQ(i.camera_id, j.camera_id);
    EXPECT_EQ(i.name, j.name);
    EXPECT_EQ(i.points2d, j.points2d);
    EXPECT_EQ(i.point3d_ids, j.point3d_ids);
  }
  ASSERT_EQ(a.points3d.size(), b.points3d.size());
  for (const auto& [id, p] : a.points3d) {
    const ColmapPoint3D& q = b.points3d.at(id);
    ASSERT_EQ(p.xyz, q.xyz) << id;
    ASSERT_EQ(p.color, q.color) << id;
    ASSERT_EQ(p.error, q.error) << id;
    ASSERT_EQ(p.track.size(), q.track.size()) << id;
    for (size_t k = 0; k < p.track.size(); ++k) {
      ASSERT_EQ(p.track[k].image_id, q.track[k].image_id);
      ASSERT_EQ(p.track[k].point2d_idx, q.track[k].point2d_idx);
    }
  }
}

// Two images, three points, one camera of each of two models; odd values to catch formatting
// losses.
ColmapModel MadeUpModel() {
  ColmapModel m;
  m.cameras[1] = {1, "PINHOLE", 640, 480, {500.125, 501.0 / 3, 320.5, 240.25}};
  m.cameras[7] = {7, "SIMPLE_RADIAL", 100, 50, {80.0, 50.5, 25.5, 0.0}};
  ColmapImage a;
  a.image_id = 3;
  a.camera_id = 1;
  a.name = "a.png";
  a.qvec = Eigen::Vector4d(0.9, 0.1, -0.3, std::sqrt(1 - 0.81 - 0.01 - 0.09));
  a.tvec = Eigen::Vector3d(1.0 / 7, -2, 1e-17);
  a.points2d = {{10.5, 20.25}, {0.1, 0.2}, {639.9, 479.9}};
  a.point3d_ids = {5, -1, 9};
  ColmapImage b;
  b.image_id = 4;
  b.camera_id = 7;
  b.name = "sub/b.jpg";
  b.points2d = {{3, 4}};
  b.point3d_ids = {5};
  m.images[3] = a;
  m.images[4] = b;
  m.points3d[5] = {5, Eigen::Vector3d(1, 2, 3), Color(255, 0, 17), 0.5, {{3, 0}, {4, 0}}};
  m.points3d[9] = {9, Eigen::Vector3d(-1e6, M_PI, 1e-300), Color(1, 2, 3), 1.0 / 3, {{3, 2}}};
  m.points3d[11] = {11, Eigen::Vector3d(0, 0, 0), Color(0, 0, 0), 0, {}};
  return m;
}

TEST(ColmapModel, MadeUpRoundTripTextAndBinary) {
  const ColmapModel model = MadeUpModel();
  const std::string text = TempDir("colmap_text"), binary = TempDir("colmap_bin");
  WriteColmapModelText(text, model);
  WriteColmapModelBinary(binary, model);
  const ColmapModel from_text = ReadColmapModel(text);
  const ColmapModel from_binary = ReadColmapModel(binary);
  ExpectSameModel(model, from_text);
  ExpectSameModel(model, from_binary);
  // Writing what was read reproduces the files byte for byte.
  const std::string again = TempDir("colmap_text_again");
  WriteColmapModelText(again, from_text);
  for (const char* f : {"cameras.txt", "images.txt", "points3D.txt"}) {
    EXPECT_EQ(ReadBytes(again + "/" + f), ReadBytes(text + "/" + f)) << f;
  }
  EXPECT_EQ(from_text.images.at(3).NumObserved(), 2u);
  EXPECT_EQ(from_text.FindImage("sub/b.jpg")->image_id, 4u);
  EXPECT_EQ(from_text.FindImage("c.png"), nullptr);
  EXPECT_EQ(ColmapPointCloud(from_text).size(), 3u);
}

TEST(ColmapModel, PinholeConventionAndPose) {
  ColmapCamera c = {2, "SIMPLE_PINHOLE", 100, 80, {90, 50.5, 40.5}};
  PinholeCamera p = PinholeFromColmap(c);
  EXPECT_EQ(p.fx, 90);
  EXPECT_EQ(p.fy, 90);
  EXPECT_EQ(p.cx, 50);
  EXPECT_EQ(p.cy, 40);
  const ColmapCamera back = ColmapFromPinhole(p, 2);
  EXPECT_EQ(back.model, "PINHOLE");
  EXPECT_EQ(back.params, std::vector<double>({90, 90, 50.5, 40.5}));
  ExpectInputError(
      [&] {
        PinholeFromColmap({3, "OPENCV", 10, 10, {9, 9, 5, 5, 0.1, 0, 0, 0}});
      },
      "COLMAP camera 3", "non-zero distortion");
  EXPECT_EQ(PinholeFromColmap({3, "OPENCV", 10, 10, {9, 8, 5, 5, 0, 0, 0, 0}}).fy, 8);
  ExpectInputError(
      [&] {
        PinholeFromColmap({4, "OPENCV_FISHEYE", 10, 10, {9, 9, 5, 5, 0, 0, 0, 0}});
      },
      "COLMAP camera 4", "not a pinhole camera");
  // A COLMAP keypoint is our pixel + 0.5: project a point both ways.
  const Eigen::Vector3d x(0.3, -0.2, 4);
  const Eigen::Vector2d ours = p.Project(x);
  EXPECT_NEAR(ours.x() + 0.5, c.params[0] * x.x() / x.z() + c.params[1], 1e-12);
  // Poses: camera-to-world <-> COLMAP's world-to-camera qvec/tvec.
  Pose T = Pose::Identity();
  T.linear() = Eigen::AngleAxisd(2.5, Eigen::Vector3d(1, -2, 0.5).normalized()).toRotationMatrix();
  T.translation() = Eigen::Vector3d(3, -1, 7);
  ColmapImage image;
  SetColmapPose(T, &image);
  EXPECT_GE(image.qvec[0], 0);
  EXPECT_LT((ColmapTWorldCamera(image).matrix() - T.matrix()).cwiseAbs().maxCoeff(), 1e-12);
  // X_camera = R X_world + t.
  const Eigen::Vector3d world(1, 2, 3);
  const Eigen::Quaterniond q(image.qvec[0], image.qvec[1], image.qvec[2], image.qvec[3]);
  EXPECT_LT(((q * world + image.tvec) - T.inverse() * world).norm(), 1e-12);
}

TEST(ColmapModel, RealKittiSparseModel) {
  URBANMVS_REQUIRE_DATA(dir, "kitti_odometry_04");
  const ColmapModel model = ReadColmapModel(dir + "/colmap_sparse");
  EXPECT_EQ(model.points3d.size(), 13452u);
  EXPECT_EQ(model.images.size(), 51u);
  ASSERT_EQ(model.cameras.size(), 1u);
  size_t observed = 0;
  for (const auto& [id, image] : model.images) observed += image.NumObserved();
  const double per_image = double(observed) / model.images.size();
  std::cout << "COLMAP: " << model.points3d.size() << " points, " << per_image
            << " observed keypoints per image\n";
  EXPECT_GT(per_image, 1200);
  EXPECT_LT(per_image, 1800);

  // The camera is KITTI's camera 2 up to COLMAP's +0.5 pixel-centre shift.
  const KittiOdometryCalib calib = ReadKittiOdometryCalib(dir + "/calib.txt");
  const PinholeCamera kitti = calib.Camera(2, 1226, 370);
  const PinholeCamera colmap = PinholeFromColmap(model.cameras.begin()->second);
  EXPECT_EQ(colmap.width, 1226);
  EXPECT_EQ(colmap.height, 370);
  EXPECT_NEAR(colmap.fx, kitti.fx, 1e-6);
  EXPECT_NEAR(colmap.fy, kitti.fy, 1e-6);
  EXPECT_NEAR(colmap.cx, kitti.cx, 1e-6);
  EXPECT_NEAR(colmap.cy, kitti.cy, 1e-6);

  // COLMAP's world is camera 2 at frame 0: X_colmap = X_kitti + t_2.
  const ColmapImage* first = model.FindImage("000000.png");
  ASSERT_NE(first, nullptr);
  const Pose T0 = ColmapTWorldCamera(*first);
  EXPECT_LT(T0.translation().norm(), 1e-6);
  EXPECT_LT(RotationAngle(T0), 1e-6);
  KittiOdometryOptions options;
  options.load_images = false;
  const Sequence seq = ReadKittiOdometry(dir, options);
  const Pose T_colmap_kitti(Eigen::Translation3d(calib.Offset(2)));
  double worst_translation = 0, worst_rotation = 0;
  for (const Frame& frame : seq.frames) {
    const ColmapImage* image = model.FindImage(frame.name);
    ASSERT_NE(image, nullptr) << frame.name;
    const Pose expected = T_colmap_kitti * frame.T_world_camera;
    const Pose got = ColmapTWorldCamera(*image);
    worst_translation =
        std::max(worst_translation, (got.translation() - expected.translation()).norm());
    worst_rotation = std::max(worst_rotation, RotationAngle(got.inverse() * expected));
  }
  EXPECT_LT(worst_translation, 1e-4);
  EXPECT_LT(worst_rotation, 1e-5);

  // Text and binary round trips through the writers are exact.
  const std::string text = TempDir("colmap_real_text"), binary = TempDir("colmap_real_bin");
  WriteColmapModelText(text, model);
  WriteColmapModelBinary(binary, model);
  ExpectSameModel(model, ReadColmapModelText(text));
  ExpectSameModel(model, ReadColmapModelBinary(binary));
  ExpectSameModel(model, ReadColmapModel(binary));
}

TEST(ColmapModel, BadInput) {
  const ColmapModel model = MadeUpModel();
  {
    const std::string dir = TempDir("colmap_missing");
    ExpectInputError([&] { ReadColmapModel(dir); }, dir, "no COLMAP model");
    ExpectInputError([&] { ReadColmapModel(dir + "/nope"); }, dir + "/nope", "missing folder");
    WriteColmapModelText(dir, model);
    fs::remove(dir + "/points3D.txt");
    ExpectInputError([&] { ReadColmapModel(dir); }, dir + "/points3D.txt", "No such file");
  }
  {
    const std::string dir = TempDir("colmap_text_bad");
    WriteColmapModelText(dir, model);
    const std::string cameras = ReadBytes(dir + "/cameras.txt");
    const std::string images = ReadBytes(dir + "/images.txt");
    const std::string points = ReadBytes(dir + "/points3D.txt");
    WriteBytes(dir + "/cameras.txt", cameras + "9 PINHOLE 10 10 1 nan 2 3\n");
    ExpectInputError([&] { ReadColmapModel(dir); }, dir + "/cameras.txt",
                     "line 6: 'nan' is not a finite number");
    WriteBytes(dir + "/cameras.txt", cameras + "9 PINHOLE 10 10 1 1 2\n");
    ExpectInputError([&] { ReadColmapModel(dir); }, dir + "/cameras.txt",
                     "line 6: PINHOLE needs 4 parameters, found 3");
    // A width that wraps to 160 as an int.
    WriteBytes(dir + "/cameras.txt", cameras + "9 PINHOLE 4294967456 10 1 1 2 3\n");
    ExpectInputError([&] { ReadColmapModel(dir); }, dir + "/cameras.txt",
                     "line 6: image size 4294967456x10");
    WriteBytes(dir + "/cameras.txt", cameras + "9 WEIRD 10 10 1 1 2\n");
    ExpectInputError([&] { ReadColmapModel(dir); }, dir + "/cameras.txt",
                     "unknown camera model 'WEIRD'");
    WriteBytes(dir + "/cameras.txt", cameras);
    // Truncated images.txt: the last keypoint line is gone.
    WriteBytes(dir + "/images.txt", images.substr(0, images.rfind("3 4 5")));
    ExpectInputError([&] { ReadColmapModel(dir); }, dir + "/images.txt",
                     "image without its keypoint line");
    WriteBytes(dir + "/images.txt", images.substr(0, images.rfind(" 5\n")) + "\n");
    ExpectInputError([&] { ReadColmapModel(dir); }, dir + "/images.txt", "come as X Y POINT3D_ID");
    std::string bad_camera = images;
    bad_camera.replace(bad_camera.find(" 7 sub/b.jpg"), 12, " 8 sub/b.jpg");
    WriteBytes(dir + "/images.txt", bad_camera);
    ExpectInputError([&] { ReadColmapModel(dir); }, dir + "/images.txt", "refers to camera 8");
    WriteBytes(dir + "/images.txt", images);
    WriteBytes(dir + "/points3D.txt", points + "12 1 2 3 256 0 0 0.5\n");
    ExpectInputError([&] { ReadColmapModel(dir); }, dir + "/points3D.txt", "colour '256'");
    WriteBytes(dir + "/points3D.txt", points + "12 1 2 3 0 0 0 0.5 3 99\n");
    ExpectInputError([&] { ReadColmapModel(dir); }, dir + "/points3D.txt",
                     "refers to keypoint 99 of image 3");
    WriteBytes(dir + "/points3D.txt", points.substr(0, points.find("\n9 ")) + "\n");
    ExpectInputError([&] { ReadColmapModel(dir); }, dir + "/images.txt", "refers to 3D point 9");
  }
  {
    const std::string dir = TempDir("colmap_bin_bad");
    WriteColmapModelBinary(dir, model);
    for (const char* f : {"cameras.bin", "images.bin", "points3D.bin"}) {
      const std::string path = dir + "/" + f;
      const std::string bytes = ReadBytes(path);
      WriteBytes(path, bytes.substr(0, bytes.size() - 5));
      ExpectInputError([&] { ReadColmapModel(dir); }, path, "truncated");
      WriteBytes(path, bytes + "xyz");
      ExpectInputError([&] { ReadColmapModel(dir); }, path, "3 unexpected bytes");
      std::string huge = bytes;
      huge[6] = 0x7F;  // a count in the exabytes
      WriteBytes(path, huge);
      ExpectInputError([&] { ReadColmapModel(dir); }, path, "truncated or corrupt");
      WriteBytes(path, bytes);
    }
    std::string cameras = ReadBytes(dir + "/cameras.bin");
    cameras[8 + 4] = 99;  // model id of the first camera
    WriteBytes(dir + "/cameras.bin", cameras);
    ExpectInputError([&] { ReadColmapModel(dir); }, dir + "/cameras.bin",
                     "unknown camera model id 99");
    cameras[8 + 4] = 1;
    const double nan = std::nan("");
    std::memcpy(cameras.data() + 8 + 24 + 8, &nan, 8);  // second parameter
    WriteBytes(dir + "/cameras.bin", cameras);
    ExpectInputError([&] { ReadColmapModel(dir); }, dir + "/cameras.bin", "is not finite");
  }
}

}  // namespace
}  // namespace urbanmvs::io
