#include "urbanmvs/eval/lidar_ground_truth.h"

#include <cmath>
#include <limits>
#include <string>

#include <gtest/gtest.h>

#include "urbanmvs/core/error.h"

namespace urbanmvs::eval {
namespace {

// 20x10 image, f = 10 px, principal point (10, 5): a point (x, y, z) lands at (10 + 10 x / z, 5 +
// 10 y / z).
PinholeCamera SmallCamera() {
  PinholeCamera c;
  c.width = 20, c.height = 10, c.fx = c.fy = 10, c.cx = 10, c.cy = 5;
  return c;
}

Eigen::Vector4f P(float x, float y, float z) { return {x, y, z, 0.5f}; }

TEST(ProjectLidarDepth, NearestPointPerNearestPixelCentre) {
  LidarScan scan;
  scan.points = {
      P(0, 0, 10),       // (10, 5), depth 10
      P(0, 0, 8),        // same pixel, nearer: wins
      P(0.44f, 0, 10),   // u = 10.44 -> pixel 10 ... but at depth 10 it loses to the 8 m point
      P(0.56f, 0, 10),   // u = 10.56 -> pixel 11
      P(0, 0, -5),       // behind the camera
      P(-10.6f, 0, 10),  // u = -0.6 -> outside
      P(-10.4f, 0, 10),  // u = -0.4 -> pixel 0
      P(0, 2, 80),       // (10, 5.25) -> pixel (10, 5) again, but 80 m is farther
      P(1, 2, 80),       // depth exactly 80 is in range; (10.125, 5.25) -> (10, 5) again
      P(0, 3, 80.5f),    // beyond 80 m: dropped
      P(0, 0, 0.05f),    // nearer than 0.1 m: dropped, the range is (0.1, 80]
      P(std::numeric_limits<float>::quiet_NaN(), 0, 10),
  };
  LidarDepthStats stats;
  const ImageF depth = ProjectLidarDepth(scan, Pose::Identity(), SmallCamera(), 0.1, 80, &stats);
  EXPECT_FLOAT_EQ(depth(10, 5), 8.0f);
  EXPECT_FLOAT_EQ(depth(11, 5), 10.0f);
  EXPECT_FLOAT_EQ(depth(0, 5), 10.0f);
  EXPECT_EQ(stats.num_points, 12u);
  EXPECT_EQ(stats.num_invalid, 1u);
  EXPECT_EQ(stats.num_in_range, 8u);  // all but behind, 80.5 m, 0.1 m, NaN
  EXPECT_EQ(stats.num_in_image, 7u);  // minus u = -0.6
  EXPECT_EQ(stats.num_pixels, 3u);
  int nonzero = 0;
  for (float d : depth.vector()) nonzero += d > 0;
  EXPECT_EQ(nonzero, 3);
}

TEST(ProjectLidarDepth, AppliesTheExtrinsic) {
  // The LiDAR 5 m behind and 1 m to the left (x = -1) of the camera: X_camera = X_lidar + (1, 0,
  // -5).
  Pose T_camera_lidar = Pose::Identity();
  T_camera_lidar.translation() = Eigen::Vector3d(1, 0, -5);
  LidarScan scan;
  scan.points = {P(-1, 0, 15)};  // camera (0, 0, 10) -> (10, 5)
  const ImageF depth = ProjectLidarDepth(scan, T_camera_lidar, SmallCamera());
  EXPECT_FLOAT_EQ(depth(10, 5), 10.0f);
}

TEST(ProjectLidarDepth, RejectsBadCameraPoseAndRange) {
  LidarScan scan;
  PinholeCamera bad = SmallCamera();
  bad.fx = 0;
  EXPECT_THROW(ProjectLidarDepth(scan, Pose::Identity(), bad), InputError);
  Pose nan_pose = Pose::Identity();
  nan_pose.translation().x() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(ProjectLidarDepth(scan, nan_pose, SmallCamera()), InputError);
  EXPECT_THROW(ProjectLidarDepth(scan, Pose::Identity(), SmallCamera(), 10, 5), InputError);
}

TEST(OcclusionFilter, DropsFarPointsBesideNearOnesWithinTheWindow) {
  ImageF depth(20, 20, 1, 0.0f);
  depth(5, 5) = 5;     // the occluder
  depth(8, 5) = 20;    // 3 px to the right: inside the 7x7 window, 5 < 0.9 * 20 -> dropped
  depth(8, 8) = 20;    // 3 px diagonally: inside (the window is square) -> dropped
  depth(9, 5) = 20;    // 4 px away: outside every window holding the occluder -> kept
  depth(5, 8) = 5.4f;  // inside, but 5 >= 0.9 * 5.4 = 4.86 (less than 10% nearer) -> kept
  depth(2, 2) = 30;    // inside (3 px up-left); 5 < 27 -> dropped
  size_t removed = 0;
  const ImageF out = OcclusionFilter(depth, 7, 0.9, &removed);
  EXPECT_EQ(removed, 3u);
  EXPECT_FLOAT_EQ(out(5, 5), 5.0f);
  EXPECT_FLOAT_EQ(out(8, 5), 0.0f);
  EXPECT_FLOAT_EQ(out(8, 8), 0.0f);
  EXPECT_FLOAT_EQ(out(2, 2), 0.0f);
  EXPECT_FLOAT_EQ(out(9, 5), 20.0f);
  EXPECT_FLOAT_EQ(out(5, 8), 5.4f);

  // A 9x9 window reaches (9, 5) too.
  EXPECT_FLOAT_EQ(OcclusionFilter(depth, 9, 0.9)(9, 5), 0.0f);
  // Window 1 keeps everything.
  EXPECT_FLOAT_EQ(OcclusionFilter(depth, 1, 0.9)(8, 5), 20.0f);
}

TEST(OcclusionFilter, WorksAtTheBorderAndRejectsBadParameters) {
  ImageF depth(4, 4, 1, 0.0f);
  depth(0, 0) = 2;
  depth(3, 3) = 10;  // 3 px diagonally from the corner point
  size_t removed = 0;
  const ImageF out = OcclusionFilter(depth, 7, 0.9, &removed);
  EXPECT_EQ(removed, 1u);
  EXPECT_FLOAT_EQ(out(0, 0), 2.0f);
  EXPECT_THROW(OcclusionFilter(depth, 4, 0.9), InputError);
  EXPECT_THROW(OcclusionFilter(depth, 0, 0.9), InputError);
  EXPECT_THROW(OcclusionFilter(depth, 7, 0.0), InputError);
  EXPECT_THROW(OcclusionFilter(depth, 7, 1.5), InputError);
}

TEST(GroundTruthFromLidar, ProjectsThenFilters) {
  LidarScan scan;
  // A pole at 5 m (pixel (10, 5)) and the ground behind it at 20 m two pixels to the right, (12,
  // 5).
  scan.points = {P(0, 0, 5), P(4, 0, 20), P(0, 0, 30)};
  LidarDepthStats stats;
  const ImageF gt = GroundTruthFromLidar(scan, Pose::Identity(), SmallCamera(), {}, &stats);
  EXPECT_FLOAT_EQ(gt(10, 5), 5.0f);
  EXPECT_FLOAT_EQ(gt(12, 5), 0.0f);
  EXPECT_EQ(stats.num_pixels, 2u);
  EXPECT_EQ(stats.num_occluded, 1u);
  EXPECT_EQ(stats.num_gt_pixels, 1u);

  LidarDepthOptions bad;
  bad.occlusion_window = 6;
  std::string error;
  EXPECT_FALSE(bad.Check(&error));
  EXPECT_EQ(error, "occlusion_window: must be odd (is 6)");
  EXPECT_THROW(GroundTruthFromLidar(scan, Pose::Identity(), SmallCamera(), bad), InputError);
}

}  // namespace
}  // namespace urbanmvs::eval
