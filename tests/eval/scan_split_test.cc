#include "urbanmvs/eval/scan_split.h"

#include <map>
#include <set>
#include <tuple>

#include <gtest/gtest.h>

#include "urbanmvs/core/error.h"
#include "urbanmvs/eval/depth_metrics.h"
#include "urbanmvs/eval/lidar_ground_truth.h"

namespace urbanmvs::eval {
namespace {

PinholeCamera SmallCamera() {
  PinholeCamera c;
  c.width = 20, c.height = 10, c.fx = c.fy = 10, c.cx = 10, c.cy = 5;
  return c;
}

// One point at 10 m on every pixel centre, a second one at 12 m on every third pixel (two points
// sharing a pixel), plus 5 points that land in no pixel (behind the camera or outside the image).
LidarScan TestScan() {
  LidarScan scan;
  int i = 0;
  for (int y = 0; y < 10; ++y) {
    for (int x = 0; x < 20; ++x, ++i) {
      const float X = (x - 10) / 10.0f, Y = (y - 5) / 10.0f;
      scan.points.push_back({X * 10, Y * 10, 10, static_cast<float>(i)});
      if (i % 3 == 0) scan.points.push_back({X * 12, Y * 12, 12, static_cast<float>(i)});
    }
  }
  for (int k = 0; k < 5; ++k) scan.points.push_back({0, 0, -1.0f - k, -1});  // behind
  return scan;
}

// The pixel (from the reflectance channel, which TestScan sets to the pixel index) of every point.
std::multiset<float> Pixels(const LidarScan& scan) {
  std::multiset<float> s;
  for (const auto& p : scan.points) s.insert(p.w());
  return s;
}

TEST(SplitScan, IsDisjointPixelAwareAndExact) {
  const LidarScan scan = TestScan();
  ASSERT_EQ(scan.points.size(), 200u + 67u + 5u);
  const ScanSplit split = SplitScan(scan, Pose::Identity(), SmallCamera(), 0.3, 42);
  EXPECT_EQ(split.num_pixels, 200u);
  EXPECT_EQ(split.num_seed_pixels, 60u);  // round(0.3 * 200)
  EXPECT_EQ(split.seed_points.points.size() + split.eval_points.points.size(), scan.points.size());

  // No pixel on both sides, and both points of a shared pixel on the same side.
  const std::multiset<float> seed = Pixels(split.seed_points), eval = Pixels(split.eval_points);
  for (float pixel : seed) EXPECT_EQ(eval.count(pixel), 0u) << "pixel " << pixel;
  std::set<float> seed_pixels(seed.begin(), seed.end());
  EXPECT_EQ(seed_pixels.size(), 60u);
  for (float pixel : seed_pixels) {
    EXPECT_EQ(seed.count(pixel), static_cast<int>(pixel) % 3 == 0 ? 2u : 1u);
  }
  // The points in no pixel go to the evaluation side.
  EXPECT_EQ(eval.count(-1.0f), 5u);

  // The mask marks exactly the seed pixels.
  int masked = 0;
  for (int y = 0; y < 10; ++y) {
    for (int x = 0; x < 20; ++x) {
      const bool is_seed = seed_pixels.count(static_cast<float>(y * 20 + x)) > 0;
      EXPECT_EQ(split.eval_mask(x, y), is_seed ? 0 : 255);
      masked += split.eval_mask(x, y) == 0;
    }
  }
  EXPECT_EQ(masked, 60);
}

TEST(SplitScan, ReproducibleFromTheSeed) {
  const LidarScan scan = TestScan();
  const ScanSplit a = SplitScan(scan, Pose::Identity(), SmallCamera(), 0.5, 7);
  const ScanSplit b = SplitScan(scan, Pose::Identity(), SmallCamera(), 0.5, 7);
  const ScanSplit c = SplitScan(scan, Pose::Identity(), SmallCamera(), 0.5, 8);
  EXPECT_EQ(a.eval_mask.vector(), b.eval_mask.vector());
  EXPECT_NE(a.eval_mask.vector(), c.eval_mask.vector());
  EXPECT_EQ(a.num_seed_pixels, 100u);
  EXPECT_EQ(c.num_seed_pixels, 100u);
}

TEST(SplitScan, FractionZeroAndOne) {
  const LidarScan scan = TestScan();
  const ScanSplit none = SplitScan(scan, Pose::Identity(), SmallCamera(), 0.0, 1);
  EXPECT_EQ(none.seed_points.points.size(), 0u);
  EXPECT_EQ(none.eval_points.points.size(), scan.points.size());
  const ScanSplit all = SplitScan(scan, Pose::Identity(), SmallCamera(), 1.0, 1);
  EXPECT_EQ(all.seed_points.points.size(), 267u);
  EXPECT_EQ(all.eval_points.points.size(), 5u);
  EXPECT_THROW(SplitScan(scan, Pose::Identity(), SmallCamera(), 1.5, 1), InputError);
  EXPECT_THROW(SplitScan(scan, Pose::Identity(), SmallCamera(), -0.1, 1), InputError);
}

TEST(SplitScan, ASeededRunIsNeverScoredOnItsSeeds) {
  const LidarScan scan = TestScan();
  const PinholeCamera camera = SmallCamera();
  const ScanSplit split = SplitScan(scan, Pose::Identity(), camera, 0.4, 3);
  // A "method" that returns exactly its seeds and nothing else.
  const ImageF seeds_only = ProjectLidarDepth(split.seed_points, Pose::Identity(), camera);
  // Full-scan ground truth with the evaluation mask: not one pixel of the seeds is scored.
  const ImageF gt = GroundTruthFromLidar(scan, Pose::Identity(), camera);
  const DepthMetrics with_mask = ComputeDepthMetrics(seeds_only, gt, {}, split.eval_mask);
  EXPECT_EQ(with_mask.num_gt, 200u - 80u);
  EXPECT_EQ(with_mask.num_evaluated, 0u);
  // Ground truth from the evaluation points alone excludes them too.
  const ImageF gt_eval = GroundTruthFromLidar(split.eval_points, Pose::Identity(), camera);
  EXPECT_EQ(ComputeDepthMetrics(seeds_only, gt_eval).num_evaluated, 0u);
  // Without the mask, the same run would be scored (perfectly) on all 80 seed pixels.
  const DepthMetrics no_mask = ComputeDepthMetrics(seeds_only, gt);
  EXPECT_EQ(no_mask.num_evaluated, 80u);
  EXPECT_DOUBLE_EQ(no_mask.abs_rel, 0.0);
}

}  // namespace
}  // namespace urbanmvs::eval
