// PatchMatch on real KITTI odometry 04 on the CPU at half resolution, under the BASELINES.md protocol:
// frames 10-14 scored against their own LiDAR (occlusion-filtered), dense and after the multi-view consistency
// filter. Frames 8-16 are reconstructed so that every scored frame has its protocol sources i-2 .. i+2.
#include <cstdio>

#include <gtest/gtest.h>

#include "test_data.h"
#include "urbanmvs/eval/depth_metrics.h"
#include "urbanmvs/eval/lidar_ground_truth.h"
#include "urbanmvs/eval/metrics_accumulator.h"
#include "urbanmvs/eval/metrics_report.h"
#include "urbanmvs/io/config.h"
#include "urbanmvs/io/kitti_odometry.h"
#include "urbanmvs/mvs/consistency_filter.h"
#include "urbanmvs/mvs/patch_match.h"
#include "urbanmvs/mvs/source_views.h"

namespace urbanmvs {
namespace {

TEST(PatchMatchKitti, HalfResolutionFrames10To14) {
  URBANMVS_REQUIRE_DATA(dir, "kitti_odometry_04");
  io::KittiOdometryOptions ko;
  ko.first_frame = 8;
  ko.last_frame = 16;
  ko.grey = true;
  ko.load_scans = true;
  Sequence seq = io::ReadKittiOdometry(dir, ko);
  ASSERT_EQ(seq.size(), 9);
  for (Frame& f : seq.frames) {
    f.image = Downsample2x(f.image);
    f.camera = f.camera.Downsampled();
  }
  // The KITTI configuration of the repository (configs/kitti.yaml) on the CPU.
  mvs::PatchMatchOptions options;
  io::Config::Load(testing::SourceDir() + "/configs/kitti.yaml").Read("patch_match", &options);
  options.backend = mvs::Backend::kCpu;
  mvs::PatchMatch pm(options);
  const std::vector<DepthNormalMaps> maps = pm.Run(seq);

  std::vector<Pose> poses;
  for (const Frame& f : seq.frames) poses.push_back(f.T_world_camera);
  const auto sources = mvs::SelectSourceViews(poses, options);
  eval::MetricsAccumulator dense, filtered;
  for (int i = 2; i <= 6; ++i) {  // frames 10..14
    const Frame& f = seq.frames[i];
    EXPECT_EQ(sources[i].sources, (std::vector<int>{i - 1, i + 1, i - 2, i + 2}));
    const ImageF gt = eval::GroundTruthFromLidar(seq.scans[i], seq.T_camera_lidar, f.camera);
    dense.Add(f.name, eval::ComputeDepthMetrics(maps[i].depth, gt));
    std::vector<mvs::DepthView> views;
    for (int s : sources[i].sources) {
      views.push_back({&maps[s].depth, seq.frames[s].camera, seq.frames[s].T_world_camera});
    }
    const ImageF kept = mvs::FilterConsistentDepth({&maps[i].depth, f.camera, f.T_world_camera}, views,
                                                   mvs::ConsistencyOptions());
    filtered.Add(f.name, eval::ComputeDepthMetrics(kept, gt));
  }
  std::printf("dense:\n%smv-filtered:\n%s", eval::FormatMetricsTable(dense).c_str(),
              eval::FormatMetricsTable(filtered).c_str());
  const eval::DepthMetrics d = dense.Mean(), m = filtered.Mean();
  EXPECT_LE(d.abs_rel, 0.20);
  EXPECT_GE(d.completeness, 0.99);
  EXPECT_LE(m.abs_rel, 0.06);
  EXPECT_GE(m.completeness, 0.6);
}

}  // namespace
}  // namespace urbanmvs
