// The ground-truth protocol and the seed/eval split on a real KITTI frame (skipped when the data is
// absent).
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "test_data.h"
#include "urbanmvs/eval/depth_metrics.h"
#include "urbanmvs/eval/lidar_ground_truth.h"
#include "urbanmvs/eval/scan_split.h"
#include "urbanmvs/io/kitti_odometry.h"

namespace urbanmvs::eval {
namespace {

Sequence ReadFrame0(const std::string& dir) {
  io::KittiOdometryOptions options;
  options.first_frame = 0;
  options.last_frame = 0;
  options.load_images = false;
  options.load_scans = true;
  Sequence seq = io::ReadKittiOdometry(dir, options);
  EXPECT_EQ(seq.size(), 1);
  EXPECT_EQ(seq.scans.size(), 1u);
  EXPECT_TRUE(seq.has_lidar_extrinsic);
  return seq;
}

size_t CountDepth(const ImageF& depth) {
  size_t n = 0;
  for (float d : depth.vector()) n += d > 0;
  return n;
}

TEST(KittiGroundTruth, Frame0HasAbout20kPixelsAfterTheOcclusionFilter) {
  URBANMVS_REQUIRE_DATA(dir, "kitti_odometry_04");
  const Sequence seq = ReadFrame0(dir);
  const PinholeCamera& camera = seq.frames[0].camera;
  ASSERT_EQ(camera.width, 1226);
  ASSERT_EQ(camera.height, 370);
  LidarDepthStats stats;
  const ImageF gt = GroundTruthFromLidar(seq.scans[0], seq.T_camera_lidar, camera, {}, &stats);
  std::printf(
      "frame 0: %zu points, %zu in range, %zu in the image, %zu pixels, %zu occluded, %zu GT "
      "pixels\n",
      stats.num_points, stats.num_in_range, stats.num_in_image, stats.num_pixels,
      stats.num_occluded, stats.num_gt_pixels);
  EXPECT_GT(stats.num_points, 100000u);
  EXPECT_GE(stats.num_gt_pixels, 12000u);
  EXPECT_LE(stats.num_gt_pixels, 30000u);
  EXPECT_GT(stats.num_occluded, 0u);
  EXPECT_EQ(CountDepth(gt), stats.num_gt_pixels);
  EXPECT_EQ(stats.num_gt_pixels + stats.num_occluded, stats.num_pixels);
  for (float d : gt.vector()) {
    if (d > 0) {
      EXPECT_GT(d, 0.1f);
      EXPECT_LE(d, 80.0f);
    }
  }
  // Ground truth against itself is perfect and complete.
  const DepthMetrics self = ComputeDepthMetrics(gt, gt);
  EXPECT_EQ(self.num_evaluated, stats.num_gt_pixels);
  EXPECT_DOUBLE_EQ(self.abs_rel, 0.0);
}

TEST(KittiGroundTruth, SplitIsDisjointAndMatchesTheFraction) {
  URBANMVS_REQUIRE_DATA(dir, "kitti_odometry_04");
  const Sequence seq = ReadFrame0(dir);
  const PinholeCamera& camera = seq.frames[0].camera;
  const LidarScan& scan = seq.scans[0];
  for (const double fraction : {0.1, 0.5}) {
    SCOPED_TRACE(fraction);
    const ScanSplit split = SplitScan(scan, seq.T_camera_lidar, camera, fraction, 2026);
    EXPECT_EQ(split.seed_points.points.size() + split.eval_points.points.size(),
              scan.points.size());
    EXPECT_EQ(split.num_seed_pixels,
              static_cast<size_t>(std::llround(fraction * split.num_pixels)));
    // In points: the seed share of the points that land in the image, within 1% of the fraction.
    LidarDepthStats all;
    ProjectLidarDepth(scan, seq.T_camera_lidar, camera, 0, 1e9, &all);
    const double seed_share =
        static_cast<double>(split.seed_points.points.size()) / all.num_in_image;
    std::printf("fraction %.2f: %zu of %zu pixels, %zu of %zu image points (%.4f)\n", fraction,
                split.num_seed_pixels, split.num_pixels, split.seed_points.points.size(),
                all.num_in_image, seed_share);
    EXPECT_NEAR(seed_share, fraction, 0.01);
    // Disjoint in pixels: no pixel has a point on both sides.
    const ImageF seed_depth =
        ProjectLidarDepth(split.seed_points, seq.T_camera_lidar, camera, 0, 1e9);
    const ImageF eval_depth =
        ProjectLidarDepth(split.eval_points, seq.T_camera_lidar, camera, 0, 1e9);
    size_t shared = 0, seed_pixels = 0;
    for (size_t i = 0; i < seed_depth.num_pixels(); ++i) {
      shared += seed_depth.data()[i] > 0 && eval_depth.data()[i] > 0;
      seed_pixels += seed_depth.data()[i] > 0;
    }
    EXPECT_EQ(shared, 0u);
    EXPECT_EQ(seed_pixels, split.num_seed_pixels);
    // Scoring with the full-scan ground truth and the mask leaves about (1 - fraction) of the GT
    // pixels.
    const ImageF gt = GroundTruthFromLidar(scan, seq.T_camera_lidar, camera);
    const DepthMetrics m = ComputeDepthMetrics(gt, gt, {}, split.eval_mask);
    EXPECT_NEAR(static_cast<double>(m.num_gt) / CountDepth(gt), 1 - fraction, 0.02);
    // The seeds themselves as a prediction: never scored.
    EXPECT_EQ(ComputeDepthMetrics(seed_depth, gt, {}, split.eval_mask).num_evaluated, 0u);
  }
}

}  // namespace
}  // namespace urbanmvs::eval
