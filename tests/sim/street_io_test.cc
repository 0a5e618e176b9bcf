// A written street reads back through the io layer's readers exactly as generated.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "street_fixture.h"
#include "test_data.h"
#include "urbanmvs/core/error.h"
#include "urbanmvs/io/colmap_model.h"
#include "urbanmvs/io/depth_io.h"
#include "urbanmvs/io/image_io.h"
#include "urbanmvs/io/kitti_odometry.h"
#include "urbanmvs/sim/street_io.h"

namespace urbanmvs::sim {
namespace {

namespace fs = std::filesystem;

SyntheticStreet SmallWrittenStreet() {
  SyntheticStreetOptions o = testing::SmallStreetOptions();
  o.num_frames = 4;
  o.lidar_azimuth_step = 0.5;
  return GenerateStreet(o);
}

TEST(StreetIo, KittiLayoutReadsBackAsGenerated) {
  const SyntheticStreet street = SmallWrittenStreet();
  const std::string dir = urbanmvs::testing::TempDir("sim_street_io") + "/street";
  StreetWriteOptions write;
  write.normals = true;
  WriteStreet(dir, street, write);

  io::KittiOdometryOptions read;
  read.load_right = true;
  read.load_scans = true;
  const Sequence seq = io::ReadKittiOdometry(dir, read);
  ASSERT_EQ(seq.size(), 4);
  ASSERT_EQ(seq.right_frames.size(), 4u);
  ASSERT_EQ(seq.scans.size(), 4u);
  EXPECT_TRUE(seq.has_lidar_extrinsic);
  EXPECT_LT((seq.T_camera_lidar.matrix() - street.sequence.T_camera_lidar.matrix()).norm(), 1e-6);
  for (int k = 0; k < 4; ++k) {
    const Frame& a = street.sequence.frames[k];
    const Frame& b = seq.frames[k];
    EXPECT_EQ(b.name, a.name);
    EXPECT_LT((b.T_world_camera.matrix() - a.T_world_camera.matrix()).norm(), 1e-6);
    EXPECT_NEAR(b.camera.fx, a.camera.fx, 1e-6);
    EXPECT_NEAR(b.camera.cx, a.camera.cx, 1e-6);
    EXPECT_NEAR(b.camera.cy, a.camera.cy, 1e-6);
    EXPECT_EQ(b.image.vector(), a.image.vector());
    EXPECT_EQ(seq.right_frames[k].image.vector(), street.sequence.right_frames[k].image.vector());
    const Eigen::Vector3d baseline =
        (seq.frames[k].T_world_camera.inverse() * seq.right_frames[k].T_world_camera).translation();
    EXPECT_NEAR((baseline - Eigen::Vector3d(0.54, 0, 0)).norm(), 0, 1e-6);
    ASSERT_EQ(seq.scans[k].points.size(), street.sequence.scans[k].points.size());
    EXPECT_EQ(seq.scans[k].points, street.sequence.scans[k].points);

    // Ground truth: depth to 1/512 m (KITTI PNG), exact normals and labels.
    const ImageF depth = io::ReadDepthPng(dir + "/depth_gt/" + a.name);
    ASSERT_TRUE(depth.SameShape(street.depth[k]));
    double max_error = 0;
    for (size_t i = 0; i < depth.size(); ++i) {
      ASSERT_EQ(depth.data()[i] > 0, street.depth[k].data()[i] > 0);
      max_error =
          std::max<double>(max_error, std::abs(depth.data()[i] - street.depth[k].data()[i]));
    }
    EXPECT_LE(max_error, 1.0 / 512 + 1e-6);
    const ImageF normal =
        io::ReadPfm(dir + "/normal_gt/" + fs::path(a.name).stem().string() + ".pfm");
    EXPECT_EQ(normal.vector(), street.normal[k].vector());
    EXPECT_EQ(io::ReadImage(dir + "/labels_gt/" + a.name).vector(), street.labels[k].vector());
  }
}

TEST(StreetIo, KeypointsBecomeAColmapModel) {
  const SyntheticStreet street = SmallWrittenStreet();
  ASSERT_GT(street.keypoints.size(), 300u);
  const std::string dir = urbanmvs::testing::TempDir("sim_street_colmap");
  WriteStreet(dir, street);
  const io::ColmapModel model = io::ReadColmapModel(dir + "/colmap_sparse");
  ASSERT_EQ(model.cameras.size(), 1u);
  const PinholeCamera camera = io::PinholeFromColmap(model.cameras.at(1));
  EXPECT_NEAR(camera.cx, street.sequence.frames[0].camera.cx, 1e-9);
  ASSERT_EQ(model.images.size(), 4u);
  ASSERT_EQ(model.points3d.size(), street.keypoints.size());
  size_t observations = 0;
  for (const SimKeypoint& kp : street.keypoints) observations += kp.observations.size();
  size_t observed = 0;
  for (const auto& [id, image] : model.images) {
    observed += image.NumObserved();
    const Frame& frame = street.sequence.frames[id - 1];
    EXPECT_EQ(image.name, frame.name);
    EXPECT_LT((io::ColmapTWorldCamera(image).matrix() - frame.T_world_camera.matrix()).norm(),
              1e-9);
  }
  EXPECT_EQ(observed, observations);
  // Every track element reprojects near its 2D point (COLMAP's +0.5 convention undone): within the
  // pixel noise for inliers; the stored error is the track's mean.
  double sum = 0;
  int count = 0;
  for (const auto& [id, point] : model.points3d) {
    const SimKeypoint& kp = street.keypoints[id - 1];
    EXPECT_EQ(point.xyz, kp.position);
    ASSERT_EQ(point.track.size(), kp.observations.size());
    if (kp.outlier) continue;
    for (const io::ColmapTrackElement& t : point.track) {
      const io::ColmapImage& image = model.images.at(t.image_id);
      const Frame& frame = street.sequence.frames[t.image_id - 1];
      const Eigen::Vector2d uv = frame.camera.Project(frame.T_world_camera.inverse() * point.xyz);
      sum += (uv - (image.points2d[t.point2d_idx] - Eigen::Vector2d(0.5, 0.5))).norm();
      ++count;
    }
  }
  // Inlier tracks: depth noise 1 % and pixel noise 0.5 px reproject within about a pixel on
  // average.
  EXPECT_LT(sum / count, 1.5);
}

TEST(StreetIo, SummaryCountsWhatTheStreetHolds) {
  const SyntheticStreet street = SmallWrittenStreet();
  const StreetSummary s = Summarize(street);
  EXPECT_EQ(s.num_frames, 4);
  EXPECT_EQ(s.width, 320);
  EXPECT_TRUE(s.has_right);
  EXPECT_GT(s.min_points_per_scan, 40000u);  // 64 x 720 firings at 0.5 degrees
  EXPECT_LE(s.max_points_per_scan, 64u * 720u);
  EXPECT_EQ(s.num_keypoints, street.keypoints.size());
  EXPECT_GE(s.mean_observations, 2.0);
  EXPECT_GT(s.min_depth, 1.0);
  EXPECT_LT(s.max_depth, 3 + 60 + 1e-3);
  double total = 0;
  for (double f : s.label_fraction) total += f;
  EXPECT_NEAR(total, 1.0, 1e-12);
  EXPECT_GT(s.textureless_fraction, 0.03);
  EXPECT_LT(s.textureless_fraction, 0.4);
}

TEST(StreetIo, InconsistentStreetIsRejected) {
  SyntheticStreet street = SmallWrittenStreet();
  street.depth.pop_back();
  const std::string dir = urbanmvs::testing::TempDir("sim_street_bad");
  try {
    WriteStreet(dir, street);
    FAIL() << "no exception";
  } catch (const InputError& e) {
    EXPECT_EQ(e.source(), dir);
    EXPECT_NE(e.problem().find("4 frames but 3 depth"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace urbanmvs::sim
