// PatchMatch on real KITTI odometry 04 on the CPU at half resolution, under the docs/PROTOCOL.md
// protocol: frames 10-14 scored against their own LiDAR (occlusion-filtered), dense and after the
// multi-view consistency filter. Frames 8-16 are reconstructed so that every scored frame has its
// protocol sources i-2 .. i+2. The KITTI configuration includes the paper's Ref stage (the global
// refiner after every scale): on the GPU at this resolution it lifts the mv-filtered completeness
// of frames 8-16 from 0.50 to 0.65 (docs/BENCHMARKS.md).
#include <cstdio>

#include <gtest/gtest.h>

#include "test_data.h"
#include "urbanmvs/eval/metrics_report.h"
#include "urbanmvs/eval/sequence_evaluation.h"
#include "urbanmvs/io/config.h"
#include "urbanmvs/io/kitti_odometry.h"
#include "urbanmvs/mvs/patch_match.h"
#include "urbanmvs/mvs/source_views.h"
#include "urbanmvs/refine/graph_refiner.h"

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
  refine::RefinerOptions refiner_options;
  const io::Config config = io::Config::Load(testing::SourceDir() + "/configs/kitti.yaml");
  config.Read("patch_match", &options);
  config.Read("refine", &refiner_options);
  options.backend = refiner_options.backend = mvs::Backend::kCpu;
  ASSERT_TRUE(options.refine);
  refine::GraphRefiner refiner(refiner_options);
  mvs::PatchMatch pm(options);
  pm.SetRefiner(&refiner);
  const std::vector<DepthNormalMaps> maps = pm.Run(seq);

  std::vector<Pose> poses;
  for (const Frame& f : seq.frames) poses.push_back(f.T_world_camera);
  std::vector<std::vector<int>> sources;
  for (const auto& s : mvs::SelectSourceViews(poses, options)) sources.push_back(s.sources);
  for (int i = 2; i <= 6; ++i)
    EXPECT_EQ(sources[i], (std::vector<int>{i - 1, i + 1, i - 2, i + 2}));
  std::vector<ImageF> depth;
  for (const DepthNormalMaps& m : maps) depth.push_back(m.depth);
  const eval::SequenceEvaluation q = eval::EvaluateSequence(seq, depth, sources, {2, 3, 4, 5, 6});
  const eval::MetricsAccumulator& dense = q.dense;
  const eval::MetricsAccumulator& filtered = q.filtered;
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
